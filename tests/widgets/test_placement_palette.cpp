// Successive classify-here placements get distinct colours: the Tableau 10 palette's first colour
// that no widget of the document has; a moved widget keeps its colour.
#include <gtest/gtest.h>

#include <cmath>

#include "support/probe_test_volumes.h"
#include "widgets/dual_domain.h"
#include "widgets/placement_palette.h"

using namespace tfwb;
using namespace tfwb::test;

namespace {

double rgb_distance(const Rgb& a, const Rgb& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

ProbeResult shells_probe() {
  Shells sh;
  const Volume v = make_shells(sh);
  const std::vector<float> g = gradient_magnitudes(v);
  const Vec3d c = shells_centre(sh);
  double g_max = 0.0;
  for (float x : g) g_max = std::max(g_max, double(x));
  return probe_ray(v, {0.0, 1000.0}, g, g_max, {{-10.0, c[1], c[2]}, {1.0, 0.0, 0.0}});
}

}  // namespace

TEST(PlacementPalette, TheTenColoursArePairwiseDistinct) {
  for (std::size_t i = 0; i < kTableau10.size(); ++i)
    for (std::size_t j = i + 1; j < kTableau10.size(); ++j) EXPECT_GT(rgb_distance(kTableau10[i], kTableau10[j]), 0.15) << i << " " << j;
  EXPECT_NEAR(kTableau10[0][2], 180 / 255.0, 1e-12);  // #1f77b4
  EXPECT_NEAR(kTableau10[9][0], 23 / 255.0, 1e-12);   // #17becf
}

TEST(PlacementPalette, FiveSuccessivePlacementsGetFiveDistinctColoursAndAMoveKeepsItsColour) {
  const ProbeResult r = shells_probe();
  TfDocument doc;
  for (int i = 0; i < 5; ++i) {
    WidgetStyle style;
    style.color = next_placement_color(doc);
    const auto edit = dual_domain_edit(doc, r, i % 2 ? FeatureChoice::Material : FeatureChoice::Boundary, std::nullopt, style);
    ASSERT_TRUE(edit);
    tfwb::apply(doc, *edit);
  }
  ASSERT_EQ(doc.widgets.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) {
    EXPECT_EQ(doc.widgets[i].style.color, kTableau10[i]) << i;
    for (std::size_t j = i + 1; j < 5; ++j)
      EXPECT_GT(rgb_distance(doc.widgets[i].style.color, doc.widgets[j].style.color), 0.15) << i << " " << j;
  }
  // Moving widget 2 onto the boundary keeps its colour.
  const Rgb before = doc.find(2)->style.color;
  tfwb::apply(doc, *dual_domain_edit(doc, r, FeatureChoice::Boundary, WidgetId{2}, WidgetStyle{}));
  EXPECT_EQ(doc.find(2)->style.color, before);
  // A freed colour is taken again before the palette repeats; with all ten taken it cycles.
  tfwb::apply(doc, RemoveWidget{3});
  EXPECT_EQ(next_placement_color(doc), kTableau10[2]);
  for (int i = 0; i < 6; ++i) tfwb::apply(doc, AddWidget{Widget{0, Gaussian2D{}, WidgetStyle{next_placement_color(doc)}}});
  ASSERT_EQ(doc.widgets.size(), 10u);
  EXPECT_EQ(next_placement_color(doc), kTableau10[0]);
}
