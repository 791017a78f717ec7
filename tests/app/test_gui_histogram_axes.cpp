// `tfwb gui` at 1000x700 under Xvfb: the editors' axes. The labels the state dump lists lie
// inside their editor's canvas, do not overlap, say nice values in data units (value through the
// window, |grad f| per mm through g_max, count decades) at the places the canvas map gives, and
// are drawn there (dark text on a pale backing in the screenshot); zoomed, nothing is drawn
// outside the canvas.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "render/image/image_io.h"
#include "support/gui_script.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

nlohmann::json read_json(const std::filesystem::path& path) { return nlohmann::json::parse(test::read_text(path)); }

test::CommandResult run_gui(const test::TempDir& dir, const std::string& script) {
  return test::run_gui_script(dir, "synthetic:phantom --width 1000 --height 700", script);
}

struct Box {
  double x0, y0, x1, y1;
};
Box box(const nlohmann::json& r) { return {r[0].get<double>(), r[1].get<double>(), r[2].get<double>(), r[3].get<double>()}; }
bool inside(const Box& in, const Box& out) { return in.x0 >= out.x0 && in.y0 >= out.y0 && in.x1 <= out.x1 && in.y1 <= out.y1; }
bool overlap(const Box& a, const Box& b) { return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1; }

float luminance(const Rgbaf& p) { return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2]; }

// Every label of the axis inside the canvas, none overlapping another, each saying its value;
// returns them.
std::vector<nlohmann::json> check_axis(const nlohmann::json& state, const std::string& axis, const Box& canvas,
                                       std::size_t at_least) {
  const std::vector<nlohmann::json> labels = state["axes"][axis].get<std::vector<nlohmann::json>>();
  EXPECT_GE(labels.size(), at_least) << axis;
  for (std::size_t i = 0; i < labels.size(); ++i) {
    const Box r = box(labels[i]["rect"]);
    EXPECT_TRUE(inside(r, canvas)) << axis << " label " << labels[i]["text"] << " leaves the canvas";
    for (std::size_t k = 0; k < i; ++k) EXPECT_FALSE(overlap(r, box(labels[k]["rect"]))) << axis << " labels overlap";
    // The text says the value.
    EXPECT_NEAR(std::stod(labels[i]["text"].get<std::string>()), labels[i]["value"].get<double>(), 1e-9) << axis;
  }
  return labels;
}

// A label centred on its tick unless it was moved inside the canvas at an end: the centre is the
// tick or the label touches the canvas's edge.
void expect_at(double centre, double lo, double hi, double tick, double edge_lo, double edge_hi, const std::string& what) {
  const bool at_edge = std::abs(lo - edge_lo) < 1.0 || std::abs(hi - edge_hi) < 1.0;
  if (!at_edge) {
    EXPECT_NEAR(centre, tick, 1.0) << what;
  } else {
    EXPECT_TRUE(tick >= lo - 1.0 && tick <= hi + 1.0) << what << ": the tick " << tick << " is outside its label";
  }
}

}  // namespace

TEST(GuiHistogramAxes, LabelsInDataUnitsLieInsideTheCanvasesAtTheirTicksWithoutOverlapping) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const auto r = run_gui(dir, "wait 3\ndump_state full.json\nscreenshot full.png\n"
                              "zoom_2d 0.3 0.55 0.2 0.45\nzoom_1d 0.3 0.55\nwait 2\ndump_state zoomed.json\nscreenshot zoomed.png\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const RgbaImage full_shot = read_png(dir / "full.png"), zoomed_shot = read_png(dir / "zoomed.png");
  ASSERT_EQ(full_shot.width, 1000);
  ASSERT_EQ(full_shot.height, 700);
  for (const char* name : {"full.json", "zoomed.json"}) {
    SCOPED_TRACE(name);
    const nlohmann::json state = read_json(dir / name);
    const Box c2 = box(state["panels"]["editor_2d"]), c1 = box(state["panels"]["editor_1d"]);
    const double w_lo = state["value_window"][0].get<double>(), w_hi = state["value_window"][1].get<double>();
    const double g_max = state["g_max"].get<double>();
    ASSERT_GT(g_max, 0.0);
    const auto value_labels_2d = check_axis(state, "editor_2d.value", c2, 4);
    const auto gradient_labels = check_axis(state, "editor_2d.gradient", c2, 3);
    const auto value_labels_1d = check_axis(state, "editor_1d.value", c1, 4);
    check_axis(state, "editor_1d.count", c1, 1);
    for (const auto& v : value_labels_2d)
      for (const auto& g : gradient_labels) EXPECT_FALSE(overlap(box(v["rect"]), box(g["rect"]))) << "the corner";
    // Value labels: at s = (value - lo) / (hi - lo) through the editor's view.
    const auto& s2 = state["views"]["editor_2d"]["s"];
    for (const auto& l : value_labels_2d) {
      const Box b = box(l["rect"]);
      const double s = (l["value"].get<double>() - w_lo) / (w_hi - w_lo);
      const double x = c2.x0 + (s - s2[0].get<double>()) / (s2[1].get<double>() - s2[0].get<double>()) * (c2.x1 - c2.x0);
      expect_at(0.5 * (b.x0 + b.x1), b.x0, b.x1, x, c2.x0, c2.x1, l["text"].get<std::string>());
    }
    // Gradient labels: at g = value / g_max, upward.
    const auto& g2 = state["views"]["editor_2d"]["g"];
    for (const auto& l : gradient_labels) {
      const Box b = box(l["rect"]);
      const double g = l["value"].get<double>() / g_max;
      const double y = c2.y1 - (g - g2[0].get<double>()) / (g2[1].get<double>() - g2[0].get<double>()) * (c2.y1 - c2.y0);
      // Beside its tick (moved at most half its height near the title or the value labels).
      EXPECT_TRUE(y >= b.y0 - 1.0 && y <= b.y1 + 1.0) << l["text"] << " at " << b.y0 << ".." << b.y1 << ", tick at " << y;
    }
    // The 1D editor's value labels follow its own view, and its counts are decades.
    const auto& s1 = state["views"]["editor_1d"]["s"];
    for (const auto& l : value_labels_1d) {
      const Box b = box(l["rect"]);
      const double s = (l["value"].get<double>() - w_lo) / (w_hi - w_lo);
      const double x = c1.x0 + (s - s1[0].get<double>()) / (s1[1].get<double>() - s1[0].get<double>()) * (c1.x1 - c1.x0);
      expect_at(0.5 * (b.x0 + b.x1), b.x0, b.x1, x, c1.x0, c1.x1, l["text"].get<std::string>());
    }
    for (const auto& l : state["axes"]["editor_1d.count"]) {
      const double k = std::log10(l["value"].get<double>());
      EXPECT_NEAR(k, std::round(k), 1e-12) << l["text"];
    }
    // Drawn: dark text on a pale backing inside each label's rectangle.
    const RgbaImage& shot = std::string(name) == "full.json" ? full_shot : zoomed_shot;
    for (const auto& [axis, labels] : state["axes"].items())
      for (const auto& l : labels) {
        const Box b = box(l["rect"]);
        float darkest = 1.f, lightest = 0.f;
        for (int y = static_cast<int>(std::ceil(b.y0)); y < static_cast<int>(b.y1); ++y)
          for (int x = static_cast<int>(std::ceil(b.x0)); x < static_cast<int>(b.x1); ++x) {
            darkest = std::min(darkest, luminance(shot.at(x, y)));
            lightest = std::max(lightest, luminance(shot.at(x, y)));
          }
        EXPECT_LT(darkest, 0.35f) << axis << " " << l["text"] << ": no text drawn";
        EXPECT_GT(lightest, 0.8f) << axis << " " << l["text"] << ": no backing";
      }
  }
  // Zoomed, the widgets' outlines and handles that leave the view are cut at the canvas: the
  // margin around the 2D canvas is as it was unzoomed.
  const nlohmann::json full = read_json(dir / "full.json");
  const Box c2 = box(full["panels"]["editor_2d"]);
  int changed = 0, margin = 0;
  for (int y = static_cast<int>(c2.y0) - 3; y < static_cast<int>(c2.y1) + 6; ++y)
    for (int x = static_cast<int>(c2.x0) - 6; x < static_cast<int>(c2.x1) + 6; ++x) {
      if (x >= c2.x0 && x < c2.x1 && y >= c2.y0 && y < c2.y1) continue;
      ++margin;
      const Rgbaf a = full_shot.at(x, y), b = zoomed_shot.at(x, y);
      changed += std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 1.5f / 255.f;
    }
  EXPECT_GT(margin, 1000);
  EXPECT_EQ(changed, 0) << "pixels around the 2D canvas changed with its zoom";
}

}  // namespace tfwb
