// The colour-map library: the shipped ParaView maps (presets/colormaps/paraview_common.json) are
// the compiled-in ones, each loads through the ParaView importer with at least two points, the
// points match ParaView's RGB points at the ends, and an unknown name is an error listing them.
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "classify/error.h"
#include "support/test_support.h"
#include "widgets/color_map_library.h"
#include "widgets/paraview_preset.h"

using namespace tfwb;

namespace {

const std::filesystem::path kShipped = std::filesystem::path(TFWB_SOURCE_DIR) / "presets" / "colormaps" / "paraview_common.json";

}  // namespace

TEST(ColorMapLibrary, EveryShippedMapLoadsThroughTheParaViewImporter) {
  const std::string text = test::read_text(kShipped);
  EXPECT_EQ(color_map_library_json(), text) << "the compiled-in data is the shipped file";
  const nlohmann::json maps = nlohmann::json::parse(text);
  ASSERT_EQ(color_map_names().size(), maps.size());
  EXPECT_GE(maps.size(), 13u);
  for (std::size_t i = 0; i < maps.size(); ++i) {
    const std::string name = maps[i]["Name"];
    SCOPED_TRACE(name);
    EXPECT_EQ(color_map_names()[i], name);
    ParaViewImportOptions o;
    o.name = name;
    const ParaViewImport imported = load_paraview_preset(kShipped, o);
    EXPECT_GE(imported.preset.document.channels.color.size(), 2u);
    const auto& points = color_map_points(name);
    ASSERT_GE(points.size(), 2u);
    EXPECT_EQ(points.front().s, 0.0);
    EXPECT_EQ(points.back().s, 1.0);
  }
  for (const char* name : {"Cool to Warm", "Viridis (matplotlib)", "Inferno (matplotlib)", "Plasma (matplotlib)",
                           "Black-Body Radiation", "X Ray", "Grayscale", "Rainbow Uniform", "Turbo", "Jet",
                           "Blue Orange (divergent)", "Cold and Hot"})
    EXPECT_NO_THROW(color_map_points(name)) << name;
}

TEST(ColorMapLibrary, ViridisEndsAreParaViewsFirstAndLastRgbPoints) {
  const nlohmann::json maps = nlohmann::json::parse(test::read_text(kShipped));
  for (const auto& m : maps) {
    if (m["Name"] != "Viridis (matplotlib)") continue;
    const auto& rgb = m["RGBPoints"];
    const std::size_t n = rgb.size();
    const auto& points = color_map_points("Viridis (matplotlib)");
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(points.front().value[c], rgb[1 + c].get<double>(), 1e-12) << c;
      EXPECT_NEAR(points.back().value[c], rgb[n - 3 + c].get<double>(), 1e-12) << c;
    }
    EXPECT_NEAR(color_map_color("Viridis (matplotlib)", 0.0)[0], rgb[1].get<double>(), 1e-12);
    return;
  }
  FAIL() << "no Viridis (matplotlib) in " << kShipped;
}

TEST(ColorMapLibrary, AnUnknownNameIsAnErrorListingTheMaps) {
  try {
    color_map_points("Viridian");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), "colour map library");
    EXPECT_NE(e.message().find("'Viridian'"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("Cool to Warm, Viridis (matplotlib)"), std::string::npos) << e.what();
  }
}
