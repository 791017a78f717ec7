// ParaView interchange: ParaView's interpolation in each colour space against references, import
// of presets written in ParaView's layout (lists, names, Lab, Diverging, HSV, Step, opacity
// midpoint/sharpness, the unit-distance opacity mapping) within the documented tolerances,
// rejection of what cannot be imported, and export -> import of the 1D part.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include <nlohmann/json.hpp>

#include "classify/error.h"
#include "classify/tf/optical_model.h"
#include "widgets/paraview_interpolation.h"
#include "widgets/paraview_preset.h"
#include "widgets/rasterize.h"

using namespace tfwb;
using nlohmann::json;

namespace {

double max_channel_difference(const Rgb& a, const Rgb& b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}

// Dense comparison of the imported channels with ParaView's functions over the whole window;
// a prime number of samples keeps off the nodes themselves (where a step's side is a convention:
// ParaView's colour at a node belongs to the segment on its left, tfwb's to the one on its right).
struct Deviation {
  double color = 0.0, opacity = 0.0;
};
Deviation deviation(const TfDocument& doc, const std::vector<PvColorNode>& colors, PvColorSpace space, bool wrap,
                    const std::vector<PvOpacityNode>& opacities, double ratio = 1.0) {
  Deviation d;
  constexpr int kSamples = 9973;
  for (int i = 1; i < kSamples; ++i) {
    const double s = double(i) / kSamples;
    const double x = doc.window->lo + s * (doc.window->hi - doc.window->lo);
    if (!colors.empty())
      d.color = std::max(d.color, max_channel_difference(evaluate(doc.channels.color, Channel::Color, s),
                                                         pv_color_at(colors, x, space, wrap, false)));
    if (!opacities.empty()) {
      const double want = 1.0 - std::pow(1.0 - pv_opacity_at(opacities, x, false), ratio);
      d.opacity = std::max(d.opacity, std::abs(evaluate(doc.channels.opacity, Channel::Opacity, s)[0] - want));
    }
  }
  return d;
}

std::vector<PvColorNode> color_nodes(const json& rgb_points) {
  std::vector<PvColorNode> nodes;
  for (std::size_t i = 0; i < rgb_points.size(); i += 4)
    nodes.push_back({rgb_points[i], {rgb_points[i + 1], rgb_points[i + 2], rgb_points[i + 3]}});
  return nodes;
}
std::vector<PvOpacityNode> opacity_nodes(const json& points) {
  std::vector<PvOpacityNode> nodes;
  for (std::size_t i = 0; i < points.size(); i += 4) nodes.push_back({points[i], points[i + 1], points[i + 2], points[i + 3]});
  return nodes;
}

// ParaView's built-in "Cool to Warm", as its ColorMaps.json lists it.
const char* kCoolToWarm = R"([
  {
    "ColorSpace": "Diverging",
    "Name": "Cool to Warm",
    "NanColor": [1, 1, 0],
    "DefaultMap": true,
    "RGBPoints": [
      0, 0.23137254902, 0.298039215686, 0.752941176471,
      0.5, 0.865, 0.865, 0.865,
      1, 0.705882352941, 0.0156862745098, 0.149019607843
    ]
  }
])";

// A file with three presets, the way ParaView exports several at once.
const char* kThreePresets = R"([
  {
    "Name": "Grey ramp",
    "ColorSpace": "RGB",
    "RGBPoints": [-1000, 0, 0, 0, 2000, 1, 1, 1],
    "Points": [-1000, 0, 0.5, 0, 500, 0.2, 0.5, 0, 2000, 0.8, 0.5, 0]
  },
  {
    "Name": "Lab bone",
    "Creator": "a test",
    "ColorSpace": "Lab",
    "RGBPoints": [0, 0.05, 0.05, 0.4, 120, 0.9, 0.25, 0.1, 300, 1, 1, 0.85],
    "Points": [0, 0, 0.3, 0.6, 120, 0.15, 0.5, 0, 200, 0.15, 0.7, 1, 300, 0.95, 0.5, 0]
  },
  {
    "Name": "HSV rainbow",
    "ColorSpace": "HSV",
    "HSVWrap": 0,
    "RGBPoints": [0, 0, 0, 1, 1, 1, 0, 0],
    "Points": [0, 0, 0.5, 0, 1, 1, 0.5, 0]
  }
])";

}  // namespace

// ---- ParaView's interpolation --------------------------------------------------------------

TEST(ParaViewInterpolation, RgbAndStepAsVtksOwnColorSpaceTest) {
  // VTK's TestColorTransferFunction: red -> blue at 0.5 maps to (128, 0, 128) in RGB, blue in Step.
  const Rgb red{1, 0, 0}, blue{0, 0, 1};
  const Rgb mid = pv_color_between(red, blue, 0.5, PvColorSpace::Rgb, false);
  EXPECT_EQ(int(255 * mid[0] + 0.5), 128);
  EXPECT_EQ(int(255 * mid[2] + 0.5), 128);
  EXPECT_EQ(pv_color_between(red, blue, 0.5, PvColorSpace::Step, false), blue);
  EXPECT_EQ(pv_color_between(red, blue, 1e-9, PvColorSpace::Step, false), blue);
}

TEST(ParaViewInterpolation, LabOfKnownColours) {
  const Rgb white = srgb_to_lab({1, 1, 1});
  EXPECT_NEAR(white[0], 100.0, 1e-9);
  EXPECT_NEAR(white[1], 0.0, 1e-9);
  EXPECT_NEAR(white[2], 0.0, 1e-9);
  const Rgb red = srgb_to_lab({1, 0, 0});  // CIELAB of sRGB red (D65): 53.24, 80.09, 67.20
  EXPECT_NEAR(red[0], 53.24, 0.1);
  EXPECT_NEAR(red[1], 80.09, 0.1);
  EXPECT_NEAR(red[2], 67.20, 0.1);
  const Rgb blue = srgb_to_lab({0, 0, 1});  // 32.30, 79.19, -107.86
  EXPECT_NEAR(blue[0], 32.30, 0.1);
  EXPECT_NEAR(blue[1], 79.19, 0.1);
  EXPECT_NEAR(blue[2], -107.86, 0.1);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 1000; ++i) {
    const Rgb c{u(rng), u(rng), u(rng)};
    // VTK's four-digit XYZ matrices are not exact inverses of each other: their round trip is off by up to 3e-4.
    EXPECT_LT(max_channel_difference(lab_to_srgb(srgb_to_lab(c)), c), 5e-4);
    EXPECT_LT(max_channel_difference(hsv_to_rgb(rgb_to_hsv(c)), c), 1e-12);
  }
  EXPECT_EQ(hsv_to_rgb({0.0, 1.0, 1.0}), (Rgb{1, 0, 0}));
  EXPECT_LT(max_channel_difference(hsv_to_rgb({1.0 / 3.0, 1.0, 1.0}), {0, 1, 0}), 1e-12);
}

TEST(ParaViewInterpolation, DivergingReproducesMorelandsCoolToWarmTable) {
  // Moreland (2009), "Diverging Color Maps for Scientific Visualization": the cool-warm map from
  // (59, 76, 192) to (180, 4, 38), tabulated in 8 bits at t = k / 32 (every fourth entry here).
  const int table[9][3] = {{59, 76, 192},   {98, 130, 234},  {141, 176, 254}, {184, 208, 249}, {221, 221, 221},
                           {245, 196, 173}, {244, 154, 123}, {222, 96, 77},   {180, 4, 38}};
  const Rgb cool{59 / 255.0, 76 / 255.0, 192 / 255.0}, warm{180 / 255.0, 4 / 255.0, 38 / 255.0};
  for (int k = 0; k <= 8; ++k) {
    const Rgb c = pv_color_between(cool, warm, k / 8.0, PvColorSpace::Diverging, false);
    for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(255.0 * c[ch], table[k][ch], 1.5) << "t = " << k / 8.0 << " channel " << ch;
  }
}

TEST(ParaViewInterpolation, HsvTakesTheShortWayOnlyWithWrap) {
  const Rgb red{1, 0, 0}, magenta{1, 0, 1};  // hues 0 and 5/6
  const Rgb no_wrap = pv_color_between(red, magenta, 0.5, PvColorSpace::Hsv, false);  // hue 5/12: green-ish
  const Rgb wrap = pv_color_between(red, magenta, 0.5, PvColorSpace::Hsv, true);      // hue 11/12: pink
  EXPECT_LT(max_channel_difference(rgb_to_hsv(no_wrap), {5.0 / 12, 1, 1}), 1e-12);
  EXPECT_LT(max_channel_difference(rgb_to_hsv(wrap), {11.0 / 12, 1, 1}), 1e-12);
}

TEST(ParaViewInterpolation, OpacityMidpointAndSharpness) {
  const PvOpacityNode a{0.0, 0.2, 0.5, 0.0}, b{1.0, 0.8, 0.5, 0.0};
  EXPECT_DOUBLE_EQ(pv_opacity_between(a, b, 0.25), 0.35);  // linear
  PvOpacityNode m = a;
  m.midpoint = 0.2;  // the average of the ends is reached at t = 0.2
  EXPECT_NEAR(pv_opacity_between(m, b, 0.2), 0.5, 1e-12);
  EXPECT_NEAR(pv_opacity_between(m, b, 0.1), 0.35, 1e-12);
  PvOpacityNode step = a;
  step.sharpness = 1.0;
  step.midpoint = 0.7;
  EXPECT_EQ(pv_opacity_between(step, b, 0.69), 0.2);
  EXPECT_EQ(pv_opacity_between(step, b, 0.71), 0.8);
  PvOpacityNode sharp = a;
  sharp.sharpness = 0.5;
  EXPECT_NEAR(pv_opacity_between(sharp, b, 0.5), 0.5, 1e-12);  // still through the average
  EXPECT_LT(pv_opacity_between(sharp, b, 0.25), 0.35);         // flatter near the ends
  EXPECT_GT(pv_opacity_between(sharp, b, 0.75), 0.65);
  for (double t = 0; t <= 1.0; t += 0.01) {
    const double v = pv_opacity_between(sharp, b, t);
    EXPECT_GE(v, 0.2);
    EXPECT_LE(v, 0.8);
  }
}

// ---- import --------------------------------------------------------------------------------

TEST(ParaViewImport, RgbPresetKeepsItsNodesAndTakesItsRangeAsTheWindow) {
  const ParaViewImport imp = import_paraview_preset(kThreePresets, "three.json");
  EXPECT_EQ(imp.index, 0u);
  EXPECT_EQ(imp.available, (std::vector<std::string>{"Grey ramp", "Lab bone", "HSV rainbow"}));
  const TfDocument& d = imp.preset.document;
  ASSERT_TRUE(d.window);
  EXPECT_EQ(d.window->lo, -1000.0);
  EXPECT_EQ(d.window->hi, 2000.0);
  ASSERT_EQ(d.channels.color.size(), 2u);
  EXPECT_EQ(d.channels.color[0].s, 0.0);
  EXPECT_EQ(d.channels.color[1].s, 1.0);
  ASSERT_EQ(d.channels.opacity.size(), 3u);  // linear segments stay as they are
  EXPECT_DOUBLE_EQ(d.channels.opacity[1].s, 0.5);
  EXPECT_DOUBLE_EQ(d.channels.opacity[1].value[0], 0.2);
  EXPECT_EQ(imp.preset.name, "Grey ramp");
  EXPECT_FALSE(imp.preset.description.empty());
  EXPECT_FALSE(preset_problem(imp.preset));
}

TEST(ParaViewImport, ByNameFromAList) {
  ParaViewImportOptions o;
  o.name = "HSV rainbow";
  const ParaViewImport imp = import_paraview_preset(kThreePresets, "three.json", o);
  EXPECT_EQ(imp.index, 2u);
  EXPECT_EQ(imp.preset.name, "HSV rainbow");
  o.name = "Nope";
  try {
    import_paraview_preset(kThreePresets, "three.json", o);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(e.message().find("'Lab bone'"), std::string::npos) << e.what();
  }
}

TEST(ParaViewImport, LabColoursAndShapedOpacityWithinTolerance) {
  ParaViewImportOptions o;
  o.name = "Lab bone";
  const ParaViewImport imp = import_paraview_preset(kThreePresets, "three.json", o);
  const json j = json::parse(kThreePresets)[1];
  const Deviation dev = deviation(imp.preset.document, color_nodes(j["RGBPoints"]), PvColorSpace::Lab, false,
                                  opacity_nodes(j["Points"]));
  EXPECT_LE(dev.color, kPvColorTolerance);
  EXPECT_LE(dev.opacity, kPvOpacityTolerance);
  EXPECT_GT(imp.preset.document.channels.color.size(), 3u);  // Lab needed samples ...
  EXPECT_LT(imp.preset.document.channels.color.size(), 200u);  // ... but not thousands
  // The sharpness-1 segment (200..300, midpoint 0.7) is an exact step at x = 270.
  const double s_step = 270.0 / 300.0;
  EXPECT_EQ(evaluate(imp.preset.document.channels.opacity, Channel::Opacity, s_step - 1e-9)[0], 0.15);
  EXPECT_EQ(evaluate(imp.preset.document.channels.opacity, Channel::Opacity, s_step + 1e-9)[0], 0.95);
  EXPECT_FALSE(imp.notes.empty());
}

TEST(ParaViewImport, DivergingCoolToWarmWithinTolerance) {
  const ParaViewImport imp = import_paraview_preset(kCoolToWarm, "ctw.json");
  EXPECT_EQ(imp.preset.name, "Cool to Warm");
  const json j = json::parse(kCoolToWarm)[0];
  const Deviation dev = deviation(imp.preset.document, color_nodes(j["RGBPoints"]), PvColorSpace::Diverging, false, {});
  EXPECT_LE(dev.color, kPvColorTolerance);
  EXPECT_GT(dev.color, 0.0);
  // No opacity in the preset: the channel stays empty, with a note saying so (and about NanColor).
  EXPECT_TRUE(imp.preset.document.channels.opacity.empty());
  bool nan_note = false;
  for (const auto& n : imp.notes) nan_note = nan_note || n.find("NanColor") != std::string::npos;
  EXPECT_TRUE(nan_note);
}

TEST(ParaViewImport, HsvAndStepColourSpaces) {
  ParaViewImportOptions o;
  o.name = "HSV rainbow";
  const ParaViewImport hsv = import_paraview_preset(kThreePresets, "three.json", o);
  const json j = json::parse(kThreePresets)[2];
  EXPECT_LE(deviation(hsv.preset.document, color_nodes(j["RGBPoints"]), PvColorSpace::Hsv, false, {}).color,
            kPvColorTolerance);
  // Blue -> red without wrap passes through green (hue 2/3 -> 0).
  EXPECT_GT(evaluate(hsv.preset.document.channels.color, Channel::Color, 0.5)[1], 0.9);

  const char* step = R"({"Name": "Steps", "ColorSpace": "Step",
                         "RGBPoints": [0, 1, 0, 0, 10, 0, 1, 0, 20, 0, 0, 1]})";
  const ParaViewImport st = import_paraview_preset(step, "step.json");
  const auto& c = st.preset.document.channels.color;
  EXPECT_EQ(evaluate(c, Channel::Color, 0.25), (Rgb{0, 1, 0}));  // (0, 10]: the right node's colour
  EXPECT_EQ(evaluate(c, Channel::Color, 0.75), (Rgb{0, 0, 1}));
  EXPECT_EQ(evaluate(c, Channel::Color, 0.0), (Rgb{0, 1, 0}));
  EXPECT_LE(deviation(st.preset.document, color_nodes(json::parse(step)["RGBPoints"]), PvColorSpace::Step, false, {}).color,
            1e-12);
}

TEST(ParaViewImport, OpacityPerUnitDistanceBecomesOpacityPerL0) {
  // l0 = 0.4 mm (the volume's smallest spacing): alpha = 1 - (1 - alpha_pv)^0.4, no longer
  // linear between the nodes, so points are added until it is within tolerance.
  ParaViewImportOptions o;
  o.l0_mm = 0.4;
  const ParaViewImport imp = import_paraview_preset(kThreePresets, "three.json", o);
  const json j = json::parse(kThreePresets)[0];
  const Deviation dev = deviation(imp.preset.document, {}, PvColorSpace::Rgb, false, opacity_nodes(j["Points"]), 0.4);
  EXPECT_LE(dev.opacity, kPvOpacityTolerance);
  EXPECT_GT(imp.preset.document.channels.opacity.size(), 3u);
  // At a node the mapping is exact: 0.8 per mm is 1 - 0.2^0.4 per 0.4 mm.
  EXPECT_NEAR(imp.preset.document.channels.opacity.back().value[0], 1.0 - std::pow(0.2, 0.4), 1e-12);
  EXPECT_NEAR(imp.preset.document.channels.opacity.back().value[0], corrected_alpha(0.8, 1.0, 0.4), 1e-12);
}

TEST(ParaViewImport, AUserWindowCutsOrExtendsThePreset) {
  ParaViewImportOptions o;
  o.window = ValueWindow{0.0, 1000.0};  // inside the preset's -1000 .. 2000
  const ParaViewImport cut = import_paraview_preset(kThreePresets, "three.json", o);
  const auto& c = cut.preset.document.channels.color;
  ASSERT_EQ(c.size(), 2u);
  EXPECT_NEAR(c.front().value[0], 1.0 / 3.0, 1e-12);  // grey at x = 0
  EXPECT_NEAR(c.back().value[0], 2.0 / 3.0, 1e-12);   // at x = 1000
  o.window = ValueWindow{-2000.0, 4000.0};  // wider: constant beyond the preset's ends
  const ParaViewImport wide = import_paraview_preset(kThreePresets, "three.json", o);
  const auto& w = wide.preset.document.channels.color;
  EXPECT_DOUBLE_EQ(w.front().s, 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(w.back().s, 4.0 / 6.0);
  EXPECT_EQ(evaluate(w, Channel::Color, 0.0), (Rgb{0, 0, 0}));
  EXPECT_EQ(evaluate(w, Channel::Color, 1.0), (Rgb{1, 1, 1}));
}

TEST(ParaViewImport, RescaleStretchesTheRangeOntoTheWindow) {
  ParaViewImportOptions o;
  o.window = ValueWindow{0.0, 255.0};
  o.rescale = true;
  const ParaViewImport imp = import_paraview_preset(kCoolToWarm, "ctw.json", o);
  EXPECT_EQ(imp.preset.document.window->hi, 255.0);
  EXPECT_LT(max_channel_difference(evaluate(imp.preset.document.channels.color, Channel::Color, 0.5), {0.865, 0.865, 0.865}),
            1e-12);
  o.rescale = true;
  o.window.reset();
  EXPECT_THROW(import_paraview_preset(kCoolToWarm, "ctw.json", o), Error);
}

namespace {
struct BadPv {
  const char* what;
  const char* text;
  const char* position;
  const char* message;
};
}  // namespace

class ParaViewRejects : public ::testing::TestWithParam<BadPv> {};

TEST_P(ParaViewRejects, WithPosition) {
  const BadPv& c = GetParam();
  try {
    import_paraview_preset(c.text, "pv.json");
    FAIL() << c.what;
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "pv.json");
    EXPECT_EQ(e.position(), c.position) << c.what << ": " << e.what();
    EXPECT_NE(e.message().find(c.message), std::string::npos) << c.what << ": " << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ParaViewRejects,
    ::testing::Values(
        BadPv{"categorical", R"([{"Name": "Cat", "IndexedColors": [1, 0, 0, 0, 1, 0], "Annotations": ["0", "a", "1", "b"]}])",
              "/0/IndexedColors", "categorical"},
        BadPv{"not quadruples", R"({"Name": "x", "RGBPoints": [0, 1, 1, 1, 1, 0, 0]})", "/RGBPoints", "multiple of 4"},
        BadPv{"colour above 1", R"({"Name": "x", "RGBPoints": [0, 1, 1.5, 1, 1, 0, 0, 0]})", "/RGBPoints/2", "outside"},
        BadPv{"text as number", R"({"Name": "x", "RGBPoints": [0, 1, "NaN", 1, 1, 0, 0, 0]})", "/RGBPoints/2",
              "expected a number"},
        BadPv{"midpoint above 1", R"({"Name": "x", "Points": [0, 0, 2, 0, 1, 1, 0.5, 0]})", "/Points/2", "outside"},
        BadPv{"negative sharpness", R"({"Name": "x", "Points": [0, 0, 0.5, -1, 1, 1, 0.5, 0]})", "/Points/3",
              "outside"},
        BadPv{"first in the list empty", R"([{}, {"Name": "x", "Points": [0, 0, 0.5, 0, 1, 1, 0.5, 0]}])", "/0",
              "neither RGBPoints"},
        BadPv{"unknown colour space", R"({"Name": "x", "ColorSpace": "CMYK", "RGBPoints": [0, 1, 1, 1, 1, 0, 0, 0]})",
              "/ColorSpace", "unknown ColorSpace"},
        BadPv{"no functions", R"({"Name": "x", "NanColor": [1, 0, 0]})", "/", "neither RGBPoints"},
        BadPv{"a single value", R"({"Name": "x", "RGBPoints": [5, 1, 1, 1]})", "/", "single value"},
        BadPv{"not a preset", R"("Cool to Warm")", "/", "JSON array"},
        BadPv{"empty list", R"([])", "/", "empty list"},
        BadPv{"malformed", "[\n  {\"Name\": \"x\",\n   \"RGBPoints\": [0, 1, 1, 1 1, 0, 0, 0]}\n]", "line 3, column 29",
              "malformed JSON"}),
    [](const ::testing::TestParamInfo<BadPv>& info) {
      std::string name = info.param.what;
      for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return name;
    });

// ---- export --------------------------------------------------------------------------------

namespace {

Preset channel_preset() {
  Preset p;
  p.name = "Bone";
  p.description = "bone for export";
  TfDocument& d = p.document;
  d.window = ValueWindow{-1024.0, 3071.0};
  d.channels.color = {{0.2, {0.6, 0.3, 0.2}}, {0.5, {0.9, 0.8, 0.7}}, {0.5, {1.0, 1.0, 0.9}}, {0.9, {1.0, 1.0, 1.0}}};
  d.channels.opacity = {{0.3, {0.0, 0.0, 0.0}}, {0.45, {0.6, 0.6, 0.6}}, {0.8, {0.95, 0.95, 0.95}}};
  d.channels.indirect = {{0.0, {0.1, 0.1, 0.1}}};
  Widget tri;
  tri.id = 1;
  tri.shape = Triangle2D{};
  d.widgets.push_back(tri);
  return p;
}

void expect_same_1d(const TfDocument& a, const TfDocument& b, double color_tol, double alpha_tol,
                    std::size_t entries = 1024) {
  const TfTable1D ta = rasterize_1d(a, entries), tb = rasterize_1d(b, entries);
  for (std::size_t i = 0; i < ta.size(); ++i) {
    for (int c = 0; c < 3; ++c) ASSERT_NEAR(ta.entries[i].color[c], tb.entries[i].color[c], color_tol) << i;
    ASSERT_NEAR(ta.entries[i].alpha, tb.entries[i].alpha, alpha_tol) << i;
  }
}

}  // namespace

TEST(ParaViewExport, ParaViewsLayoutWithWhatWasLostSaid) {
  const ParaViewExport ex = export_paraview_preset(channel_preset());
  const json j = json::parse(ex.text);
  ASSERT_TRUE(j.is_array());
  ASSERT_EQ(j.size(), 1u);
  EXPECT_TRUE(looks_like_paraview_preset(j));
  EXPECT_EQ(j[0]["Name"], "Bone");
  EXPECT_EQ(j[0]["ColorSpace"], "RGB");
  EXPECT_EQ(j[0]["RGBPoints"].size() % 4, 0u);
  EXPECT_EQ(j[0]["Points"].size() % 4, 0u);
  // Both functions span the whole window (ParaView rescales each one on its own).
  EXPECT_EQ(j[0]["RGBPoints"][0], -1024.0);
  EXPECT_EQ(j[0]["RGBPoints"][j[0]["RGBPoints"].size() - 4], 3071.0);
  EXPECT_EQ(j[0]["Points"][0], -1024.0);
  EXPECT_EQ(j[0]["Points"][j[0]["Points"].size() - 4], 3071.0);
  const std::string comment = j[0]["Comment"];
  EXPECT_NE(comment.find("2D widget"), std::string::npos);
  EXPECT_NE(comment.find("indirect"), std::string::npos);
  EXPECT_NE(comment.find("render settings"), std::string::npos);
  bool said = false;
  for (const auto& n : ex.notes) said = said || n.find("not carried over") != std::string::npos;
  EXPECT_TRUE(said);
}

TEST(ParaViewExport, ThenImportGivesBackThe1DPart) {
  for (double l0 : {1.0, 0.8125, 2.397}) {
    SCOPED_TRACE(l0);
    const Preset original = channel_preset();
    ParaViewExportOptions eo;
    eo.l0_mm = l0;
    const ParaViewExport ex = export_paraview_preset(original, eo);
    ParaViewImportOptions io;
    io.l0_mm = l0;
    const ParaViewImport back = import_paraview_preset(ex.text, "export.json", io);
    EXPECT_EQ(back.preset.document.window->lo, original.document.window->lo);
    EXPECT_EQ(back.preset.document.window->hi, original.document.window->hi);
    TfDocument only_1d = original.document;
    only_1d.widgets.clear();
    // Colour is exact RGB; opacity went through the nonlinear mapping twice.
    expect_same_1d(only_1d, back.preset.document, 1e-6, 2 * kPvOpacityTolerance);
    if (l0 == 1.0) expect_same_1d(only_1d, back.preset.document, 1e-6, 1e-6);
  }
}

TEST(ParaViewExport, OneDWidgetsAreBakedIntoThePoints) {
  Preset p = channel_preset();
  Widget g;
  g.id = 2;
  g.shape = Gaussian1D{0.65, 0.05};
  g.style.color = {0.2, 0.4, 1.0};
  g.style.opacity = 0.7;
  p.document.widgets.push_back(g);
  p.document.widgets.erase(p.document.widgets.begin());  // keep only the 1D widget
  const ParaViewExport ex = export_paraview_preset(p);
  const ParaViewImport back = import_paraview_preset(ex.text, "export.json");
  // Exact at the entries of the table that was exported (the document's resolution).
  expect_same_1d(p.document, back.preset.document, 1.0 / 1024 + 1e-6, kPvOpacityTolerance, p.document.resolution.entries_1d);
}

TEST(ParaViewExport, WithoutAWindowPositionsAreNormalized) {
  Preset p = channel_preset();
  p.document.window.reset();
  const ParaViewExport ex = export_paraview_preset(p);
  const json j = json::parse(ex.text);
  EXPECT_EQ(j[0]["RGBPoints"][0], 0.0);
  EXPECT_EQ(j[0]["Points"][j[0]["Points"].size() - 4], 1.0);
  ParaViewExportOptions o;
  o.window = ValueWindow{0.0, 255.0};  // e.g. the volume's range
  const json k = json::parse(export_paraview_preset(p, o).text);
  EXPECT_EQ(k[0]["RGBPoints"][0], 0.0);
  EXPECT_EQ(k[0]["Points"][k[0]["Points"].size() - 4], 255.0);
}
