// `tfwb gui` under Xvfb: the TF overlay over the 2D histogram keeps the arches readable. On the
// phantom with the default document (one ramp over most of the domain), screenshots without the
// overlay, with the default opacity and with the former 0.75 give the contrast of the arches'
// edge pixels against their neighbours (colour differences to the right and below, summed over
// the pixels where that difference is over 0.15 without the overlay), relative to without:
// 0.87 at the default 0.4 against 0.75 at 0.75 (measured at 1000x700): half the loss.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "render/image/image_io.h"
#include "support/gui_script.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

struct Region {
  int x0, y0, x1, y1;
};

double colour_distance(const Rgbaf& a, const Rgbaf& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}
// The difference of a pixel to its right and lower neighbours.
double edge_contrast(const RgbaImage& image, int x, int y) {
  return colour_distance(image.at(x, y), image.at(x + 1, y)) + colour_distance(image.at(x, y), image.at(x, y + 1));
}

// The arches' edge contrast in `with` relative to `without`, over the region.
double retained_contrast(const RgbaImage& without, const RgbaImage& with, const Region& r) {
  double before = 0.0, after = 0.0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      const double d0 = edge_contrast(without, x, y);
      if (d0 <= 0.15) continue;
      before += d0;
      after += edge_contrast(with, x, y);
    }
  return before > 0.0 ? after / before : 0.0;
}

}  // namespace

TEST(GuiOverlayContrast, TheDefaultOverlayLosesHalfTheArchesContrastThe075OneLost) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  test::write_text(dir / "script.txt", "wait 3\ndump_state state.json\nscreenshot default.png\n"
                                       "set overlay_opacity 0\nwait 2\nscreenshot none.png\n"
                                       "set overlay_opacity 0.75\nwait 2\nscreenshot old.png\nquit\n");
  const auto r = test::run_command("cd " + test::quoted(dir.path()) + " && XDG_STATE_HOME=" + test::quoted(dir / "state") +
                                   " " + test::under_xvfb() + " " + test::tfwb_exe() +
                                   " gui synthetic:phantom --width 1000 --height 700 --script script.txt 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json state = nlohmann::json::parse(test::read_text(dir / "state.json"));
  EXPECT_NEAR(state["overlay_opacity"].get<double>(), 0.4, 1e-6);
  const auto& c = state["panels"]["editor_2d"];
  // The canvas without its axis bands (labels and titles are the same in every screenshot).
  const Region region{static_cast<int>(c[0].get<double>()) + 30, static_cast<int>(c[1].get<double>()) + 20,
                      static_cast<int>(c[2].get<double>()) - 2, static_cast<int>(c[3].get<double>()) - 20};
  const RgbaImage none = read_png(dir / "none.png"), chosen = read_png(dir / "default.png"), old = read_png(dir / "old.png");
  // The overlay shows: the default one tints the canvas.
  double tint = 0.0;
  for (int y = region.y0; y < region.y1; ++y)
    for (int x = region.x0; x < region.x1; ++x) tint += colour_distance(none.at(x, y), chosen.at(x, y));
  tint /= static_cast<double>((region.x1 - region.x0) * (region.y1 - region.y0));
  EXPECT_GT(tint, 0.03) << "the overlay is not drawn";
  const double at_default = retained_contrast(none, chosen, region), at_old = retained_contrast(none, old, region);
  std::printf("arch edge contrast kept: %.3f at the default opacity, %.3f at 0.75 (mean tint %.3f)\n", at_default, at_old, tint);
  EXPECT_GT(at_default, 0.8);
  EXPECT_LT(at_old, 0.8);
  EXPECT_LT(1.0 - at_default, 0.6 * (1.0 - at_old)) << "the default loses more than 60 % of what 0.75 lost";
}

}  // namespace tfwb
