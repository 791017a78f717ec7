// The suggestion as a 2D TF (widgets/material_suggest_tf.h): the widgets' shapes, names, colours
// and opacities, the preset it makes (valid, reading back equal), and the one edit that puts it
// into a document and undoes exactly.
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <variant>

#include "widgets/material_suggest_tf.h"
#include "widgets/undo_history.h"

using namespace tfwb;

namespace {

// Three materials (the first the background) and the boundaries 1-2 and 2-3.
MaterialSuggestion three_materials() {
  MaterialSuggestion s;
  s.window = {-1000.0, 1000.0};
  s.gradient_max = 200.0;
  s.materials = {{0.02, 0.004, -960.0, 5e5, 1e5}, {0.31, 0.01, -380.0, 1e5, 1e4}, {0.55, 0.008, 100.0, 2e3, 5e2}};
  s.boundaries = {{0, 1, 0.165, 0.9, 8, 8}, {1, 2, 0.43, 0.4, 7, 8}};
  s.background = 0;
  return s;
}

}  // namespace

TEST(MaterialSuggestTf, GaussiansAtTheMaterialsTrianglesOnTheArches) {
  const SuggestedTf tf = suggested_tf(three_materials());
  ASSERT_EQ(tf.widgets.size(), 5u);
  ASSERT_EQ(tf.names.size(), 5u);
  EXPECT_EQ(tf.names[1], "material 2 (s 0.31)");
  EXPECT_EQ(tf.names[4], "boundary between material 2 (s 0.31) and material 3 (s 0.55)");
  const auto& g = std::get<Gaussian2D>(tf.widgets[1].shape);
  EXPECT_DOUBLE_EQ(g.center_s, 0.31);
  EXPECT_DOUBLE_EQ(g.center_g, 0.0);
  EXPECT_NEAR(g.radius_s, std::sqrt(2.0) * 0.01, 1e-12);  // f = exp(-1/2) one spread away
  EXPECT_DOUBLE_EQ(g.radius_g, SuggestOptions{}.low_gradient);
  const auto& t = std::get<Triangle2D>(tf.widgets[4].shape);
  EXPECT_DOUBLE_EQ(t.apex_s, 0.43);
  EXPECT_NEAR(t.apex_s - 0.5 * t.top_width, 0.31, 1e-12);  // the base at the top spans the two values
  EXPECT_NEAR(t.apex_s + 0.5 * t.top_width, 0.55, 1e-12);
  EXPECT_DOUBLE_EQ(t.g_hi, 0.4);
  EXPECT_DOUBLE_EQ(t.g_lo, 0.1);
  EXPECT_DOUBLE_EQ(std::get<Triangle2D>(tf.widgets[3].shape).g_hi, 0.9);

  // Opacities: background 0, the common material lowest, the rare one highest; the boundary with
  // the background fainter than the inner one.
  EXPECT_EQ(tf.widgets[0].style.opacity, 0.0);
  EXPECT_DOUBLE_EQ(tf.widgets[1].style.opacity, kCommonMaterialOpacity);
  EXPECT_DOUBLE_EQ(tf.widgets[2].style.opacity, kRareMaterialOpacity);
  EXPECT_DOUBLE_EQ(tf.widgets[3].style.opacity, kBackgroundBoundaryOpacity);
  EXPECT_DOUBLE_EQ(tf.widgets[4].style.opacity, kBoundaryOpacity);
  std::set<Rgb> colours;
  for (const Widget& w : tf.widgets) {
    colours.insert(w.style.color);
    EXPECT_EQ(widget_problem(w), "");
  }
  EXPECT_EQ(colours.size(), tf.widgets.size());  // distinct colours
}

TEST(MaterialSuggestTf, PresetIsValidReadsBackEqualAndNamesTheWidgets) {
  const SuggestedTf tf = suggested_tf(three_materials());
  const Preset preset = suggested_preset(tf, "head.nrrd");
  EXPECT_EQ(preset.name, "suggested for head.nrrd");
  for (const std::string& name : tf.names) EXPECT_NE(preset.description.find(name), std::string::npos) << name;
  // Each widget carries its own name, in the preset too.
  ASSERT_EQ(preset.document.widgets.size(), tf.names.size());
  for (std::size_t i = 0; i < tf.names.size(); ++i) EXPECT_EQ(preset.document.widgets[i].name, tf.names[i]) << i;
  EXPECT_NE(preset_to_json(preset).find("\"name\": \"boundary between material 2 (s 0.31) and material 3 (s 0.55)\""),
            std::string::npos);
  EXPECT_EQ(preset_from_json(preset_to_json(preset), "p.json"), preset);
  ASSERT_TRUE(preset.document.window.has_value());
  EXPECT_EQ(preset.document.window->lo, -1000.0);
  EXPECT_TRUE(preset.document.channels.opacity.empty());

  // Many materials: the description is cut to the schema's 1000 bytes, the name to 200.
  MaterialSuggestion many = three_materials();
  for (int k = 0; k < 28; ++k) many.materials.push_back({0.6 + 0.01 * k, 0.002, 0.0, 10.0, 5.0});
  for (std::size_t b = 3; b < many.materials.size(); ++b) many.boundaries.push_back({1, b, 0.5, 0.5, 8, 8});
  const Preset long_one = suggested_preset(suggested_tf(many), std::string(300, 'x'));
  EXPECT_LE(long_one.description.size(), 1000u);
  EXPECT_EQ(long_one.description.substr(long_one.description.size() - 4), " ...");
  EXPECT_LE(long_one.name.size(), 200u);
  EXPECT_EQ(preset_from_json(preset_to_json(long_one), "p.json"), long_one);
}

TEST(MaterialSuggestTf, OneEditReplacesTheTfAndUndoRestoresItExactly) {
  TfDocument doc = default_document();
  doc.render.shading = false;
  doc.resolution.value_bins = 300;
  const TfDocument before = doc;
  const SuggestedTf tf = suggested_tf(three_materials());
  UndoHistory history;
  history.record(apply(doc, suggest_edit(doc, tf)));
  EXPECT_EQ(doc.widgets, tf.widgets);
  EXPECT_EQ(doc.window->hi, 1000.0);
  EXPECT_TRUE(doc.channels.opacity.empty());
  EXPECT_TRUE(doc.paint.empty());
  EXPECT_EQ(doc.render, before.render);          // what the TF is rendered with stays
  EXPECT_EQ(doc.resolution, before.resolution);
  ASSERT_TRUE(history.undo(doc));
  EXPECT_EQ(doc, before);
  ASSERT_TRUE(history.redo(doc));
  EXPECT_EQ(doc.widgets, tf.widgets);
}
