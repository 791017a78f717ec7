// `tfwb gui`: the real workbench under Xvfb on synthetic:phantom, driven by scripts. What the
// scripts did is read back from the files the workbench wrote: presets, screenshots and its state
// (dump_state). Without xvfb-run the windowed tests skip; the checks of bad input and of a
// missing display run everywhere.
#include <gtest/gtest.h>

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "render/image/image_io.h"
#include "support/gui_script.h"
#include "support/test_support.h"
#include "widgets/preset_json.h"

namespace tfwb {
namespace {

#define TFWB_REQUIRE_XVFB() \
  do {                      \
    if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)"; \
  } while (0)

// The path in single quotes for the shell (appended piecewise: GCC 12 warns falsely about
// "'" + std::string&& under -Wrestrict).
using tfwb::test::quoted;

using test::read_text;
using test::write_text;

nlohmann::json read_json(const std::filesystem::path& path) { return nlohmann::json::parse(read_text(path)); }

// The command line that runs the workbench on `volume` in `dir` under Xvfb with its state folder
// inside `dir`.
std::string gui_command_on(const std::string& volume, const test::TempDir& dir, const std::string& script_text,
                           const std::string& extra = "") {
  write_text(dir / "script.txt", script_text);
  return "cd " + quoted(dir.path()) + " && XDG_STATE_HOME=" + quoted(dir / "state") +
         " " + test::under_xvfb() + " " + test::tfwb_exe() + " gui " + volume + " --script script.txt " +
         extra + " 2>&1";
}
std::string gui_command(const test::TempDir& dir, const std::string& script_text, const std::string& extra = "") {
  return gui_command_on("synthetic:phantom", dir, script_text, extra);
}

test::CommandResult run_gui(const test::TempDir& dir, const std::string& script_text, const std::string& extra = "") {
  return test::run_command(gui_command(dir, script_text, extra));
}

struct Rect {
  int x0, y0, x1, y1;
};
Rect panel(const nlohmann::json& state, const char* name) {
  const auto& r = state["panels"][name];
  return {static_cast<int>(std::ceil(r[0].get<double>())), static_cast<int>(std::ceil(r[1].get<double>())),
          static_cast<int>(r[2].get<double>()), static_cast<int>(r[3].get<double>())};
}

// Fraction of the rectangle's pixels further than `tolerance` (max over RGB) from `colour`.
double fraction_unlike(const RgbaImage& image, const Rect& r, const std::array<float, 3>& colour, float tolerance) {
  std::size_t unlike = 0, total = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x, ++total) {
      const Rgbaf p = image.at(x, y);
      float d = 0.f;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(p[c] - colour[c]));
      unlike += d > tolerance;
    }
  return total ? static_cast<double>(unlike) / static_cast<double>(total) : 0.0;
}

// Largest and mean absolute difference of two images over the rectangle.
std::pair<double, double> difference(const RgbaImage& a, const RgbaImage& b, const Rect& r) {
  double max_abs = 0.0, sum = 0.0;
  std::size_t n = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x)
      for (int c = 0; c < 3; ++c, ++n) {
        const double d = std::abs(a.at(x, y)[c] - b.at(x, y)[c]);
        max_abs = std::max(max_abs, d);
        sum += d;
      }
  return {max_abs, n ? sum / static_cast<double>(n) : 0.0};
}

// How many distinct grey-ish levels (rounded luminance) the rectangle holds.
std::size_t distinct_levels(const RgbaImage& image, const Rect& r) {
  std::vector<bool> seen(256, false);
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      const Rgbaf p = image.at(x, y);
      seen[static_cast<std::size_t>(std::lround(255.f * (0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2])))] = true;
    }
  return static_cast<std::size_t>(std::count(seen.begin(), seen.end(), true));
}

const Widget* find_kind(const TfDocument& doc, const char* kind) {
  for (const Widget& w : doc.widgets)
    if (std::string(shape_name(w.shape)) == kind) return &w;
  return nullptr;
}

TEST(Gui, WithoutADisplaySaysSoPointsToRenderAndFails) {
  const auto r = test::run_command("env -u DISPLAY -u WAYLAND_DISPLAY " + test::tfwb_exe() + " gui synthetic:phantom 2>&1");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("no display"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("tfwb render"), std::string::npos) << r.output;
  // A display that cannot be opened: the same advice, exit status 2, no session left behind.
  test::TempDir dir;
  const auto unreachable = test::run_command("env -u WAYLAND_DISPLAY DISPLAY=:987 XDG_STATE_HOME=" + quoted(dir / "state") +
                                             " " + test::tfwb_exe() + " gui synthetic:phantom:16 2>&1");
  EXPECT_EQ(unreachable.exit_code, 2) << unreachable.output;
  EXPECT_NE(unreachable.output.find("tfwb render"), std::string::npos) << unreachable.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "state" / "tfwb" / "session.txt"));
}

TEST(Gui, ABadScriptOrPresetIsNamedBeforeAnyWindowOpens) {
  test::TempDir dir;
  write_text(dir / "bad.txt", "wait 2\n# a comment\nfrobnicate 3\n");
  auto r = test::run_command("env -u DISPLAY " + test::tfwb_exe() + " gui synthetic:phantom --script " + quoted(dir / "bad.txt") +
                             " 2>&1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("bad.txt"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("line 3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("frobnicate"), std::string::npos) << r.output;
  for (const std::string bad : {"drag 1 2 3\n", "key hyper+z\n", "create_widget banana\n", "set mode dvr\n", "quit\nwait\n"}) {
    write_text(dir / "bad.txt", bad);
    const std::string line = bad.rfind("quit", 0) == 0 ? "line 2" : "line 1";
    r = test::run_command("env -u DISPLAY " + test::tfwb_exe() + " gui synthetic:phantom --script " + quoted(dir / "bad.txt") +
                          " 2>&1");
    EXPECT_NE(r.exit_code, 0) << bad;
    EXPECT_NE(r.output.find(line), std::string::npos) << bad << ": " << r.output;
  }
  write_text(dir / "broken.json", "{\"format\": \"tfwb-preset\", \"version\": 1");
  r = test::run_command("env -u DISPLAY " + test::tfwb_exe() + " gui synthetic:phantom --preset " + quoted(dir / "broken.json") +
                        " 2>&1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("broken.json"), std::string::npos) << r.output;
}

// The issue's scenario: a triangle on the bone boundary arch (created, then dragged by the mouse),
// a probe of the render's centre pixel, "classify here", save, reload, undo, redo.
TEST(Gui, ScriptCreatesProbesClassifiesSavesReloadsUndoesAndRedoes) {
  TFWB_REQUIRE_XVFB();
  test::TempDir dir;
  const auto r = run_gui(dir, R"(wait 2
create_widget triangle 0.70 0.5
tf_drag 0.70 0.5 0.76 0.5
wait 2
screenshot created.png
dump_state created.json
probe 288 407
wait 2
screenshot probed.png
dump_state probed.json
classify_here
wait 2
screenshot classified.png
save_preset saved.json
load_preset saved.json
dump_state loaded.json
undo
wait 2
screenshot undone.png
save_preset undone.json
redo
wait 1
save_preset redone.json
dump_state redone_state.json
quit
)");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json created = read_json(dir / "created.json"), probed = read_json(dir / "probed.json");

  // The triangle, dragged by its body from s 0.70 to 0.76 (to within a pixel of the 2D editor).
  const Preset created_doc = preset_from_json(created["document"].dump(), "created.json");
  const Widget* triangle = find_kind(created_doc.document, "triangle");
  ASSERT_NE(triangle, nullptr);
  const double pixel_s = 1.0 / (panel(created, "editor_2d").x1 - panel(created, "editor_2d").x0);
  EXPECT_NEAR(std::get<Triangle2D>(triangle->shape).apex_s, 0.76, 2.0 * pixel_s);
  EXPECT_EQ(created["undo_steps"], 2) << "creating and dragging are one step each";

  // The probe met the phantom's skin first: a boundary with samples.
  ASSERT_FALSE(probed["probe"].is_null());
  ASSERT_FALSE(probed["probe"]["boundary"].is_null()) << probed["probe"].dump();
  const double boundary_s = probed["probe"]["boundary"]["s"];
  const auto samples_g = probed["probe"]["boundary"]["samples_g"].get<std::vector<double>>();
  ASSERT_FALSE(samples_g.empty());

  // "classify here" moved the selected triangle onto that boundary: apex at its s, its g range
  // covering the boundary's samples; id and style kept. The saved preset holds exactly that.
  const Preset saved = load_preset(dir / "saved.json");
  ASSERT_EQ(saved.document.widgets.size(), 2u);
  const Widget* placed = find_kind(saved.document, "triangle");
  ASSERT_NE(placed, nullptr);
  EXPECT_EQ(placed->id, triangle->id);
  EXPECT_EQ(placed->style, triangle->style);
  const auto& t = std::get<Triangle2D>(placed->shape);
  EXPECT_NEAR(t.apex_s, boundary_s, 1e-6);
  EXPECT_LE(t.g_lo, *std::min_element(samples_g.begin(), samples_g.end()) + 1e-6);
  EXPECT_GE(t.g_hi, std::min(1.0, *std::max_element(samples_g.begin(), samples_g.end())) - 1e-6);
  EXPECT_EQ(saved.document.render, created_doc.document.render);

  // Reloading the same file changes nothing and clears the unsaved marker.
  const nlohmann::json loaded = read_json(dir / "loaded.json");
  EXPECT_FALSE(loaded["unsaved"].get<bool>());
  EXPECT_EQ(loaded["title"].get<std::string>().rfind("saved.json", 0), 0u) << loaded["title"];
  EXPECT_EQ(loaded["undo_steps"], 3) << "a reload without changes adds no undo step";

  // Undo brings back the triangle as it was before "classify here", redo the placed one.
  EXPECT_EQ(load_preset(dir / "undone.json").document.widgets, created_doc.document.widgets);
  EXPECT_EQ(load_preset(dir / "redone.json").document, saved.document);
  EXPECT_EQ(read_json(dir / "redone_state.json")["redo_steps"], 0);

  // Screenshots: the render view shows the volume, the histograms are drawn, and "classify here"
  // changed the render and the 2D editor but not the 1D editor (a 2D widget moved).
  const RgbaImage shot_probed = read_png(dir / "probed.png"), shot_classified = read_png(dir / "classified.png"),
                  shot_undone = read_png(dir / "undone.png");
  ASSERT_EQ(shot_probed.width, 1280);
  ASSERT_EQ(shot_probed.height, 800);
  const Rect view = panel(probed, "render_view"), editor_2d = panel(probed, "editor_2d"), editor_1d = panel(probed, "editor_1d");
  EXPECT_GT(fraction_unlike(shot_probed, view, {0.f, 0.f, 0.f}, 0.05f), 0.15) << "the phantom covers the view's middle";
  EXPECT_GT(distinct_levels(shot_probed, editor_2d), 40u) << "the 2D histogram's log counts";
  EXPECT_GT(fraction_unlike(shot_probed, editor_1d, {1.f, 1.f, 1.f}, 0.02f), 0.2) << "histogram bars";
  EXPECT_GT(1.0 - fraction_unlike(shot_probed, editor_1d, {1.f, 1.f, 1.f}, 0.02f), 0.1) << "the white background";
  // The moved triangle changes part of the phantom: a clear change where it lies (max), about 1 %
  // on average over the whole view (0.010 measured; the threshold leaves room for llvmpipe's
  // timing of the reduced frames).
  EXPECT_GT(difference(shot_probed, shot_classified, view).first, 0.1) << "the render follows the moved widget";
  EXPECT_GT(difference(shot_probed, shot_classified, view).second, 0.004) << "the render follows the moved widget";
  EXPECT_GT(difference(shot_probed, shot_classified, editor_2d).first, 0.2);
  EXPECT_EQ(difference(shot_probed, shot_classified, editor_1d).first, 0.0);
  Rect image = view;
  image.y1 -= 24;  // above the line with the frame time
  EXPECT_LE(difference(shot_probed, shot_undone, image).first, 2.0 / 255.0) << "undo restores the render";
}

TEST(Gui, TheViewOrbitsZoomsPansResetsAndDrawsReducedWhileDragging) {
  TFWB_REQUIRE_XVFB();
  test::TempDir dir;
  const auto r = run_gui(dir, R"(set slices_per_voxel 1
wait 2
move 288 400
press
move 348 400 5
dump_state dragging.json
release
wait 2
dump_state orbited.json
scroll 288 400 2
wait 1
dump_state zoomed.json
drag 288 400 318 380 middle 4
wait 1
key_down shift
drag 288 400 258 400 left 4
key_up shift
wait 1
dump_state panned.json
key r
wait 1
dump_state reset.json
move 280 400
key_down p
move 300 390 2
key_up p
wait 1
dump_state held_probe.json
resize 1000 700
wait 3
dump_state resized.json
quit
)");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json dragging = read_json(dir / "dragging.json"), orbited = read_json(dir / "orbited.json");
  // While dragging: at most half the size and a quarter of the slice rate, preint drawn as post;
  // below those, the pixels and the rate cut by the same factor (interactive_settings' load,
  // steered by the reduced frames' times).
  EXPECT_FALSE(dragging["render"]["full_quality"].get<bool>());
  EXPECT_EQ(dragging["render"]["mode"], "post");
  const double half = orbited["render"]["width"].get<int>() / 2;
  const double side = dragging["render"]["width"].get<int>() / half;
  const double rate = dragging["render"]["slices_per_voxel"].get<double>() / 0.25;
  EXPECT_LE(side, 1.0);
  EXPECT_GE(dragging["render"]["width"].get<int>(), 64);
  EXPECT_LE(rate, 1.0);
  EXPECT_NEAR(side * side, rate, 2.0 / half) << "pixels and rate reduced alike";
  // After the drag: full quality again, the camera turned by 0.4 degrees per pixel (60 pixels).
  EXPECT_TRUE(orbited["render"]["full_quality"].get<bool>());
  EXPECT_EQ(orbited["render"]["mode"], "preint");
  EXPECT_DOUBLE_EQ(orbited["render"]["slices_per_voxel"].get<double>(), 1.0);
  EXPECT_NEAR(orbited["camera"]["azimuth_deg"].get<double>(), 30.0 - 24.0, 1e-9);
  EXPECT_NEAR(orbited["camera"]["elevation_deg"].get<double>(), 20.0, 1e-9);
  EXPECT_TRUE(orbited["probe"].is_null()) << "a drag is not a click: no probe";
  EXPECT_NEAR(read_json(dir / "zoomed.json")["camera"]["zoom"].get<double>(), 1.12 * 1.12, 1e-9);
  // Middle drag right/up and shift drag left: the pan follows the pointer.
  const nlohmann::json panned = read_json(dir / "panned.json");
  EXPECT_NEAR(panned["camera"]["azimuth_deg"].get<double>(), 6.0, 1e-9) << "a shift drag pans, it does not orbit";
  EXPECT_NE(panned["camera"]["pan_mm"][1].get<double>(), 0.0);
  EXPECT_NEAR(panned["camera"]["pan_mm"][0].get<double>(), 0.0, 1e-9) << "30 px right, then 30 px left";
  const nlohmann::json reset = read_json(dir / "reset.json");
  EXPECT_EQ(reset["camera"]["azimuth_deg"], 30.0);
  EXPECT_EQ(reset["camera"]["zoom"], 1.0);
  EXPECT_EQ(reset["camera"]["pan_mm"][1], 0.0);
  // Holding P probes under the pointer as it moves.
  const nlohmann::json held = read_json(dir / "held_probe.json");
  ASSERT_FALSE(held["probe"].is_null());
  EXPECT_EQ(held["probe"]["view_px"][0], 300.0);
  EXPECT_EQ(held["probe"]["view_px"][1], 390.0 - panel(held, "render_view").y0);
  EXPECT_GT(held["probe"]["samples"].get<int>(), 10);
  // A resized window keeps every panel inside it, the render view left of the editors.
  const nlohmann::json resized = read_json(dir / "resized.json");
  EXPECT_EQ(resized["display"][0], 1000.0);
  EXPECT_EQ(resized["display"][1], 700.0);
  const Rect view = panel(resized, "render_view"), e2 = panel(resized, "editor_2d"), e1 = panel(resized, "editor_1d");
  EXPECT_LE(view.x1, e2.x0);
  EXPECT_LE(e2.y1, e1.y0);
  EXPECT_LE(e2.x1, 1000);
  EXPECT_LE(view.y1, 700);
  EXPECT_GT(view.x1 - view.x0, 300);
  EXPECT_EQ(resized["render"]["width"], view.x1 - view.x0) << "the render follows the view's new size";
}

TEST(Gui, MouseAndKeysPaintAddPointsUndoRedoDeleteSetLightingOpenAndImport) {
  TFWB_REQUIRE_XVFB();
  test::TempDir dir;
  write_text(dir / "pv.json", R"([{"Name": "two points", "ColorSpace": "RGB", "RGBPoints": [-1000, 0, 0, 1, 1000, 1, 0, 0],
                                  "Points": [-1000, 0, 0.5, 0, 1000, 0.8, 0.5, 0]}])");
  const auto r = run_gui(dir, R"(set mode post
set shading off
wait 2
key 6
tf_drag 0.2 0.2 0.3 0.3
wait 1
tf1d_drag 0.5 0.3 0.6 0.4
wait 1
save_preset painted.json
key ctrl+z
wait 1
save_preset undone.json
key ctrl+shift+z
wait 1
create_widget gaussian 0.5 0.5
wait 1
key delete
wait 1
set lighting shadows
set blur_angle_deg 45
set phase_g 0.3
wait 1
save_preset final.json
dump_state final_state.json
tool select
create_widget box 0.5 0.5
tf_drag 0.55 0.6 0.65 0.7
save_preset resaved.json
create_widget gaussian1d 0.3
tf1d_drag 0.3 0.25 0.4 0.25
wait 1
key ctrl+s
wait 1
key ctrl+o
wait 2
type painted.json
key enter
wait 2
dump_state opened.json
tf1d_click 0.6 0.4 right
wait 1
save_preset removed.json
tf_click 0.1 0.9
wait 1
dump_state clicked.json
import_paraview pv.json
wait 1
save_preset imported.json
quit
)");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const TfDocument painted = load_preset(dir / "painted.json").document;
  EXPECT_FALSE(painted.paint.empty()) << "the brush painted into the TF domain";
  // The brush cell under the middle of the stroke moved towards the brush's opacity (0.5).
  const PaintLayer& paint = painted.paint;
  const auto cell = [&](double s, double g) {
    return paint.at(static_cast<std::size_t>(std::lround(s * (paint.width - 1))),
                    static_cast<std::size_t>(std::lround(g * (paint.height - 1))));
  };
  EXPECT_GT(cell(0.25, 0.25).alpha, 0.3f);
  EXPECT_EQ(cell(0.8, 0.8).alpha, 0.f);
  // The 1D drag added an opacity point and dragged it to (0.6, 0.4); into an empty channel the
  // first point comes with the two end points (at opacity 0), so it is a peak, not a constant.
  const TfDocument defaults = load_preset(dir / "undone.json").document;
  ASSERT_EQ(painted.channels.opacity.size(), defaults.channels.opacity.size() + (defaults.channels.opacity.empty() ? 3 : 1));
  if (defaults.channels.opacity.empty()) {
    EXPECT_EQ(painted.channels.opacity.front(), (ControlPoint{0.0, {0.0, 0.0, 0.0}}));
    EXPECT_EQ(painted.channels.opacity.back(), (ControlPoint{1.0, {0.0, 0.0, 0.0}}));
  }
  bool found = false;
  for (const ControlPoint& p : painted.channels.opacity)
    found = found || (std::abs(p.s - 0.6) < 0.005 && std::abs(p.value[0] - 0.4) < 0.01);
  EXPECT_TRUE(found);
  EXPECT_FALSE(defaults.paint.empty()) << "Ctrl+Z undid only the control point";
  // Ctrl+Shift+Z redid it; the Gaussian was created and deleted with the Delete key.
  const TfDocument final_doc = load_preset(dir / "final.json").document;
  EXPECT_EQ(final_doc.channels, painted.channels);
  EXPECT_EQ(final_doc.widgets, painted.widgets);
  EXPECT_EQ(final_doc.render.lighting, Lighting::Shadows);
  EXPECT_EQ(final_doc.render.blur_angle_deg, 45.0);
  EXPECT_DOUBLE_EQ(final_doc.render.phase_g, 0.3);
  EXPECT_EQ(final_doc.render.mode, RenderMode::Post);
  EXPECT_EQ(read_json(dir / "final_state.json")["tool"], "brush");
  // Ctrl+S saved the current file (resaved.json) with the 1D Gaussian dragged by its body to 0.4.
  const TfDocument resaved = load_preset(dir / "resaved.json").document;
  const Widget* g1 = find_kind(resaved, "gaussian1d");
  ASSERT_NE(g1, nullptr);
  const double pixel_s = 1.0 / (panel(read_json(dir / "final_state.json"), "editor_1d").x1 -
                                panel(read_json(dir / "final_state.json"), "editor_1d").x0);
  EXPECT_NEAR(std::get<Gaussian1D>(g1->shape).center, 0.4, 2.0 * pixel_s);
  // The box's top right corner handle, dragged from (0.55, 0.6) to (0.65, 0.7), resized it.
  const Widget* box = find_kind(resaved, "box");
  ASSERT_NE(box, nullptr);
  const auto& b = std::get<Box2D>(box->shape);
  EXPECT_NEAR(b.s_hi, 0.65, 0.005);
  EXPECT_NEAR(b.g_hi, 0.7, 0.01);
  EXPECT_NEAR(b.s_lo, 0.45, 1e-9);
  EXPECT_NEAR(b.g_lo, 0.4, 1e-9);
  // Ctrl+O, the path typed into the dialog, Enter: painted.json is open.
  const nlohmann::json opened = read_json(dir / "opened.json");
  EXPECT_EQ(opened["preset_path"], "painted.json") << opened["status"];
  EXPECT_EQ(preset_from_json(opened["document"].dump(), "opened.json").document, painted);
  // A right click on the 1D point removes it; a click on the default ramp's body selects it.
  EXPECT_EQ(load_preset(dir / "removed.json").document.channels.opacity.size(), painted.channels.opacity.size() - 1);
  EXPECT_EQ(read_json(dir / "clicked.json")["selection"], nlohmann::json::array({1}));
  // The ParaView preset's two points over the phantom's window, kept render settings.
  const Preset imported = load_preset(dir / "imported.json");
  EXPECT_EQ(imported.name, "two points");
  EXPECT_EQ(imported.document.channels.opacity.size(), 2u);
  EXPECT_EQ(imported.document.render.mode, RenderMode::Post);
}

// The light direction arcball and the render settings' sliders driven by the mouse, at the
// places the panels drew them (move_to ITEM, the rectangles in dump_state's "items"): a drag
// turns the light the way the arcball predicts and keeps it unit length, a slider follows the
// drag's direction, and undo takes back each drag (its click included) as one step.
TEST(Gui, MouseDragsTurnTheLightArcballAndMoveTheRenderSettingsSliders) {
  TFWB_REQUIRE_XVFB();
  test::TempDir dir;
  const auto r = run_gui(dir, R"(set mode mip
set shading off
wait 2
move_to render_settings
press
release
wait 2
dump_state tab.json
move_to light_direction
press
move_to light_direction 20 0 5
release
wait 1
save_preset light_right.json
press
move_to light_direction 20 -20 5
release
wait 1
save_preset light_up.json
undo
save_preset light_undone.json
move_to slices_per_voxel -40 0
press
wait 1
save_preset rate_pressed.json
move_to slices_per_voxel 40 0 6
release
wait 1
save_preset rate_right.json
press
move_to slices_per_voxel -60 0 6
release
wait 1
save_preset rate_left.json
undo
save_preset rate_undone_once.json
undo
save_preset rate_undone.json
move_to blur_angle_deg -30 0
press
move_to blur_angle_deg 30 0 6
release
wait 1
save_preset blur.json
set mode preint
wait 1
dump_state preint.json
quit
)");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json tab = read_json(dir / "tab.json");
  for (const char* item : {"light_direction", "slices_per_voxel", "blur_angle_deg", "phase_g"})
    EXPECT_TRUE(tab["items"].contains(item)) << item << " is drawn once its tab is open: " << tab["items"];
  const auto ball = tab["items"]["light_direction"].get<std::vector<double>>();
  ASSERT_EQ(ball.size(), 4u);
  ASSERT_EQ(ball[2] - ball[0], ball[3] - ball[1]) << "the arcball's disc is wholly visible";
  const double radius_px = 0.5 * (ball[2] - ball[0]);

  // Pressed at the disc's centre (the sphere's pole, where the light points: +z) and dragged 20
  // px right, the light turns to the sphere point under the pointer: toward +x, in the x-z plane.
  const auto light = [&](const char* file) { return load_preset(dir / file).document.render.light_direction; };
  const auto length = [](const std::array<double, 3>& d) { return std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]); };
  const double u = 20.0 / radius_px, w = std::sqrt(1.0 - u * u);
  const std::array<double, 3> right = light("light_right.json");
  EXPECT_GT(right[0], 0.3);
  EXPECT_NEAR(right[0], u, 1e-4);
  EXPECT_NEAR(right[1], 0.0, 1e-4);
  EXPECT_NEAR(right[2], w, 1e-4);
  EXPECT_NEAR(length(right), 1.0, 1e-9);
  // Pressed there again (the sphere point (u, 0) is where the light points now) and dragged 20 px
  // up, it turns on to the sphere point (u, u): toward +y.
  const std::array<double, 3> up = light("light_up.json");
  EXPECT_GT(up[1], 0.3);
  EXPECT_NEAR(up[0], u, 1e-4);
  EXPECT_NEAR(up[1], u, 1e-4);
  EXPECT_NEAR(up[2], std::sqrt(1.0 - 2.0 * u * u), 1e-4);
  EXPECT_NEAR(length(up), 1.0, 1e-9);
  EXPECT_EQ(light("light_undone.json"), right) << "undo takes back the whole drag";

  // The slice-rate slider (logarithmic, 0.25 to 8): left of its middle below sqrt(0.25 * 8),
  // right of it above; each drag moves the value its way; one undo per drag, click included.
  const auto rate = [&](const char* file) { return load_preset(dir / file).document.render.slices_per_voxel; };
  const double middle = std::sqrt(0.25 * 8.0);
  EXPECT_LT(rate("rate_pressed.json"), middle);
  EXPECT_GT(rate("rate_right.json"), middle);
  EXPECT_LT(rate("rate_left.json"), rate("rate_pressed.json")) << "dragged further left than it was pressed";
  EXPECT_EQ(rate("rate_undone_once.json"), rate("rate_right.json"));
  EXPECT_EQ(rate("rate_undone.json"), 2.0) << "the default rate, before the first drag";
  // The blur angle (linear, 0 to 90 degrees), dragged right of its middle; phase g untouched.
  const RenderSettings blurred = load_preset(dir / "blur.json").document.render;
  EXPECT_GT(blurred.blur_angle_deg, 45.0);
  EXPECT_EQ(blurred.phase_g, 0.0);

  // A state dump waits for the pre-integration table built in the background: the view shows preint.
  const nlohmann::json preint = read_json(dir / "preint.json");
  EXPECT_EQ(preint["render"]["mode"], "preint");
  EXPECT_FALSE(preint["render"]["table_pending"].get<bool>());
  EXPECT_TRUE(preint["render"]["full_quality"].get<bool>());
}

TEST(Gui, AutosaveRestoresTheDocumentAfterACrash) {
  TFWB_REQUIRE_XVFB();
  test::TempDir dir;
  const std::filesystem::path state = dir / "state" / "tfwb";
  // A session that makes a change and then is killed: no clean end (the long wait keeps it alive,
  // since a script ends the session when it runs out of lines).
  write_text(dir / "script.txt", "set mode mip\ncreate_widget box 0.3 0.3\nwait 2\nwait 100000\n");
  const std::string background = "cd " + quoted(dir.path()) + " && XDG_STATE_HOME=" + quoted(dir / "state") +
                                 " " + test::under_xvfb() + " " + test::tfwb_exe() +
                                 " gui synthetic:phantom --script script.txt > crashed.log 2>&1 &";
  ASSERT_EQ(std::system(background.c_str()), 0);
  long pid = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    if (std::filesystem::exists(state / "session.txt") && std::filesystem::exists(state / "autosave.json") &&
        read_text(state / "autosave.json").find("\"box\"") != std::string::npos) {
      std::istringstream marker(read_text(state / "session.txt"));
      std::string word;
      marker >> word >> pid;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  ASSERT_GT(pid, 0) << "the session autosaved the box: " << read_text(dir / "crashed.log");
  ASSERT_EQ(::kill(static_cast<pid_t>(pid), SIGKILL), 0);
  while (::kill(static_cast<pid_t>(pid), 0) == 0) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  EXPECT_TRUE(std::filesystem::exists(state / "session.txt")) << "a crash leaves the marker";

  // The next start restores the box and says so; the document counts as unsaved.
  auto r = run_gui(dir, "dump_state restored.json\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("restored"), std::string::npos) << r.output;
  const nlohmann::json restored = read_json(dir / "restored.json");
  EXPECT_TRUE(restored["restored"].get<bool>());
  EXPECT_TRUE(restored["unsaved"].get<bool>());
  const Preset doc = preset_from_json(restored["document"].dump(), "restored.json");
  EXPECT_NE(find_kind(doc.document, "box"), nullptr);
  EXPECT_EQ(doc.document.render.mode, RenderMode::Mip);
  EXPECT_FALSE(std::filesystem::exists(state / "session.txt")) << "a clean end removes the marker";

  // After a clean end nothing is restored.
  r = run_gui(dir, "dump_state clean.json\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("restored"), std::string::npos) << r.output;
  EXPECT_FALSE(read_json(dir / "clean.json")["restored"].get<bool>());
  EXPECT_EQ(find_kind(preset_from_json(read_json(dir / "clean.json")["document"].dump(), "clean.json").document, "box"), nullptr);

  // A marker of a live process (this test) is another running session: no restore, no autosave.
  write_text(state / "session.txt", "pid " + std::to_string(::getpid()) + "\nvolume synthetic:phantom\n");
  r = run_gui(dir, "dump_state shared.json\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json shared = read_json(dir / "shared.json");
  EXPECT_FALSE(shared["autosave"]["enabled"].get<bool>());
  EXPECT_NE(shared["autosave"]["message"].get<std::string>().find("another"), std::string::npos) << shared["autosave"];
  EXPECT_TRUE(std::filesystem::exists(state / "session.txt")) << "the other session's marker stays";
}

// Every registered shape is created by its name from a script, and every 2D shape by its tool
// (a drag sizes it, then the tool goes back to select): the workbench lists what the registry holds.
TEST(Gui, ScriptsCreateEveryRegisteredShapeByNameAndByItsTool) {
  TFWB_REQUIRE_XVFB();
  test::TempDir dir;
  std::string script = "wait 2\n";
  for (const ShapeInfo& s : registered_shapes()) script += std::string("create_widget ") + s.name + " 0.3 0.3\n";
  script += "wait 1\nsave_preset named.json\n";
  for (const ShapeInfo& s : registered_shapes())
    if (s.dimensions == 2) script += std::string("tool ") + s.name + "\ntf_drag 0.6 0.5 0.7 0.6\nwait 1\n";
  script += "save_preset tools.json\ndump_state state.json\nquit\n";
  const auto r = run_gui(dir, script);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const TfDocument named = load_preset(dir / "named.json").document;
  const TfDocument tools = load_preset(dir / "tools.json").document;
  const auto count = [](const TfDocument& d, const char* kind) {
    return std::count_if(d.widgets.begin(), d.widgets.end(), [&](const Widget& w) { return std::string(shape_name(w.shape)) == kind; });
  };
  for (const ShapeInfo& s : registered_shapes()) {
    EXPECT_NE(find_kind(named, s.name), nullptr) << s.name;
    EXPECT_EQ(count(tools, s.name) - count(named, s.name), s.dimensions == 2 ? 1 : 0) << s.name << ": one more by its tool";
  }
  EXPECT_EQ(read_json(dir / "state.json")["tool"], "select");
}

TEST(Gui, AFailingScriptActionNamesItsLineAndEndsCleanly) {
  TFWB_REQUIRE_XVFB();
  test::TempDir dir;
  const auto r = run_gui(dir, "set mode mip\nwait 1\nclassify_here\n");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("line 3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("probe"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "state" / "tfwb" / "session.txt"));
  const auto missing = run_gui(dir, "set mode mip\nload_preset nothere.json\n");
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.output.find("nothere.json"), std::string::npos) << missing.output;
}

// The surface scalar switch through the script's set action: the view redraws without it, the
// saved preset holds false, and undo brings it back.
TEST(Gui, SetSurfaceScalarOffRedrawsSavesFalseAndUndoes) {
  TFWB_REQUIRE_XVFB();
  test::TempDir dir;
  const auto r = run_gui(dir, R"(set mode post
set slices_per_voxel 1
wait 2
screenshot on.png
dump_state on.json
set surface_scalar off
wait 2
screenshot off.png
dump_state off.json
save_preset off_preset.json
undo
save_preset undone.json
quit
)");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json on = read_json(dir / "on.json"), off = read_json(dir / "off.json");
  EXPECT_TRUE(on["render"]["shading"].get<bool>()) << "the phantom's preset shades";
  EXPECT_TRUE(on["render"]["surface_scalar"].get<bool>());
  EXPECT_FALSE(off["render"]["surface_scalar"].get<bool>()) << "the view drew a frame without it";
  EXPECT_TRUE(on["render"]["full_quality"].get<bool>() && off["render"]["full_quality"].get<bool>());
  EXPECT_GT(off["render"]["renders"].get<int>(), on["render"]["renders"].get<int>());
  Rect view = panel(off, "render_view");
  view.y1 -= 22;  // not the status line along its bottom (frame time, "shaded (no surface scalar)")
  const auto [max_change, mean_change] = difference(read_png(dir / "on.png"), read_png(dir / "off.png"), view);
  EXPECT_GT(max_change, 0.05);  // measured 0.16
  EXPECT_GT(mean_change, 1e-3);  // measured 4.2e-3, over a view mostly background
  EXPECT_FALSE(load_preset(dir / "off_preset.json").document.render.surface_scalar);
  EXPECT_TRUE(load_preset(dir / "undone.json").document.render.surface_scalar);
}

TEST(Gui, ChangingOnlyTheLightingRedrawsTheViewAndUndoingItToo) {
  TFWB_REQUIRE_XVFB();
  test::TempDir dir;
  const auto r = run_gui(dir, R"(set mode post
set slices_per_voxel 1
wait 2
screenshot none.png
dump_state none.json
set lighting shadows
wait 3
screenshot shadows.png
dump_state shadows.json
undo
wait 3
screenshot undone.png
dump_state undone.json
quit
)");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json none = read_json(dir / "none.json"), shadows = read_json(dir / "shadows.json"),
                       undone = read_json(dir / "undone.json");
  EXPECT_GT(shadows["render"]["renders"].get<int>(), none["render"]["renders"].get<int>()) << "a new frame for the light";
  EXPECT_GT(undone["render"]["renders"].get<int>(), shadows["render"]["renders"].get<int>()) << "and for its undo";
  Rect view = panel(shadows, "render_view");
  view.y1 -= 22;  // not the status line
  const auto [max_lit, mean_lit] = difference(read_png(dir / "none.png"), read_png(dir / "shadows.png"), view);
  EXPECT_GT(max_lit, 0.05);  // the shadows darken the image
  const auto [max_back, mean_back] = difference(read_png(dir / "none.png"), read_png(dir / "undone.png"), view);
  EXPECT_LT(max_back, 1e-6) << "undo draws the unlit image again";
  (void)mean_lit, (void)mean_back;
}

TEST(Gui, EverySettingAScriptCanChangeDrawsANewFrame) {
  TFWB_REQUIRE_XVFB();
  test::TempDir dir;
  // Each change in turn, in a state where it changes the image (blur and phase need translucency,
  // the iso value the iso mode).
  const std::vector<std::string> changes{"mode preint",         "shading off",      "shading on",
                                         "surface_scalar off",  "mode post",        "slices_per_voxel 0.5",
                                         "lighting translucent", "blur_angle_deg 10", "phase_g 0.5",
                                         "lighting none",       "mode iso",         "iso_value 0.6",
                                         "extra_lights 1,0,0,1,0,0"};
  std::string script = "set mode post\nset slices_per_voxel 1\nwait 2\ndump_state 0.json\n";
  for (std::size_t i = 0; i < changes.size(); ++i)
    script += "set " + changes[i] + "\nwait 2\ndump_state " + std::to_string(i + 1) + ".json\n";
  const auto r = run_gui(dir, script + "quit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (std::size_t i = 0; i < changes.size(); ++i) {
    const int before = read_json(dir / (std::to_string(i) + ".json"))["render"]["renders"].get<int>();
    const int after = read_json(dir / (std::to_string(i + 1) + ".json"))["render"]["renders"].get<int>();
    EXPECT_GT(after, before) << "set " << changes[i] << " drew no new frame";
  }
}

TEST(Gui, AScriptWithoutQuitEndsTheSessionWhenItRunsOutOfLines) {
  TFWB_REQUIRE_XVFB();
  test::TempDir dir;
  // `timeout` turns a session that never ends into status 124 instead of a hung test.
  const std::string session = gui_command(dir, "wait 2\nsave_preset end.json\n");  // single quotes only
  const auto r = test::run_command("timeout 60 sh -c \"" + session + "\"");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "end.json"));
}

}  // namespace
TEST(Gui, TheFilesWindowButtonSetsTheValueWindowADicomSeriesSuggests) {
  TFWB_REQUIRE_XVFB();
  TFWB_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const auto r = test::run_command(gui_command_on(quoted(test::shared_data_dir() / "dicom_ct_philips"), dir, R"(wait 2
save_preset before.json
move_to render_settings
press
release
wait 2
scroll 1080 700 -10
wait 2
move_to file_window
press
release
wait 2
save_preset after.json
quit
)"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(read_json(dir / "before.json")["window"].is_null());
  const nlohmann::json window = read_json(dir / "after.json")["window"];
  ASSERT_FALSE(window.is_null()) << r.output;
  EXPECT_DOUBLE_EQ(window["lo"].get<double>(), 0.0);  // WindowCenter 40, WindowWidth 80
  EXPECT_DOUBLE_EQ(window["hi"].get<double>(), 80.0);
}

}  // namespace tfwb
