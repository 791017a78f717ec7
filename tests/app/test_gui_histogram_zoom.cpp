// `tfwb gui` under Xvfb: zoom and pan of the editors' views. The wheel zooms about the pointer
// (the domain point under it stays), Ctrl+wheel zooms s only, a middle drag (and in the 1D
// editor a right drag off its control points) pans by the pixels dragged, the views stop at the whole domain, Home, a middle double click and zoom_reset show
// it all again; widgets created after zooming (a click at a window pixel, a tf_click at a TF
// point) land at the (s, g) under the pointer, and the TF domain stays [0, 1]. Bad zoom script
// lines are refused before any window opens.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "support/gui_script.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

nlohmann::json read_json(const std::filesystem::path& path) { return nlohmann::json::parse(test::read_text(path)); }

test::CommandResult run_gui(const test::TempDir& dir, const std::string& script) {
  return test::run_gui_script(dir, "synthetic:phantom", script);
}

struct View {
  double s0, s1, y0, y1;
};
View view(const nlohmann::json& state, const char* editor) {
  const auto& v = state["views"][editor];
  const auto& y = v.contains("g") ? v["g"] : v["opacity"];
  return {v["s"][0].get<double>(), v["s"][1].get<double>(), y[0].get<double>(), y[1].get<double>()};
}
struct Canvas {
  double x0, y0, x1, y1;
};
Canvas canvas(const nlohmann::json& state, const char* editor) {
  const auto& r = state["panels"][editor];
  return {r[0].get<double>(), r[1].get<double>(), r[2].get<double>(), r[3].get<double>()};
}
// The (s, y) under window pixel (x, y) of the editor.
std::pair<double, double> domain_at(const nlohmann::json& state, const char* editor, double x, double y) {
  const View v = view(state, editor);
  const Canvas c = canvas(state, editor);
  return {v.s0 + (x - c.x0) / (c.x1 - c.x0) * (v.s1 - v.s0), v.y0 + (c.y1 - y) / (c.y1 - c.y0) * (v.y1 - v.y0)};
}

const nlohmann::json& widget(const nlohmann::json& state, std::size_t index) { return state["document"]["widgets"][index]; }

}  // namespace

TEST(GuiHistogramZoom, TheWheelZoomsAboutThePointerAndADragPansWithinTheDomain) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  // (900, 200) lies in the 2D canvas and (900, 450) in the 1D canvas at 1280x800 (checked below).
  const auto r = run_gui(dir, R"(wait 3
dump_state full.json
scroll 900 200 3
wait 1
dump_state wheel.json
key_down ctrl
scroll 900 200 2
key_up ctrl
wait 1
dump_state ctrl.json
drag 900 200 950 180 middle 5
wait 1
dump_state panned.json
scroll 900 200 -40
wait 1
dump_state out.json
scroll 900 450 4
wait 1
dump_state wheel_1d.json
key home
wait 1
dump_state home.json
zoom_2d 0.2 0.6 0.1 0.5
wait 1
click 900 200 middle
click 900 200 middle
wait 1
dump_state double_click.json
zoom_1d 0.2 0.6
drag 900 450 950 450 right 5
wait 1
dump_state right_drag.json
quit
)");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json full = read_json(dir / "full.json"), wheel = read_json(dir / "wheel.json");
  const Canvas c2 = canvas(full, "editor_2d"), c1 = canvas(full, "editor_1d");
  ASSERT_TRUE(900 > c2.x0 && 900 < c2.x1 && 200 > c2.y0 && 200 < c2.y1);
  ASSERT_TRUE(900 > c1.x0 && 900 < c1.x1 && 450 > c1.y0 && 450 < c1.y1);
  // Three steps of 1.25 in both axes, the point under the pointer where it was.
  const View w = view(wheel, "editor_2d");
  EXPECT_NEAR(w.s1 - w.s0, 1.0 / (1.25 * 1.25 * 1.25), 1e-9);
  EXPECT_NEAR(w.y1 - w.y0, 1.0 / (1.25 * 1.25 * 1.25), 1e-9);
  const auto before = domain_at(full, "editor_2d", 900, 200), after = domain_at(wheel, "editor_2d", 900, 200);
  EXPECT_NEAR(after.first, before.first, 1e-6);
  EXPECT_NEAR(after.second, before.second, 1e-6);
  // Ctrl: s only.
  const View c = view(read_json(dir / "ctrl.json"), "editor_2d");
  EXPECT_NEAR(c.s1 - c.s0, std::pow(1.25, -5.0), 1e-9);
  EXPECT_NEAR(c.y1 - c.y0, std::pow(1.25, -3.0), 1e-9);
  EXPECT_NEAR(domain_at(read_json(dir / "ctrl.json"), "editor_2d", 900, 200).first, before.first, 1e-6);
  // A middle drag 50 px right and 20 px up moves the domain with the pointer.
  const View p = view(read_json(dir / "panned.json"), "editor_2d");
  EXPECT_NEAR(p.s0 - c.s0, -50.0 * (c.s1 - c.s0) / (c2.x1 - c2.x0), 1e-6);
  EXPECT_NEAR(p.y0 - c.y0, -20.0 * (c.y1 - c.y0) / (c2.y1 - c2.y0), 1e-6);
  EXPECT_NEAR(p.s1 - p.s0, c.s1 - c.s0, 1e-12);
  // Zooming far out stops at the whole domain.
  const View o = view(read_json(dir / "out.json"), "editor_2d");
  EXPECT_EQ(o.s0, 0.0);
  EXPECT_EQ(o.s1, 1.0);
  EXPECT_EQ(o.y0, 0.0);
  EXPECT_EQ(o.y1, 1.0);
  // The 1D editor zooms s only, about its pointer; the 2D view is left as it was.
  const nlohmann::json w1 = read_json(dir / "wheel_1d.json");
  const View v1 = view(w1, "editor_1d");
  EXPECT_NEAR(v1.s1 - v1.s0, std::pow(1.25, -4.0), 1e-9);
  EXPECT_EQ(v1.y0, 0.0);
  EXPECT_EQ(v1.y1, 1.0);
  EXPECT_NEAR(domain_at(w1, "editor_1d", 900, 450).first, domain_at(full, "editor_1d", 900, 450).first, 1e-6);
  EXPECT_EQ(view(w1, "editor_2d").s0, 0.0);
  // Home: both whole; a middle double click: the 2D one whole.
  for (const char* name : {"home.json", "double_click.json"})
    for (const char* editor : {"editor_2d", "editor_1d"}) {
      const View h = view(read_json(dir / name), editor);
      EXPECT_EQ(h.s0, 0.0) << name << " " << editor;
      EXPECT_EQ(h.s1, 1.0) << name << " " << editor;
      EXPECT_EQ(h.y1, 1.0) << name << " " << editor;
    }
  // A right drag off the control points pans the 1D view (s only).
  const View rd = view(read_json(dir / "right_drag.json"), "editor_1d");
  EXPECT_NEAR(rd.s0 - 0.2, -50.0 * 0.4 / (c1.x1 - c1.x0), 1e-6);
  EXPECT_NEAR(rd.s1 - rd.s0, 0.4, 1e-12);
  EXPECT_EQ(rd.y1, 1.0);
  // The document never changed.
  EXPECT_EQ(read_json(dir / "double_click.json")["document"], full["document"]);
}

TEST(GuiHistogramZoom, AWidgetCreatedAfterZoomingLandsAtTheTfPointUnderThePointer) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  test::TempDir dir;
  const auto r = run_gui(dir, R"(wait 3
zoom_2d 0.2 0.6 0.1 0.5
wait 1
dump_state zoomed.json
tool gaussian
click 900 200
wait 2
dump_state clicked.json
tool gaussian
tf_click 0.3 0.2
wait 2
dump_state tf_clicked.json
zoom_reset
wait 1
dump_state reset.json
quit
)");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json zoomed = read_json(dir / "zoomed.json"), clicked = read_json(dir / "clicked.json");
  const View v = view(zoomed, "editor_2d");
  EXPECT_EQ(v.s0, 0.2);
  EXPECT_EQ(v.s1, 0.6);
  EXPECT_EQ(v.y0, 0.1);
  EXPECT_EQ(v.y1, 0.5);
  // The pixel (900, 200) through the zoomed view, to the pixel (one pixel is 0.4 / width in s).
  const auto [s, g] = domain_at(zoomed, "editor_2d", 900, 200);
  const Canvas c = canvas(zoomed, "editor_2d");
  ASSERT_EQ(clicked["document"]["widgets"].size(), 2u);
  const nlohmann::json& shape = widget(clicked, 1)["shape"];
  EXPECT_EQ(shape["kind"], "gaussian");
  EXPECT_NEAR(shape["center_s"].get<double>(), s, 0.4 / (c.x1 - c.x0));
  EXPECT_NEAR(shape["center_g"].get<double>(), g, 0.4 / (c.y1 - c.y0));
  // Unzoomed the same pixel is elsewhere in the domain: the zoom mattered.
  EXPECT_GT(std::abs(s - (900 - c.x0) / (c.x1 - c.x0)), 0.05);
  // A TF point given to the script goes through the view too.
  const nlohmann::json tf_clicked = read_json(dir / "tf_clicked.json");
  ASSERT_EQ(tf_clicked["document"]["widgets"].size(), 3u);
  const nlohmann::json& at = widget(tf_clicked, 2)["shape"];
  EXPECT_NEAR(at["center_s"].get<double>(), 0.3, 0.4 / (c.x1 - c.x0));
  EXPECT_NEAR(at["center_g"].get<double>(), 0.2, 0.4 / (c.y1 - c.y0));
  const View reset = view(read_json(dir / "reset.json"), "editor_2d");
  EXPECT_EQ(reset.s0, 0.0);
  EXPECT_EQ(reset.y1, 1.0);
}

TEST(GuiHistogramZoom, BadZoomAndOverlayLinesAreRefusedBeforeAnyWindowOpens) {
  const std::pair<std::string, std::string> cases[] = {
      {"zoom_2d 0.6 0.2 0 1", "zoom_2d: S0 S1 must satisfy 0 <= S0 < S1 <= 1 with S1 - S0 >= 0.01, got 0.6 0.2"},
      {"zoom_2d 0 1 0.5 1.5", "zoom_2d: G0 G1 must satisfy 0 <= G0 < G1 <= 1 with G1 - G0 >= 0.01, got 0.5 1.5"},
      {"zoom_1d 0.3 0.305", "zoom_1d: S0 S1 must satisfy 0 <= S0 < S1 <= 1 with S1 - S0 >= 0.01, got 0.3 0.305"},
      {"zoom_1d 0.3", "zoom_1d takes 2 arguments, got 1"},
      {"zoom_2d 0 1 0 x", "expected a number, got 'x'"},
      {"zoom_reset now", "zoom_reset takes 0 arguments, got 1"},
      {"set overlay_opacity 1.5", "set overlay_opacity takes an opacity from 0 to 1, got '1.5'"},
  };
  for (const auto& [line, message] : cases) {
    test::TempDir dir;
    test::write_text(dir / "bad.txt", "wait 1\n" + line + "\n");
    const auto r = test::run_command("env -u DISPLAY " + test::tfwb_exe() + " gui synthetic:phantom --script " +
                                     test::quoted(dir / "bad.txt") + " 2>&1");
    EXPECT_NE(r.exit_code, 0) << line;
    EXPECT_NE(r.output.find((dir / "bad.txt").string()), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("line 2"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << line << ": " << r.output;
  }
}

}  // namespace tfwb
