// The render mode table (classify/render_mode.h): complete, names unique and parsed back, and
// its rules the ones the command line applies (`tfwb render --mode M --lighting L`).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "classify/render_mode.h"
#include "render/frame_settings.h"
#include "support/refusal.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

constexpr RenderMode kAll[] = {RenderMode::Post, RenderMode::Preint, RenderMode::Preclass, RenderMode::Mip,
                               RenderMode::Iso};

TEST(RenderModeTable, ListsEveryModeOnceWithUniqueNames) {
  ASSERT_EQ(kRenderModes.size(), std::size(kAll));
  std::set<std::string> names, labels;
  for (const RenderMode mode : kAll) {
    int entries = 0;
    for (const RenderModeInfo& info : kRenderModes) entries += info.mode == mode;
    EXPECT_EQ(entries, 1) << mode_name(mode);
    EXPECT_EQ(mode_info(mode).mode, mode);
    EXPECT_TRUE(names.insert(mode_name(mode)).second) << mode_name(mode);
    EXPECT_TRUE(labels.insert(mode_label(mode)).second) << mode_label(mode);
    EXPECT_EQ(parse_mode(mode_name(mode)), mode);
    EXPECT_EQ(kRenderModeNames[static_cast<std::size_t>(mode)], std::string(mode_name(mode)));
  }
  EXPECT_FALSE(parse_mode("dvr").has_value());
  EXPECT_FALSE(parse_mode("Post").has_value());
  EXPECT_FALSE(parse_mode("").has_value());
}

TEST(RenderModeTable, RulesAndNeeds) {
  for (const RenderMode mode : kAll) {
    const RenderModeInfo& info = mode_info(mode);
    EXPECT_TRUE(!info.lightable || info.classifies) << info.name << ": lighting goes through the TF's opacity";
    EXPECT_TRUE(!info.needs_preintegration || info.classifies) << info.name;
    EXPECT_TRUE(!info.classifies_voxels || info.classifies) << info.name;
  }
  EXPECT_TRUE(lightable(RenderMode::Post));
  EXPECT_TRUE(lightable(RenderMode::Preint));
  EXPECT_FALSE(lightable(RenderMode::Preclass));
  EXPECT_FALSE(lightable(RenderMode::Mip));
  EXPECT_FALSE(lightable(RenderMode::Iso));
  EXPECT_EQ(mode_names(), "post, preint, preclass, mip or iso");
  EXPECT_EQ(mode_names("and", lightable), "post and preint");
  EXPECT_EQ(mode_names("or", classifies), "post, preint or preclass");
  EXPECT_EQ(mode_list(" | ", " | "), "post | preint | preclass | mip | iso");
  // What a frame of each mode reads (render/frame_settings.h), from the table.
  for (const RenderMode mode : kAll) {
    FrameSettings s;
    s.mode = mode;
    const SceneNeeds unshaded = scene_needs(s, false);
    EXPECT_EQ(unshaded.gradients, mode == RenderMode::Iso) << mode_name(mode);
    EXPECT_EQ(unshaded.preintegration_table, mode == RenderMode::Preint) << mode_name(mode);
    s.shading = true;
    EXPECT_EQ(scene_needs(s, false).gradients, mode != RenderMode::Mip) << mode_name(mode);
  }
}

std::string render_cmd(const std::string& args) {
  return test::tfwb_exe() + " render synthetic:sphere:16 " + args + " 2>&1";
}

TEST(RenderModeTable, TheCommandLineLightsWhatTheTableSaysIsLightable) {
  test::TempDir dir;
  for (const RenderMode mode : kAll) {
    const std::string options = std::string("--size 16x16 --mode ") + mode_name(mode) + " --lighting shadows -o ";
    const auto out = dir / (std::string(mode_name(mode)) + ".png");
    if (lightable(mode)) {
      const auto r = test::run_command(render_cmd(options + out.string()));
      EXPECT_EQ(r.exit_code, 0) << mode_name(mode) << ": " << r.output;
    } else {
      // The message as it was before the table: the lightable modes listed by hand.
      const std::string message =
          std::string("--lighting shadows works with --mode post or preint, not ") + mode_name(mode);
      test::expect_refused(render_cmd(options + out.string()), message, out);
    }
  }
  test::expect_refused(render_cmd("--mode dvr -o " + (dir / "dvr.png").string()),
                       "unknown mode 'dvr'; use post, preint, preclass, mip or iso", dir / "dvr.png");
}

}  // namespace
}  // namespace tfwb
