// The preset's y_axis (multivariate 2D TFs, docs/multivariate.md): a volume axis round-trips to
// the same bytes, an axis over g writes nothing (presets written before the field keep their
// bytes) and "gradient_magnitude" reads as g, and every malformed axis is refused with its path.
#include <gtest/gtest.h>

#include <functional>

#include <nlohmann/json.hpp>

#include "classify/error.h"
#include "widgets/preset_json.h"

using namespace tfwb;
using nlohmann::json;

namespace {

Preset flair_preset() {
  Preset p{"Lesion", "high FLAIR at mid T1", default_document()};
  p.document.y_axis = {"FLAIR.nii.gz", {3.5, 250.0}};
  return p;
}

}  // namespace

TEST(PresetYAxis, AVolumeAxisRoundTripsToTheSameBytes) {
  const Preset original = flair_preset();
  const std::string text = preset_to_json(original);
  const json j = json::parse(text);
  ASSERT_TRUE(j.contains("y_axis"));
  EXPECT_EQ(j["y_axis"]["volume"], "FLAIR.nii.gz");
  EXPECT_EQ(j["y_axis"]["range"], json::array({3.5, 250.0}));
  const Preset loaded = preset_from_json(text, "lesion.json");
  EXPECT_EQ(loaded, original);
  EXPECT_EQ(loaded.document.y_axis.volume, "FLAIR.nii.gz");
  EXPECT_EQ(loaded.document.y_axis.range.hi, 250.0);
  EXPECT_EQ(preset_to_json(loaded), text);
  Preset other = original;
  other.document.y_axis.range.lo = 4.0;
  EXPECT_FALSE(other == original);
}

TEST(PresetYAxis, TheGradientAxisWritesNothingAndReadsFromEitherForm) {
  const Preset over_g{"Over g", "", default_document()};
  const std::string text = preset_to_json(over_g);
  EXPECT_FALSE(json::parse(text).contains("y_axis"));
  EXPECT_TRUE(preset_from_json(text, "g.json").document.y_axis.is_gradient());
  json j = json::parse(text);
  j["y_axis"] = "gradient_magnitude";
  const Preset named = preset_from_json(j.dump(2), "g.json");
  EXPECT_TRUE(named.document.y_axis.is_gradient());
  EXPECT_EQ(named, over_g);
}

TEST(PresetYAxis, MalformedAxesAreRefusedWithTheirPath) {
  struct Case {
    std::function<void(json&)> mutate;
    const char* position;
    const char* message;
  };
  const Case cases[] = {
      {[](json& j) { j["y_axis"] = "flair"; }, "/y_axis", "gradient_magnitude"},
      {[](json& j) { j["y_axis"] = 3; }, "/y_axis", "object"},
      {[](json& j) { j["y_axis"].erase("range"); }, "/y_axis/range", "range"},
      {[](json& j) { j["y_axis"]["extra"] = 1; }, "/y_axis/extra", "extra"},
      {[](json& j) { j["y_axis"]["volume"] = ""; }, "/y_axis/volume", "empty"},
      {[](json& j) { j["y_axis"]["volume"] = "a\nb"; }, "/y_axis/volume", "one line"},
      {[](json& j) { j["y_axis"]["range"] = json::array({1.0}); }, "/y_axis/range", "2"},
      {[](json& j) { j["y_axis"]["range"] = json::array({5.0, 5.0}); }, "/y_axis/range", "lo < hi"},
      {[](json& j) { j["y_axis"]["range"] = json::array({5.0, "9"}); }, "/y_axis/range/1", "number"},
  };
  for (const Case& c : cases) {
    json j = json::parse(preset_to_json(flair_preset()));
    c.mutate(j);
    try {
      preset_from_json(j.dump(2), "bad.json");
      ADD_FAILURE() << j["y_axis"].dump() << ": accepted";
    } catch (const Error& e) {
      EXPECT_EQ(e.file(), "bad.json");
      EXPECT_EQ(e.position(), c.position) << e.what();
      EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
    }
  }
  Preset unsaved = flair_preset();
  unsaved.document.y_axis.range = {2.0, 1.0};
  EXPECT_THROW(preset_to_json(unsaved), Error);
}
