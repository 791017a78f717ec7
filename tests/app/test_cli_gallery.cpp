// `tfwb gallery`, run as the real executable: the picture has the size of its grid, the JSON is
// an array of presets and each shown TF is written alone as a preset `tfwb render` reads; bad
// options fail with a message and write nothing.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "scene/gallery_layout.h"
#include "support/test_support.h"
#include "widgets/preset_json.h"

using namespace tfwb;
using tfwb::test::quoted;
using tfwb::test::run_command;
using tfwb::test::tfwb_exe;

namespace {

std::string gallery(const test::TempDir& dir, const std::string& args) {
  return tfwb_exe() + " gallery synthetic:phantom:32 -o " + quoted(dir / "g.png") + " " + args + " 2>&1";
}

}  // namespace

TEST(CliGallery, WritesThePictureOfItsGridAndTheShownTfsAsPresets) {
  test::TempDir dir;
  const auto r = run_command(gallery(dir, "--count 12 --clusters 4 --size 32 --seed 3 --json " + quoted(dir / "tfs.json")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("12 TFs around the start (seed 3), 4 shown"), std::string::npos) << r.output;
  const cv::Mat image = cv::imread((dir / "g.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(image.empty());
  // 4 shown: 3 columns (ceil(sqrt(4)) + 1) and 3 rows (ceil(4 / 3) + 1) of 32-pixel cells.
  EXPECT_EQ(image.cols, 3 * (32 + kGalleryGapPx) + kGalleryGapPx);
  EXPECT_EQ(image.rows, 3 * (32 + kGalleryGapPx) + kGalleryGapPx);

  const nlohmann::json array = nlohmann::json::parse(test::read_text(dir / "tfs.json"));
  ASSERT_TRUE(array.is_array());
  ASSERT_EQ(array.size(), 4u);
  for (std::size_t k = 0; k < array.size(); ++k) {
    const Preset in_array = preset_from_json(array[k].dump(), "tfs.json");
    const std::filesystem::path single = dir / ("tfs_" + std::to_string(k) + ".json");
    const Preset alone = load_preset(single);
    EXPECT_EQ(alone, in_array);
    EXPECT_EQ(alone.name, "gallery " + std::to_string(k) + " of synthetic:phantom:32");
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "tfs_4.json"));
  EXPECT_NE(load_preset(dir / "tfs_0.json").document, load_preset(dir / "tfs_1.json").document);
  const auto render = run_command(tfwb_exe() + " render synthetic:phantom:32 --size 32x32 --preset " +
                                  quoted(dir / "tfs_2.json") + " -o " + quoted(dir / "r.png") + " 2>&1");
  EXPECT_EQ(render.exit_code, 0) << render.output;

  // The same seed, the same gallery.
  test::TempDir again;
  ASSERT_EQ(run_command(gallery(again, "--count 12 --clusters 4 --size 32 --seed 3 --json " + quoted(again / "tfs.json")))
                .exit_code,
            0);
  EXPECT_EQ(test::read_text(again / "tfs.json"), test::read_text(dir / "tfs.json"));
  EXPECT_EQ(test::read_text(again / "g.png"), test::read_text(dir / "g.png"));
}

TEST(CliGallery, PlacementsStartFromThePresetGiven) {
  test::TempDir dir;
  const auto r = run_command(gallery(dir, "--count 6 --clusters 3 --size 24 --placements --from " +
                                              quoted(std::filesystem::path(TFWB_SOURCE_DIR) / "presets/phantom_head.json") +
                                              " --json " + quoted(dir / "tfs.json")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("6 TFs placed"), std::string::npos) << r.output;
  const Preset start = load_preset(std::filesystem::path(TFWB_SOURCE_DIR) / "presets/phantom_head.json");
  for (int k = 0; k < 3; ++k) {
    const Preset p = load_preset(dir / ("tfs_" + std::to_string(k) + ".json"));
    EXPECT_EQ(p.document.channels.color, start.document.channels.color);
    ASSERT_EQ(p.document.window.has_value(), start.document.window.has_value());
    if (start.document.window) {
      EXPECT_EQ(p.document.window->lo, start.document.window->lo);
      EXPECT_EQ(p.document.window->hi, start.document.window->hi);
    }
  }
}

TEST(CliGallery, BadOptionsFailWithAMessageAndWriteNothing) {
  test::TempDir dir;
  const auto expect_failure = [&](const std::string& args, const std::string& message) {
    const auto r = run_command(gallery(dir, args + " --json " + quoted(dir / "tfs.json")));
    EXPECT_NE(r.exit_code, 0) << args;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << ": " << r.output;
    EXPECT_EQ(r.output.find("what()"), std::string::npos) << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "g.png")) << args;
    EXPECT_FALSE(std::filesystem::exists(dir / "tfs.json")) << args;
    EXPECT_FALSE(std::filesystem::exists(dir / "tfs_0.json")) << args;
  };
  expect_failure("--count 4 --clusters 5", "shows 1 to count (4) TFs, asked for 5");
  expect_failure("--count 0", "count must be in 1..4096");
  expect_failure("--size 8", "thumbnail size must be 16 to 1024");
  expect_failure("--slices-per-voxel 0", "samples per voxel must be in (0, 64]");
  expect_failure("--from " + quoted(dir / "missing.json"), "missing.json");
  test::write_text(dir / "bad.json", "{\"format\": \"tfwb-preset\"}");
  expect_failure("--from " + quoted(dir / "bad.json"), "bad.json");
  const auto r = run_command(tfwb_exe() + " gallery synthetic:phantom:32 -o " + quoted(dir / "no/such/g.png") + " 2>&1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("no/such"), std::string::npos) << r.output;
}
