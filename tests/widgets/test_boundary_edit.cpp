// Boundary opacity as a document edit: the paint layer (2D) and the opacity channel (1D) hold
// the opacity at the TF nodes exactly, rasterize to it, apply and undo as one edit, and a
// boundary document saves and loads as an ordinary preset.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "support/blurred_sphere.h"
#include "widgets/boundary_edit.h"
#include "widgets/preset_json.h"
#include "widgets/rasterize.h"

using namespace tfwb;

TEST(BoundaryEdit, OpacityPointsKeepThePiecewiseLinearFunction) {
  const std::vector<float> alpha{0.f, 0.f, 0.f, 0.2f, 0.6f, 0.2f, 0.f, 0.f};
  const std::vector<ControlPoint> points = boundary_opacity_points(alpha);
  EXPECT_LT(points.size(), alpha.size());
  for (std::size_t i = 0; i < alpha.size(); ++i)
    EXPECT_NEAR(evaluate(points, Channel::Opacity, static_cast<double>(i) / 7.0)[0], alpha[i], 1e-12) << i;
  EXPECT_EQ(channel_problem(points, Channel::Opacity), "");
}

TEST(BoundaryEdit, TwoDimensionalEditPaintsTheOpacityAndUndoes) {
  VolumeAnalysis analysis(test::BlurredSphere{}.make());
  DerivativeAnalysis derivatives(analysis);
  TfDocument doc = default_document();
  const BoundaryEmphasis e{.width_mm = 4.0, .height = 0.5, .offset_mm = 0.0};
  const BoundaryEdit edit = make_boundary_edit(doc, derivatives, e, BoundaryForm::TwoD);
  ASSERT_TRUE(std::holds_alternative<SetPaintLayer>(edit.edit));
  const PaintLayer& layer = std::get<SetPaintLayer>(edit.edit).layer;
  EXPECT_EQ(layer.width, doc.resolution.value_bins);
  EXPECT_EQ(layer.height, doc.resolution.gradient_bins);
  // The cells hold the classify opacity at the same nodes.
  const HistogramVolume& h = derivatives.histogram_volume(
      {.gradient_bins = doc.resolution.gradient_bins, .window = analysis.default_window()});
  const std::vector<float> alpha =
      boundary_opacity_2d(boundary_positions_2d(h, edit.profile), e, layer.width, layer.height);
  for (std::size_t c = 0; c < alpha.size(); ++c) ASSERT_EQ(layer.cells[c].alpha, alpha[c]) << c;
  EXPECT_GT(*std::max_element(alpha.begin(), alpha.end()), 0.4f);

  const TfDocument before = doc;
  const AppliedEdit applied = apply(doc, edit.edit);
  EXPECT_EQ(doc.paint, layer);
  EXPECT_TRUE(needs_2d_table(doc));
  for (const EditAction& inverse : applied.inverse) apply(doc, inverse);
  EXPECT_EQ(doc, before);
}

TEST(BoundaryEdit, OneDimensionalEditSetsTheOpacityChannel) {
  VolumeAnalysis analysis(test::BlurredSphere{}.make());
  DerivativeAnalysis derivatives(analysis);
  const TfDocument doc;
  const BoundaryEmphasis e{.width_mm = 4.0, .height = 0.5, .offset_mm = 0.0};
  const BoundaryEdit edit = make_boundary_edit(doc, derivatives, e, BoundaryForm::OneD);
  ASSERT_TRUE(std::holds_alternative<SetChannel>(edit.edit));
  const TfDocument result = boundary_document(edit);
  EXPECT_FALSE(needs_2d_table(result));
  const std::vector<float> alpha = boundary_opacity_1d(edit.profile, e, doc.resolution.entries_1d);
  const TfTable1D table = rasterize_1d(result);
  for (std::size_t i = 0; i < alpha.size(); ++i) ASSERT_NEAR(table.entries[i].alpha, alpha[i], 1e-6) << i;
}

TEST(BoundaryEdit, BoundaryDocumentIsAnOrdinaryPreset) {
  VolumeAnalysis analysis(test::BlurredSphere{}.make());
  DerivativeAnalysis derivatives(analysis);
  const BoundaryEdit edit =
      make_boundary_edit(boundary_base_document(), derivatives, {.width_mm = 3.0, .height = 0.4}, BoundaryForm::TwoD);
  const Preset preset{"boundaries", "from derivatives", boundary_document(edit)};
  const Preset back = preset_from_json(preset_to_json(preset), "boundaries.json");
  EXPECT_EQ(back, preset);
  ASSERT_TRUE(back.document.window.has_value());
  EXPECT_EQ(back.document.window->lo, analysis.default_window().lo);
}

TEST(BoundaryEdit, BadEmphasisIsRefusedBeforeAnyWork) {
  VolumeAnalysis analysis(test::BlurredSphere{}.make());
  DerivativeAnalysis derivatives(analysis);
  EXPECT_THROW(make_boundary_edit(TfDocument{}, derivatives, {.width_mm = 0.0}, BoundaryForm::TwoD),
               std::invalid_argument);
  EXPECT_EQ(derivatives.compute_counts().second_derivative, 0);
}
