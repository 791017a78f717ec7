// The workbench's layout holds from 1000x700 up: the same script (widgets of each shape, a probe,
// the contour spectrum, the brush's toolbar, each tab of the settings panel in turn, the help
// window, a preset dialog with an error) runs at 1000x700, 1280x800 and 1920x1080 under Xvfb, and
// at each size nothing a panel draws leaves the part of the panel that shows it (dump_state's
// "clipped_items" is empty), the panels tile the window, the screenshot has the window's size and
// no widget outline or handle is drawn outside its editor's canvas (the window padding around the
// canvases keeps one colour, and so does each column of the 1D editor's colour strips, with widgets
// on the domain's edges and the view zoomed in).
// Skips without xvfb-run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "render/image/image_io.h"
#include "support/gui_script.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

struct Box {
  double x0, y0, x1, y1;
  double area() const { return std::max(0.0, x1 - x0) * std::max(0.0, y1 - y0); }
};
Box box(const nlohmann::json& r) { return {r[0].get<double>(), r[1].get<double>(), r[2].get<double>(), r[3].get<double>()}; }
double overlap_area(const Box& a, const Box& b) {
  return Box{std::max(a.x0, b.x0), std::max(a.y0, b.y0), std::min(a.x1, b.x1), std::min(a.y1, b.y1)}.area();
}

// The states the script dumps, each after the panels it shows were drawn twice.
const char* const kStates[] = {"probe", "inspector", "brush", "render_settings", "boundaries", "suggest", "gallery",
                               "help", "dialog", "zoomed"};

std::string layout_script(int width, int height) {
  const int probe_x = static_cast<int>(width * 0.45 * 0.5), probe_y = height / 2;
  std::string s = "wait 2\nset contour_spectrum on\n";
  // A widget of each shape, some on the domain's edges (their outlines reach past the canvas).
  for (const char* w : {"gaussian 0.3 0.2", "triangle 0.02 0.95", "ramp 0.5 0.5", "box 0.98 0.05", "ellipse 0.7 0.6",
                        "gaussian1d 0.02 0.5", "box1d 0.5 0.5", "ramp1d 0.98 0.5"})
    s += std::string("create_widget ") + w + "\n";
  s += "wait 2\nprobe " + std::to_string(probe_x) + " " + std::to_string(probe_y) + "\nwait 3\n";
  s += "dump_state probe.json\nscreenshot probe.png\n";
  s += "select 5\nwait 3\ndump_state inspector.json\nselect none\n";
  s += "tool brush\nwait 3\ndump_state brush.json\ntool select\n";
  for (const char* tab : {"render_settings", "boundaries", "suggest", "gallery"})
    s += std::string("move_to ") + tab + "\npress\nrelease\nwait 3\ndump_state " + tab + ".json\n";
  s += "key f1\nwait 3\ndump_state help.json\nscreenshot help.png\nkey f1\nwait 1\n";
  s += "key ctrl+o\nwait 2\ntype no/such/folder/with/a/rather/long/name/to/show/in/the/dialog/preset.json\nkey enter\nwait 3\n";
  s += "dump_state dialog.json\nkey escape\nwait 2\n";
  s += "zoom_2d 0.1 0.9 0.1 0.9\nzoom_1d 0.1 0.9\nwait 3\ndump_state zoomed.json\nscreenshot zoomed.png\nquit\n";
  return s;
}

// The panels lie inside the window, do not overlap and cover it.
void expect_tiling(const nlohmann::json& layout, int width, int height) {
  std::vector<std::pair<std::string, Box>> panels;
  for (const auto& [name, rect] : layout.items()) panels.emplace_back(name, box(rect));
  ASSERT_EQ(panels.size(), 7u) << layout.dump();
  double area = 0.0;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    const Box& b = panels[i].second;
    EXPECT_TRUE(b.x0 >= 0.0 && b.y0 >= 0.0 && b.x1 <= width && b.y1 <= height && b.area() > 0.0) << panels[i].first;
    area += b.area();
    for (std::size_t k = 0; k < i; ++k)
      EXPECT_EQ(overlap_area(b, panels[k].second), 0.0) << panels[i].first << " overlaps " << panels[k].first;
  }
  EXPECT_DOUBLE_EQ(area, double(width) * height);
}

// The pixels of the band `outside` (the window padding around a canvas) all have one colour: no
// outline or handle reaches into it.
void expect_plain(const RgbaImage& image, const Box& outside, const std::string& what) {
  const int x0 = std::max(0, int(std::ceil(outside.x0))), x1 = std::min(image.width, int(std::floor(outside.x1)));
  const int y0 = std::max(0, int(std::ceil(outside.y0))), y1 = std::min(image.height, int(std::floor(outside.y1)));
  ASSERT_TRUE(x0 < x1 && y0 < y1) << what;
  const Rgbaf ref = image.at(x0, y0);
  int differing = 0, first_x = -1, first_y = -1;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const Rgbaf p = image.at(x, y);
      if (std::abs(p[0] - ref[0]) + std::abs(p[1] - ref[1]) + std::abs(p[2] - ref[2]) > 3.f / 255.f) {
        if (differing++ == 0) first_x = x, first_y = y;
      }
    }
  EXPECT_EQ(differing, 0) << what << ": " << differing << " pixels differ from the panel's background, the first at (" << first_x
                          << ", " << first_y << ")";
}

// The 1D editor's colour and transport strips (under its canvas) hold the TF's colours only: with
// the opacity channel chosen, each column of each strip has one colour, so no widget outline,
// handle or probe sample from the canvas above reaches into them.
void expect_strips_plain(const RgbaImage& image, const Box& strips) {
  const int x0 = int(std::ceil(strips.x0)) + 1, x1 = int(std::floor(strips.x1)) - 1;
  const int mid = int(std::lround(0.5 * (strips.y0 + strips.y1)));
  int differing = 0, first_x = -1, first_y = -1;
  for (const auto& [y0, y1] : {std::pair{int(std::ceil(strips.y0)) + 1, mid - 1}, std::pair{mid + 1, int(std::floor(strips.y1)) - 1}})
    for (int x = x0; x < x1; ++x) {
      const Rgbaf ref = image.at(x, y0);
      for (int y = y0 + 1; y < y1; ++y) {
        const Rgbaf p = image.at(x, y);
        if (std::abs(p[0] - ref[0]) + std::abs(p[1] - ref[1]) + std::abs(p[2] - ref[2]) > 3.f / 255.f && differing++ == 0)
          first_x = x, first_y = y;
      }
    }
  EXPECT_EQ(differing, 0) << "the 1D editor's strips: " << differing << " pixels drawn over them, the first at (" << first_x << ", "
                          << first_y << ")";
}

void expect_outlines_inside(const RgbaImage& image, const nlohmann::json& state) {
  const Box c2 = box(state["panels"]["editor_2d"]), c1 = box(state["panels"]["editor_1d"]);
  const Box strips = box(state["items"]["colour_strips_1d"]);
  expect_plain(image, {c2.x0 - 6, c2.y0, c2.x0 - 2, c2.y1}, "left of the 2D canvas");
  expect_plain(image, {c2.x1 + 2, c2.y0, c2.x1 + 6, c2.y1}, "right of the 2D canvas");
  expect_plain(image, {c2.x0, c2.y1 + 2, c2.x1, c2.y1 + 6}, "below the 2D canvas");
  expect_plain(image, {c1.x0 - 6, c1.y0, c1.x0 - 2, strips.y1}, "left of the 1D canvas");
  expect_plain(image, {c1.x1 + 2, c1.y0, c1.x1 + 6, strips.y1}, "right of the 1D canvas");
  expect_plain(image, {c1.x0, strips.y1 + 2, c1.x1, strips.y1 + 6}, "below the 1D colour strips");
  expect_strips_plain(image, strips);
}

void check_size(int width, int height) {
  SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
  test::TempDir dir;
  const auto r = test::run_gui_script(
      dir, "synthetic:phantom:48 --width " + std::to_string(width) + " --height " + std::to_string(height), layout_script(width, height),
      "1920x1200x24");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* name : kStates) {
    SCOPED_TRACE(name);
    const nlohmann::json state = nlohmann::json::parse(test::read_text(dir / (std::string(name) + ".json")));
    ASSERT_EQ(state["display"][0].get<double>(), width);
    ASSERT_EQ(state["display"][1].get<double>(), height);
    std::string clipped;
    for (const auto& c : state["clipped_items"]) clipped += "\n  " + c.get<std::string>();
    EXPECT_TRUE(state["clipped_items"].empty()) << "cut off:" << clipped;
    expect_tiling(state["layout"], width, height);
  }
  const nlohmann::json probe = nlohmann::json::parse(test::read_text(dir / "probe.json"));
  EXPECT_FALSE(probe["probe"].is_null()) << "the probe missed the render view";
  const nlohmann::json zoomed = nlohmann::json::parse(test::read_text(dir / "zoomed.json"));
  for (const char* shot : {"probe.png", "help.png", "zoomed.png"}) {
    SCOPED_TRACE(shot);
    const RgbaImage image = read_png(dir / shot);
    EXPECT_EQ(image.width, width);
    EXPECT_EQ(image.height, height);
    if (std::string(shot) != "help.png") expect_outlines_inside(image, std::string(shot) == "zoomed.png" ? zoomed : probe);
  }
}

}  // namespace

TEST(GuiLayout, NothingIsCutAt1000x700) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  check_size(1000, 700);
}

TEST(GuiLayout, NothingIsCutAt1280x800) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  check_size(1280, 800);
}

TEST(GuiLayout, NothingIsCutAt1920x1080) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (scripts/setup.sh installs xvfb and xauth)";
  check_size(1920, 1080);
}

}  // namespace tfwb
