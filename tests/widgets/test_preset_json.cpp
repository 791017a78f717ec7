// tfwb presets: lossless round trips (identical bytes), every kind of malformed preset rejected
// with the JSON path of its fault, atomic saving, and the shipped presets.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <nlohmann/json.hpp>

#include "classify/error.h"
#include "support/expect_error.h"
#include "classify/io/byte_io.h"
#include "support/test_support.h"
#include "widgets/paint_layer.h"
#include "widgets/preset_json.h"

using namespace tfwb;
using nlohmann::json;

namespace {

using test::read_text;

// A document that uses every part of the format: a window, all four channels (with a step), one
// widget of every kind with unusual parameters, a painted layer, odd resolutions, faux shading and
// non-default render settings.
Preset everything_preset() {
  Preset p;
  p.name = "Everything \"quoted\" / slashed ~ and unicode \xc3\xa9";
  p.description = "A test preset with every field set; 0.1 + 0.2 = 0.30000000000000004.";
  TfDocument& d = p.document;
  d.window = ValueWindow{-1024.0, 3071.0};
  d.channels.color = {{0.0, {0.1, 0.2, 0.3}}, {0.25, {1.0, 0.5, 0.0}}, {0.25, {0.0, 0.5, 1.0}}, {1.0, {1.0, 1.0, 1.0}}};
  d.channels.opacity = {{0.1, {0.0, 0.0, 0.0}}, {0.1 + 0.2, {0.7, 0.7, 0.7}}, {1.0, {1e-300, 1e-300, 1e-300}}};
  d.channels.indirect = {{0.5, {0.2, 0.3, 0.4}}};
  d.channels.shading = {{0.0, {0.25, 0.25, 0.25}}, {1.0, {1.0, 1.0, 1.0}}};
  WidgetStyle st;
  st.color = {0.9, 0.1, 0.3};
  st.opacity = 0.123456789012345678;
  st.indirect = {0.01, 0.02, 0.03};
  st.shading = 0.4;
  WidgetId id = 1;
  auto add = [&](WidgetShape shape, bool color_map = false) {
    WidgetStyle s = st;
    s.use_color_map = color_map;
    s.opacity = st.opacity * id / 8.0;
    d.widgets.push_back(Widget{id * 3, shape, s});  // ids need not be consecutive
    ++id;
  };
  add(Gaussian1D{0.3, 0.07});
  add(Box1D{0.2, 0.35, 0.4}, true);
  add(Ramp1D{0.9, 0.6});
  add(Gaussian2D{0.5, 0.25, 0.1, 0.05, -2.5});
  add(Triangle2D{0.45, 0.3, 0.08, 0.95, 0.6}, true);
  add(Ramp2D{0.1, 0.4, 0.2, 0.9, RampAxis::Value, true});
  add(Box2D{0.6, 0.8, 0.3, 0.7, 0.0});
  d.widgets[4].name = "boundary between material 1 (s 0.02) and material 3 (s 0.55)";
  d.resolution = {300, 200, 77};
  d.paint.width = 40;
  d.paint.height = 23;
  d.paint.cells.assign(d.paint.width * d.paint.height, PaintCell{});
  Brush brush;
  brush.radius = 0.2;
  brush.color = {0.3, 0.6, 0.9};
  brush.opacity = 0.8;
  paint_stroke(d.paint, brush, {{0.2, 0.2}, {0.7, 0.6}});
  d.faux_shading = true;
  d.render.mode = RenderMode::Iso;
  d.render.slices_per_voxel = 3.7;
  d.render.shading = false;
  d.render.surface_scalar = false;
  const double n = std::sqrt(1.0 + 4.0 + 9.0);
  d.render.light_direction = {1.0 / n, -2.0 / n, 3.0 / n};
  d.render.light_color = {1.0, 0.9, 0.8};
  d.render.lighting = Lighting::Translucent;
  d.render.blur_angle_deg = 12.5;
  d.render.phase_g = -0.3;
  d.render.background = {0.1, 0.2, 0.3, 0.5};
  d.render.iso_value = 0.42;
  return p;
}

Preset default_preset() {
  Preset p;
  p.name = "Default";
  p.description = "";
  p.document = default_document();
  return p;
}

}  // namespace

// ---- round trips ---------------------------------------------------------------------------

TEST(PresetRoundTrip, EveryFieldSurvivesAndSavingAgainGivesIdenticalBytes) {
  for (const Preset& original : {everything_preset(), default_preset(), Preset{"Empty", "nothing", TfDocument{}}}) {
    const std::string first = preset_to_json(original);
    const Preset loaded = preset_from_json(first, "mem.json");
    EXPECT_EQ(loaded, original) << original.name;
    EXPECT_EQ(loaded.document.paint, original.document.paint);
    EXPECT_EQ(preset_to_json(loaded), first) << original.name;
  }
}

TEST(PresetRoundTrip, RandomDoublesAreExactThroughTheText) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial) {
    Preset p = everything_preset();
    for (auto& cp : p.document.channels.color) cp.value = {u(rng), u(rng), u(rng)};
    for (Widget& w : p.document.widgets) w.style.opacity = u(rng), w.style.color[1] = u(rng);
    p.document.window = ValueWindow{-u(rng) * 1e5, u(rng) * 1e-5};
    const Preset loaded = preset_from_json(preset_to_json(p), "mem");
    ASSERT_EQ(loaded, p);
  }
}

TEST(PresetRoundTrip, FilesThroughSaveAndLoad) {
  test::TempDir dir;
  const Preset p = everything_preset();
  save_preset(dir / "a.json", p);
  const Preset q = load_preset(dir / "a.json");
  EXPECT_EQ(q, p);
  save_preset(dir / "b.json", q);
  EXPECT_EQ(read_text(dir / "a.json"), read_text(dir / "b.json"));
}

TEST(PresetRoundTrip, EditorStateIsNotSavedAndLightDirectionIsStoredNormalized) {
  Preset p = everything_preset();
  p.document.selection = {p.document.widgets[0].id};
  p.document.revision = 99;
  p.document.render.light_direction = {0.0, 3.0, 4.0};
  const Preset q = preset_from_json(preset_to_json(p), "mem");
  EXPECT_TRUE(q.document.selection.empty());
  EXPECT_EQ(q.document.revision, 0u);
  EXPECT_DOUBLE_EQ(q.document.render.light_direction[1], 0.6);
  EXPECT_DOUBLE_EQ(q.document.render.light_direction[2], 0.8);
  EXPECT_EQ(preset_to_json(q), preset_to_json(p));
}

// The surface scalar switch is saved under /render/surface_scalar; presets written before it
// existed have no such key and mean the surface scalar on.
TEST(PresetRoundTrip, SurfaceScalarIsKeptAndAnOlderPresetWithoutItLoadsAsOn) {
  for (const bool on : {false, true}) {
    Preset p = default_preset();
    p.document.render.surface_scalar = on;
    const std::string text = preset_to_json(p);
    EXPECT_EQ(json::parse(text)["render"]["surface_scalar"], json(on));
    EXPECT_EQ(preset_from_json(text, "mem.json").document.render.surface_scalar, on);
  }
  json old = json::parse(preset_to_json(everything_preset()));
  ASSERT_FALSE(old["render"]["surface_scalar"].get<bool>());
  old["render"].erase("surface_scalar");
  const Preset loaded = preset_from_json(old.dump(2), "old.json");
  EXPECT_TRUE(loaded.document.render.surface_scalar);
  Preset expected = everything_preset();
  expected.document.render.surface_scalar = true;
  EXPECT_EQ(loaded, expected) << "nothing else changes";
}

// The reconstruction filter is saved under /render/filter by name; a preset without it (written
// before filters existed) means trilinear, and an unknown name is an error naming the field.
TEST(PresetRoundTrip, TheFilterIsKeptAndAPresetWithoutItLoadsAsTrilinear) {
  for (const ReconstructionFilter filter : {ReconstructionFilter::Trilinear, ReconstructionFilter::BSpline,
                                            ReconstructionFilter::CatmullRom}) {
    Preset p = default_preset();
    p.document.render.filter = filter;
    const std::string text = preset_to_json(p);
    EXPECT_EQ(json::parse(text)["render"]["filter"], json(filter_name(filter)));
    EXPECT_EQ(preset_from_json(text, "mem.json").document.render.filter, filter);
  }
  json old = json::parse(preset_to_json(default_preset()));
  old["render"].erase("filter");
  EXPECT_EQ(preset_from_json(old.dump(2), "old.json").document.render.filter, ReconstructionFilter::Trilinear);
  old["render"]["filter"] = "sinc";
  try {
    preset_from_json(old.dump(2), "bad.json");
    ADD_FAILURE() << "an unknown filter loaded";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("bad.json"), std::string::npos) << what;
    EXPECT_NE(what.find("filter"), std::string::npos) << what;
    EXPECT_NE(what.find("bspline"), std::string::npos) << what << " (the names it takes)";
  }
}

TEST(PresetRoundTrip, ExtraLightsAreKeptAndAPresetWithoutThemHasTheKeyLightAlone) {
  Preset p = default_preset();
  p.document.render.extra_lights = {{{1.0, 0.0, 0.0}, {0.9, 0.2, 0.1}}, {{0.0, -0.6, 0.8}, {0.1, 0.3, 0.9}}};
  const std::string text = preset_to_json(p);
  EXPECT_EQ(json::parse(text)["render"]["extra_lights"].size(), 2u);
  EXPECT_EQ(preset_from_json(text, "mem.json").document.render.extra_lights, p.document.render.extra_lights);
  EXPECT_EQ(preset_to_json(preset_from_json(text, "mem.json")), text);
  json old = json::parse(text);
  old["render"].erase("extra_lights");
  EXPECT_TRUE(preset_from_json(old.dump(2), "old.json").document.render.extra_lights.empty());
  // A direction not of unit length is made unit, as light_direction is.
  json scaled = json::parse(text);
  scaled["render"]["extra_lights"][0]["direction"] = json::array({2.0, 0.0, 0.0});
  EXPECT_EQ(preset_from_json(scaled.dump(2), "s.json").document.render.extra_lights[0].direction[0], 1.0);
}

TEST(PresetErrors, ExtraLightsBeyondThreeOrWithoutADirectionAreRefusedAtTheirPath) {
  json j = json::parse(preset_to_json(default_preset()));
  const json light = {{"direction", {0.0, 0.0, 1.0}}, {"color", {1.0, 1.0, 1.0}}};
  j["render"]["extra_lights"] = json::array({light, light, light, light});
  test::expect_error([&] { preset_from_json(j.dump(2), "four.json"); }, "four.json", test::position_is("/render/extra_lights"),
               "at most 3");
  j["render"]["extra_lights"] = json::array({{{"direction", {0.0, 0.0, 0.0}}, {"color", {1.0, 1.0, 1.0}}}});
  test::expect_error([&] { preset_from_json(j.dump(2), "zero.json"); }, "zero.json",
               test::position_is("/render/extra_lights/0/direction"), "non-zero");
  j["render"]["extra_lights"] = json::array({{{"direction", {0.0, 0.0, 1.0}}}});
  test::expect_error([&] { preset_from_json(j.dump(2), "colour.json"); }, "colour.json", test::position_is("/render/extra_lights/0/color"),
               "color");
}

TEST(PresetRoundTrip, FormatDetection) {
  EXPECT_TRUE(looks_like_tfwb_preset(json::parse(preset_to_json(default_preset()))));
  EXPECT_TRUE(looks_like_tfwb_preset(json::parse(R"({"format": "other"})")));  // meant as one; loading says why not
  EXPECT_FALSE(looks_like_tfwb_preset(json::parse(R"([{"Name": "x", "RGBPoints": [0, 1, 1, 1]}])")));
  EXPECT_FALSE(looks_like_tfwb_preset(json::parse(R"({"RGBPoints": [0, 1, 1, 1]})")));
}

TEST(PresetRoundTrip, PaintCellsAreLittleEndianFloat32InBase64) {
  PaintLayer layer;
  layer.width = 2, layer.height = 2;
  layer.cells.assign(4, PaintCell{});
  layer.cells[0].color[0] = 1.0f;  // 0x3f800000 -> bytes 00 00 80 3f
  const std::string b64 = encode_paint_cells(layer);
  EXPECT_EQ(b64.size(), (4 * 8 * 4 + 2) / 3 * 4);
  EXPECT_EQ(b64.substr(0, 8), "AACAPwAA");  // 00 00 80 3f 00 00 -> "AACAPwAA"
}

// ---- rejection, table driven -----------------------------------------------------------------

namespace {

struct BadCase {
  const char* what;
  std::function<void(json&)> mutate;
  const char* position;  // expected Error::position()
  const char* message;   // a word the message must contain
};

json valid_json() { return json::parse(preset_to_json(everything_preset())); }

}  // namespace

class PresetRejects : public ::testing::TestWithParam<BadCase> {};

TEST_P(PresetRejects, WithTheJsonPathOfTheFault) {
  const BadCase& c = GetParam();
  json j = valid_json();
  c.mutate(j);
  try {
    preset_from_json(j.dump(2), "bad.json");
    FAIL() << c.what << ": accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "bad.json") << c.what;
    EXPECT_EQ(e.position(), c.position) << c.what << ": " << e.what();
    EXPECT_NE(e.message().find(c.message), std::string::npos) << c.what << ": " << e.what();
  }
}

// Widget indices in everything_preset(): 0 gaussian1d, 1 box1d, 2 ramp1d, 3 gaussian, 4 triangle,
// 5 ramp, 6 box.
INSTANTIATE_TEST_SUITE_P(
    Cases, PresetRejects,
    ::testing::Values(
        BadCase{"wrong format", [](json& j) { j["format"] = "paraview"; }, "/format", "not a tfwb preset"},
        BadCase{"format missing", [](json& j) { j.erase("format"); }, "/format", "missing"},
        BadCase{"newer version", [](json& j) { j["version"] = 2; }, "/version", "not supported"},
        BadCase{"version as text", [](json& j) { j["version"] = "1"; }, "/version", "integer"},
        BadCase{"version as float", [](json& j) { j["version"] = 1.0; }, "/version", "integer"},
        BadCase{"missing top-level field", [](json& j) { j.erase("render"); }, "/render", "missing"},
        BadCase{"missing style field", [](json& j) { j["widgets"][2]["style"].erase("opacity"); },
                "/widgets/2/style/opacity", "missing"},
        BadCase{"missing shape parameter", [](json& j) { j["widgets"][4]["shape"].erase("g_lo"); },
                "/widgets/4/shape/g_lo", "missing"},
        BadCase{"extra top-level field", [](json& j) { j["colour"] = 1; }, "/colour", "unknown field"},
        BadCase{"extra shape field", [](json& j) { j["widgets"][1]["shape"]["radius"] = 0.1; },
                "/widgets/1/shape/radius", "unknown field"},
        BadCase{"widget name as number", [](json& j) { j["widgets"][1]["name"] = 3; }, "/widgets/1/name",
                "expected a string"},
        BadCase{"widget name on two lines", [](json& j) { j["widgets"][1]["name"] = "skin\nbone"; }, "/widgets/1/name",
                "one line of at most 200 bytes"},
        BadCase{"widget name too long", [](json& j) { j["widgets"][1]["name"] = std::string(201, 'a'); },
                "/widgets/1/name", "one line of at most 200 bytes"},
        BadCase{"extra render field", [](json& j) { j["render"]["gamma"] = 2.2; }, "/render/gamma", "unknown field"},
        BadCase{"opacity as text", [](json& j) { j["widgets"][2]["style"]["opacity"] = "0.5"; },
                "/widgets/2/style/opacity", "expected a number"},
        BadCase{"NaN as text", [](json& j) { j["widgets"][0]["style"]["opacity"] = "NaN"; },
                "/widgets/0/style/opacity", "expected a number"},
        BadCase{"Infinity as text", [](json& j) { j["window"]["hi"] = "Infinity"; }, "/window/hi", "expected a number"},
        BadCase{"null number", [](json& j) { j["render"]["phase_g"] = nullptr; }, "/render/phase_g", "expected a number"},
        BadCase{"bool as number", [](json& j) { j["faux_shading"] = 1; }, "/faux_shading", "true or false"},
        BadCase{"surface scalar as number", [](json& j) { j["render"]["surface_scalar"] = 0; }, "/render/surface_scalar",
                "true or false"},
        BadCase{"surface scalar as text", [](json& j) { j["render"]["surface_scalar"] = "off"; }, "/render/surface_scalar",
                "true or false"},
        BadCase{"surface scalar null", [](json& j) { j["render"]["surface_scalar"] = nullptr; }, "/render/surface_scalar",
                "true or false"},
        BadCase{"point as object", [](json& j) { j["channels"]["color"][0] = json::object(); },
                "/channels/color/0", "expected an array"},
        BadCase{"colour point too short", [](json& j) { j["channels"]["color"][1] = {0.5, 1.0, 0.0}; },
                "/channels/color/1", "4 elements"},
        BadCase{"opacity out of range", [](json& j) { j["widgets"][2]["style"]["opacity"] = 1.5; },
                "/widgets/2/style/opacity", "outside"},
        BadCase{"negative colour", [](json& j) { j["widgets"][3]["style"]["color"][1] = -0.01; },
                "/widgets/3/style/color/1", "outside"},
        BadCase{"indirect out of range", [](json& j) { j["widgets"][6]["style"]["indirect"][2] = 7; },
                "/widgets/6/style/indirect/2", "outside"},
        BadCase{"radius zero", [](json& j) { j["widgets"][0]["shape"]["radius"] = 0.0; },
                "/widgets/0/shape/radius", "outside"},
        BadCase{"triangle g_lo above g_hi", [](json& j) { j["widgets"][4]["shape"]["g_lo"] = 0.99; },
                "/widgets/4/shape/g_lo", "must not exceed"},
        BadCase{"huge number in a range", [](json& j) { j["widgets"][3]["shape"]["center_s"] = 1e300; },
                "/widgets/3/shape/center_s", "outside"},
        BadCase{"control point value out of range", [](json& j) { j["channels"]["opacity"][1][1] = -0.1; },
                "/channels/opacity/1/1", "outside"},
        BadCase{"control point position out of range", [](json& j) { j["channels"]["shading"][1][0] = 1.5; },
                "/channels/shading/1/0", "outside"},
        BadCase{"unsorted control points", [](json& j) { j["channels"]["opacity"][2][0] = 0.2; },
                "/channels/opacity/2/0", "sorted"},
        BadCase{"bad shape kind", [](json& j) { j["widgets"][5]["shape"]["kind"] = "banana"; },
                "/widgets/5/shape/kind", "not one of"},
        BadCase{"bad ramp axis", [](json& j) { j["widgets"][5]["shape"]["axis"] = "diagonal"; },
                "/widgets/5/shape/axis", "not one of"},
        BadCase{"bad render mode", [](json& j) { j["render"]["mode"] = "raytrace"; }, "/render/mode", "not one of"},
        BadCase{"bad lighting", [](json& j) { j["render"]["lighting"] = "Shadows"; }, "/render/lighting", "not one of"},
        BadCase{"phase_g at 1", [](json& j) { j["render"]["phase_g"] = 1.0; }, "/render/phase_g", "outside"},
        BadCase{"blur angle above 90", [](json& j) { j["render"]["blur_angle_deg"] = 91; }, "/render/blur_angle_deg",
                "outside"},
        BadCase{"zero light direction", [](json& j) { j["render"]["light_direction"] = {0, 0, 0}; },
                "/render/light_direction", "non-zero"},
        BadCase{"background alpha", [](json& j) { j["render"]["background"][3] = 2; }, "/render/background/3", "outside"},
        BadCase{"slices per voxel zero", [](json& j) { j["render"]["slices_per_voxel"] = 0; },
                "/render/slices_per_voxel", "outside"},
        BadCase{"resolution too large", [](json& j) { j["resolution"]["entries_1d"] = 5000; },
                "/resolution/entries_1d", "outside"},
        BadCase{"resolution negative", [](json& j) { j["resolution"]["value_bins"] = -3; }, "/resolution/value_bins",
                "outside"},
        BadCase{"resolution fractional", [](json& j) { j["resolution"]["gradient_bins"] = 64.5; },
                "/resolution/gradient_bins", "integer"},
        BadCase{"window inverted", [](json& j) { j["window"] = {{"lo", 5.0}, {"hi", 1.0}}; }, "/window/hi", "hi > lo"},
        BadCase{"window overflowing", [](json& j) { j["window"] = {{"lo", -1e308}, {"hi", 1e308}}; }, "/window/hi",
                "overflows"},
        BadCase{"widget id zero", [](json& j) { j["widgets"][0]["id"] = 0; }, "/widgets/0/id", "outside"},
        BadCase{"widget id twice", [](json& j) { j["widgets"][3]["id"] = j["widgets"][1]["id"]; }, "/widgets/3/id",
                "twice"},
        BadCase{"widget id too large", [](json& j) { j["widgets"][3]["id"] = 4294967296ull; }, "/widgets/3/id",
                "outside"},
        BadCase{"paint layer size mismatch", [](json& j) { j["paint"]["width"] = 41; }, "/paint/cells", "bytes"},
        BadCase{"paint layer too small", [](json& j) { j["paint"]["height"] = 1; }, "/paint/height", "outside"},
        BadCase{"paint cells not base64", [](json& j) { j["paint"]["cells"] = "!!!!"; }, "/paint/cells", "base64"},
        BadCase{"paint cells truncated", [](json& j) {
                  std::string s = j["paint"]["cells"];
                  j["paint"]["cells"] = s.substr(0, s.size() - 3);
                }, "/paint/cells", "base64"},
        BadCase{"paint value out of range",
                [](json& j) {
                  PaintLayer l;
                  l.width = 2, l.height = 2;
                  l.cells.assign(4, PaintCell{});
                  l.cells[3].alpha = 2.0f;
                  j["paint"] = {{"width", 2}, {"height", 2}, {"encoding", "base64-float32le"},
                                {"cells", encode_paint_cells(l)}};
                },
                "/paint/cells", "(1, 1) alpha"},
        BadCase{"paint value NaN",
                [](json& j) {
                  PaintLayer l;
                  l.width = 2, l.height = 2;
                  l.cells.assign(4, PaintCell{});
                  l.cells[1].shading = std::nanf("");
                  j["paint"] = {{"width", 2}, {"height", 2}, {"encoding", "base64-float32le"},
                                {"cells", encode_paint_cells(l)}};
                },
                "/paint/cells", "shading"},
        BadCase{"paint encoding", [](json& j) { j["paint"]["encoding"] = "png"; }, "/paint/encoding", "not one of"},
        BadCase{"empty name", [](json& j) { j["name"] = ""; }, "/name", "needs a name"},
        BadCase{"two-line description", [](json& j) { j["description"] = "one\ntwo"; }, "/description", "one line"},
        BadCase{"root is an array", [](json& j) { j = json::array({j}); }, "/", "JSON object"}),
    [](const ::testing::TestParamInfo<BadCase>& info) {
      std::string name = info.param.what;
      for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return name;
    });

TEST(PresetRejects, MalformedJsonWithLineAndColumn) {
  const std::string text = "{\n  \"format\": \"tfwb-preset\",\n  \"version\": 1\n  \"name\": \"x\"\n}\n";
  try {
    preset_from_json(text, "broken.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.position(), "line 4, column 3") << e.what();
    EXPECT_NE(e.message().find("malformed JSON"), std::string::npos);
  }
}

TEST(PresetRejects, NumbersBeyondDoubleAreAParseError) {
  std::string text = valid_json().dump(2);
  const std::string key = "\"phase_g\": ";
  const auto at = text.find(key) + key.size();
  text.replace(at, text.find(',', at) - at, "1e400");
  try {
    preset_from_json(text, "huge.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.position().rfind("line ", 0), 0u) << e.what();
    EXPECT_NE(e.message().find("overflow"), std::string::npos) << e.what();
  }
}

TEST(PresetRejects, BareNanAndInfinityAreNotJson) {
  // What some JSON writers (Python's json.dumps) emit for non-finite numbers.
  for (const char* literal : {"NaN", "Infinity", "-Infinity"}) {
    std::string text = valid_json().dump(2);
    const std::string key = "\"iso_value\": ";
    const auto at = text.find(key) + key.size();
    text.replace(at, text.find_first_of(",\n}", at) - at, literal);
    try {
      preset_from_json(text, "nan.json");
      FAIL() << literal;
    } catch (const Error& e) {
      EXPECT_EQ(e.position().rfind("line ", 0), 0u) << e.what();
      EXPECT_NE(e.message().find("malformed JSON"), std::string::npos) << e.what();
    }
  }
}

TEST(PresetRejects, DuplicateKeysWithTheirPath) {
  std::string text = valid_json().dump(2);
  const std::string key = "\"iso_value\": ";
  text.insert(text.find(key), "\"iso_value\": 0.1,\n    ");
  try {
    preset_from_json(text, "dup.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.position(), "/render/iso_value") << e.what();
    EXPECT_NE(e.message().find("twice"), std::string::npos);
  }
}

TEST(PresetRejects, AFailedLoadLeavesTheCallersPresetAlone) {
  test::TempDir dir;
  json j = valid_json();
  j["widgets"][6]["style"]["opacity"] = 3;  // the last widget: everything before it parsed fine
  write_file_atomic(dir / "bad.json", j.dump());
  Preset p = default_preset();
  const Preset before = p;
  EXPECT_THROW(p = load_preset(dir / "bad.json"), Error);
  EXPECT_EQ(p, before);
}

TEST(PresetRejects, AMissingFileNamesIt) {
  try {
    load_preset("/nonexistent/folder/x.json");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "/nonexistent/folder/x.json");
  }
}

// ---- saving ------------------------------------------------------------------------------------

TEST(PresetSave, AnInvalidDocumentIsNotWritten) {
  test::TempDir dir;
  save_preset(dir / "p.json", default_preset());
  const std::string old_text = read_text(dir / "p.json");
  Preset bad = everything_preset();
  bad.document.widgets[2].style.opacity = 2.0;
  try {
    save_preset(dir / "p.json", bad);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.position(), "/widgets/2/style/opacity");
  }
  EXPECT_EQ(read_text(dir / "p.json"), old_text);
}

TEST(PresetSave, AFailedWriteThrowsAndLeavesTheOldFile) {
  test::TempDir dir;
  // The name is so long that the temporary file beside it cannot be created (NAME_MAX = 255):
  // the write fails the way a full or read-only folder would, even for root.
  const std::filesystem::path target = dir / (std::string(250, 'p') + ".json");
  std::ofstream(target) << preset_to_json(default_preset());  // the old file, written directly
  const std::string old_text = read_text(target);
  ASSERT_FALSE(old_text.empty());
  EXPECT_THROW(save_preset(target, everything_preset()), Error);
  EXPECT_EQ(read_text(target), old_text);
  // A folder that does not exist.
  EXPECT_THROW(save_preset(dir / "missing" / "p.json", default_preset()), Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "missing"));
  // A read-only folder (only meaningful when not running as root).
  std::filesystem::permissions(dir.path(), std::filesystem::perms::owner_read | std::filesystem::perms::owner_exec);
  const std::filesystem::path ro = dir / "ro.json";
  std::error_code ec;
  if (std::ofstream(ro).good()) {  // root can write anyway: nothing to test there
    std::filesystem::remove(ro, ec);
  } else {
    EXPECT_THROW(save_preset(ro, default_preset()), Error);
  }
  std::filesystem::permissions(dir.path(), std::filesystem::perms::owner_all);
  EXPECT_EQ(read_text(target), old_text);
}

TEST(PresetSave, PresetProblemIgnoresTheSelectionButChecksEverythingElse) {
  Preset p = everything_preset();
  p.document.selection = {12345};  // names no widget: editor state, not saved
  EXPECT_FALSE(preset_problem(p));
  p.document.channels.color[1].s = 0.9;  // now after 0.25: unsorted
  const PresetProblem problem = preset_problem(p);
  EXPECT_EQ(problem.path, "/channels/color/2/0");
}

// ---- the shipped presets -----------------------------------------------------------------------

TEST(ShippedPresets, EveryOneValidatesAndIsInCanonicalForm) {
  const std::filesystem::path dir = std::filesystem::path(TFWB_SOURCE_DIR) / "presets";
  std::size_t count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".json") continue;
    ++count;
    SCOPED_TRACE(entry.path().string());
    const Preset p = load_preset(entry.path());
    EXPECT_FALSE(p.name.empty());
    EXPECT_FALSE(p.description.empty());
    EXPECT_TRUE(p.document.window.has_value()) << "shipped presets are made for a dataset and fix its window";
    EXPECT_EQ(preset_to_json(p, entry.path().string()), read_text(entry.path())) << "re-saving changes the file";
  }
  EXPECT_GE(count, 5u);
}
