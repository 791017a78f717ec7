// `tfwb gui`: the contour spectrum under the 1D editor's histogram, switched on and off by a
// script (set contour_spectrum on|off) under Xvfb; the curves are read back from screenshots and
// the state dump says how often the spectrum was computed.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "render/image/image_io.h"
#include "support/gui_script.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

nlohmann::json read_json(const std::filesystem::path& path) { return nlohmann::json::parse(test::read_text(path)); }

// Pixels of the 1D editor's canvas (from the state dump) within `tolerance` of `colour` (RGB 0..255).
int pixels_like(const RgbaImage& image, const nlohmann::json& state, const std::array<int, 3>& colour, float tolerance) {
  const auto& r = state["panels"]["editor_1d"];
  const int x0 = static_cast<int>(std::ceil(r[0].get<double>())), y0 = static_cast<int>(std::ceil(r[1].get<double>()));
  const int x1 = static_cast<int>(r[2].get<double>()), y1 = static_cast<int>(r[3].get<double>());
  int like = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const Rgbaf p = image.at(x, y);
      float d = 0.f;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(p[c] - static_cast<float>(colour[c]) / 255.f));
      like += d <= tolerance;
    }
  return like;
}

// The curves' colours (tf_editor_1d.cpp): isosurface area, enclosed volume, mean gradient.
constexpr std::array<std::array<int, 3>, 3> kCurveColours{{{215, 30, 30}, {0, 150, 160}, {150, 95, 20}}};

}  // namespace

TEST(GuiSpectrum, ASettingDrawsTheThreeCurvesComputedOnceAndTurnsThemOff) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  test::write_text(dir / "script.txt",
                   "wait 2\ndump_state off.json\nscreenshot off.png\n"
                   "set contour_spectrum on\nwait 3\ndump_state on.json\nscreenshot on.png\n"
                   "set contour_spectrum off\nwait 2\nscreenshot off_again.png\n"
                   "set contour_spectrum on\nwait 2\ndump_state on_again.json\nquit\n");
  const auto r = test::run_command("cd '" + dir.path().string() + "' && XDG_STATE_HOME='" + (dir / "state").string() +
                                   "' " + test::under_xvfb() + " " + test::tfwb_exe() +
                                   " gui synthetic:phantom --script script.txt 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json off = read_json(dir / "off.json"), on = read_json(dir / "on.json");
  const nlohmann::json on_again = read_json(dir / "on_again.json");
  EXPECT_FALSE(off["contour_spectrum"]["shown"].get<bool>());
  EXPECT_EQ(off["contour_spectrum"]["computed"].get<int>(), 0);  // nothing is computed until it is shown
  EXPECT_TRUE(on["contour_spectrum"]["shown"].get<bool>());
  EXPECT_TRUE(on["contour_spectrum"]["curves_made"].get<bool>());
  // Once for the window, whatever the frames drawn since, and again only if the window changes.
  EXPECT_EQ(on["contour_spectrum"]["computed"].get<int>(), 1);
  EXPECT_EQ(on_again["contour_spectrum"]["computed"].get<int>(), 1);
  EXPECT_TRUE(on["items"].contains("contour_spectrum"));  // the 1D editor's checkbox

  const RgbaImage shot_off = read_png(dir / "off.png"), shot_on = read_png(dir / "on.png");
  const RgbaImage shot_off_again = read_png(dir / "off_again.png");
  for (const auto& colour : kCurveColours) {
    const std::string name = std::to_string(colour[0]) + "," + std::to_string(colour[1]) + "," + std::to_string(colour[2]);
    EXPECT_GE(pixels_like(shot_on, on, colour, 0.08f), 200) << "the curve of colour " << name << " is not drawn";
    EXPECT_LE(pixels_like(shot_off, off, colour, 0.08f), 2) << "colour " << name << " is drawn before it is asked for";
    EXPECT_LE(pixels_like(shot_off_again, off, colour, 0.08f), 2) << "colour " << name << " stays after off";
  }
}

}  // namespace tfwb

namespace tfwb {

TEST(GuiSpectrum, AScriptWithABadSpectrumValueIsRefusedBeforeAnyWindowOpens) {
  test::TempDir dir;
  test::write_text(dir / "bad.txt", "wait 1\nset contour_spectrum yes\n");
  const auto r = test::run_command("env -u DISPLAY " + test::tfwb_exe() + " gui synthetic:phantom --script '" +
                                   (dir / "bad.txt").string() + "' 2>&1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find((dir / "bad.txt").string()), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("line 2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("set contour_spectrum does not take 'yes'"), std::string::npos) << r.output;
}

}  // namespace tfwb
