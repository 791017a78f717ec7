// Rasterizing a TF document into lookup tables: the widget shapes, the order-independent
// combination rule, the 1D part and its extension along g, faux shading, paint, resolutions.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "classify/tf/tf_builders.h"
#include "widgets/edit_action.h"
#include "widgets/rasterize.h"

using namespace tfwb;

namespace {

const double kE = std::exp(1.0);

TfDocument with(const WidgetShape& shape, WidgetStyle style = {}) {
  TfDocument doc;
  doc.widgets.push_back(Widget{1, shape, style});
  return doc;
}

WidgetStyle colored(Rgb color, double opacity, Rgb indirect = {0.1, 0.2, 0.3}, double shading = 0.7) {
  WidgetStyle st;
  st.color = color;
  st.opacity = opacity;
  st.indirect = indirect;
  st.shading = shading;
  return st;
}

double s_of(std::size_t i, std::size_t n) { return double(i) / double(n - 1); }

float max_abs_difference(const TfTable2D& a, const TfTable2D& b) {
  float d = 0.f;
  for (std::size_t k = 0; k < a.entries.size(); ++k) {
    const TfSample &x = a.entries[k], &y = b.entries[k];
    d = std::max({d, std::abs(x.alpha - y.alpha), std::abs(x.shading - y.shading)});
    for (int c = 0; c < 3; ++c) d = std::max({d, std::abs(x.color[c] - y.color[c]), std::abs(x.indirect[c] - y.indirect[c])});
  }
  return d;
}

}  // namespace

TEST(RasterizeGaussian, PeakEqualsOpacityAndTheOneOverEContourLiesAtTheRadii) {
  // Centre and radii on grid nodes of a 256 x 128 table.
  const Gaussian2D gw{100.0 / 255, 50.0 / 127, 20.0 / 255, 10.0 / 127, 0.0};
  const TfTable2D t = rasterize_2d(with(gw, colored({0.9, 0.5, 0.1}, 0.6)), 256, 128);
  EXPECT_NEAR(t.at(100, 50).alpha, 0.6f, 1e-6);
  EXPECT_NEAR(t.at(100, 50).color[0], 0.9f, 1e-6);
  EXPECT_NEAR(t.at(100, 50).indirect[2], 0.3f, 1e-6);
  EXPECT_NEAR(t.at(100, 50).shading, 0.7f, 1e-6);
  for (auto [i, j] : {std::pair{120, 50}, {80, 50}, {100, 60}, {100, 40}}) {
    EXPECT_NEAR(t.at(i, j).alpha, 0.6 / kE, 1e-6) << i << "," << j;
    EXPECT_NEAR(t.at(i, j).indirect[1], 0.2 / kE, 1e-6);
  }
  // Inside the contour more, outside less; far away nothing.
  EXPECT_GT(t.at(110, 50).alpha, 0.6f / kE);
  EXPECT_LT(t.at(130, 50).alpha, 0.6f / kE);
  EXPECT_EQ(t.at(250, 120).alpha, 0.f);
  // Bilinear lookup of the table at an off-grid contour point stays close to opacity / e.
  EXPECT_NEAR(t.lookup(100.0 / 255 + 0.6 * gw.radius_s, 50.0 / 127 + 0.8 * gw.radius_g).alpha, 0.6 / kE, 5e-3);
}

TEST(RasterizeGaussian, RotationTurnsTheSemiAxes) {
  const Gaussian2D gw{0.5, 0.5, 0.2, 0.05, M_PI / 6};
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  EXPECT_NEAR(shape_value(gw, 0.5 + 0.2 * c, 0.5 + 0.2 * s), 1.0 / kE, 1e-12);    // along the s semi-axis
  EXPECT_NEAR(shape_value(gw, 0.5 - 0.05 * s, 0.5 + 0.05 * c), 1.0 / kE, 1e-12);  // along the g semi-axis
  EXPECT_LT(shape_value(gw, 0.5 + 0.2, 0.5), 1.0 / kE);
  // A lone widget's table is opacity * shape_value at every node.
  const TfTable2D t = rasterize_2d(with(gw, colored({1, 1, 1}, 0.8)), 64, 32);
  for (std::size_t j = 0; j < 32; ++j)
    for (std::size_t i = 0; i < 64; ++i)
      ASSERT_NEAR(t.at(i, j).alpha, 0.8 * shape_value(gw, s_of(i, 64), s_of(j, 32)), 1e-6) << i << "," << j;
}

TEST(RasterizeTriangle, OpaqueInsideTheInvertedTriangleAndZeroOutside) {
  const Triangle2D tri{0.5, 0.4, 0.2, 0.8, 0.0};  // hard edges
  const TfTable2D t = rasterize_2d(with(tri, colored({0, 1, 0}, 0.7)), 129, 65);
  int inside = 0;
  for (std::size_t j = 0; j < 65; ++j)
    for (std::size_t i = 0; i < 129; ++i) {
      const double s = s_of(i, 129), g = s_of(j, 65);
      const bool in = g >= 0.2 && g <= 0.8 && std::abs(s - 0.5) <= 0.5 * 0.4 * g / 0.8;
      ASSERT_NEAR(t.at(i, j).alpha, in ? 0.7f : 0.f, 1e-6) << s << "," << g;
      inside += in;
    }
  EXPECT_GT(inside, 200);
  // It widens with g: width at g = 0.8 is the top width, at g = 0.4 half of it.
  EXPECT_GT(t.lookup(0.5 + 0.19, 0.8).alpha, 0.f);
  EXPECT_EQ(t.lookup(0.5 + 0.11, 0.4).alpha, 0.f);
  EXPECT_GT(t.lookup(0.5 + 0.09, 0.4).alpha, 0.f);
  // The cut-off removes the apex region.
  EXPECT_EQ(t.lookup(0.5, 0.1).alpha, 0.f);
}

TEST(RasterizeTriangle, SoftnessFallsOffTowardsTheEdges) {
  const Triangle2D tri{0.5, 0.5, 0.0, 1.0, 1.0};  // a tent across the width
  EXPECT_NEAR(shape_value(tri, 0.5, 1.0), 1.0, 1e-12);
  EXPECT_NEAR(shape_value(tri, 0.5 + 0.125, 1.0), 0.5, 1e-12);  // half way to the edge (half width 0.25)
  EXPECT_NEAR(shape_value(tri, 0.5 + 0.0625, 0.5), 0.5, 1e-12);  // half width 0.125 at g = 0.5
  EXPECT_EQ(shape_value(tri, 0.5 + 0.3, 1.0), 0.0);
}

TEST(RasterizeBox, HardEdgesAndSoftFalloff) {
  const Box2D hard{0.25, 0.75, 0.25, 0.5, 0.0};
  const TfTable2D t = rasterize_2d(with(hard, colored({1, 0, 0}, 0.5)), 65, 33);
  for (std::size_t j = 0; j < 33; ++j)
    for (std::size_t i = 0; i < 65; ++i) {
      const bool in = i >= 16 && i <= 48 && j >= 8 && j <= 16;  // edges are grid nodes, closed
      ASSERT_NEAR(t.at(i, j).alpha, in ? 0.5f : 0.f, 1e-6) << i << "," << j;
    }
  Box2D soft = hard;
  soft.softness = 0.5;  // falls over a quarter of the width: 0.125 in s, 0.0625 in g
  EXPECT_EQ(shape_value(soft, 0.25, 0.375), 0.0);                 // on the edge
  EXPECT_NEAR(shape_value(soft, 0.25 + 0.0625, 0.375), 0.5, 1e-12);  // half way through the falloff
  EXPECT_NEAR(shape_value(soft, 0.5, 0.375), 1.0, 1e-12);         // the plateau
  EXPECT_NEAR(shape_value(soft, 0.25 + 0.0625, 0.25 + 0.03125), 0.25, 1e-12);  // corner: product
  EXPECT_EQ(shape_value(soft, 0.8, 0.375), 0.0);
  const TfTable2D ts = rasterize_2d(with(soft, colored({1, 0, 0}, 0.5)), 65, 33);
  EXPECT_NEAR(ts.at(18, 12).alpha, 0.5 * shape_value(soft, s_of(18, 65), s_of(12, 33)), 1e-6);
  EXPECT_LT(ts.at(17, 12).alpha, ts.at(19, 12).alpha);
}

TEST(RasterizeRamp, RisesLinearlyAlongItsAxisInsideItsRectangle) {
  const Ramp2D up{0.0, 1.0, 0.2, 0.6, RampAxis::Gradient, false};
  EXPECT_EQ(shape_value(up, 0.3, 0.2), 0.0);
  EXPECT_NEAR(shape_value(up, 0.3, 0.4), 0.5, 1e-12);
  EXPECT_NEAR(shape_value(up, 0.3, 0.6), 1.0, 1e-12);
  EXPECT_EQ(shape_value(up, 0.3, 0.7), 0.0);  // outside the rectangle
  Ramp2D down{0.2, 0.4, 0.0, 1.0, RampAxis::Value, true};
  EXPECT_NEAR(shape_value(down, 0.25, 0.5), 0.75, 1e-12);
  EXPECT_EQ(shape_value(down, 0.5, 0.5), 0.0);
}

TEST(Rasterize1D, ControlPointsArePiecewiseLinearAndConstantBeyondTheEnds) {
  TfDocument doc;
  doc.channels.opacity = {{0.2, {0, 0, 0}}, {0.5, {0.8, 0.8, 0.8}}, {0.8, {0, 0, 0}}};
  doc.channels.color = {{0.0, {1, 0, 0}}, {1.0, {0, 0, 1}}};
  const TfTable1D t = rasterize_1d(doc, 11);
  const float expected[11] = {0, 0, 0, 0.8f / 3, 1.6f / 3, 0.8f, 1.6f / 3, 0.8f / 3, 0, 0, 0};
  for (int i = 0; i < 11; ++i) EXPECT_NEAR(t.entries[i].alpha, expected[i], 1e-6) << i;
  EXPECT_NEAR(t.entries[3].color[0], 0.7f, 1e-6);
  EXPECT_NEAR(t.entries[3].color[2], 0.3f, 1e-6);
  // Empty channels have their defaults.
  EXPECT_EQ(t.entries[5].indirect, (std::array<float, 3>{0, 0, 0}));
  EXPECT_EQ(t.entries[5].shading, 1.f);

  TfDocument step;  // two points at the same s: a step
  step.channels.opacity = {{0.5, {0.1, 0.1, 0.1}}, {0.5, {0.9, 0.9, 0.9}}};
  const TfTable1D st = rasterize_1d(step, 3);
  EXPECT_NEAR(st.entries[0].alpha, 0.1f, 1e-6);
  EXPECT_NEAR(st.entries[1].alpha, 0.9f, 1e-6);
  EXPECT_NEAR(st.entries[2].alpha, 0.9f, 1e-6);
}

TEST(Rasterize1D, GaussianBoxAndRampWidgets) {
  const TfTable1D g = rasterize_1d(with(Gaussian1D{0.5, 0.1}, colored({1, 1, 1}, 0.4)), 101);
  EXPECT_NEAR(g.entries[50].alpha, 0.4f, 1e-6);
  EXPECT_NEAR(g.entries[60].alpha, 0.4 / kE, 1e-6);
  EXPECT_NEAR(g.entries[40].alpha, 0.4 / kE, 1e-6);
  const TfTable1D b = rasterize_1d(with(Box1D{0.2, 0.6, 0.5}, colored({1, 1, 1}, 0.4)), 101);
  EXPECT_EQ(b.entries[19].alpha, 0.f);
  EXPECT_NEAR(b.entries[25].alpha, 0.2f, 1e-6);  // falloff 0.1 wide: half way
  EXPECT_NEAR(b.entries[40].alpha, 0.4f, 1e-6);
  const TfTable1D r = rasterize_1d(with(Ramp1D{0.3, 0.5}, colored({1, 1, 1}, 0.4)), 101);
  EXPECT_EQ(r.entries[30].alpha, 0.f);
  EXPECT_NEAR(r.entries[40].alpha, 0.2f, 1e-6);
  EXPECT_NEAR(r.entries[100].alpha, 0.4f, 1e-6);  // stays up to the end
}

TEST(RasterizeCombination, OpacitiesMultiplyTransmittancesAndColoursAverageByOpacity) {
  TfDocument doc;
  doc.widgets.push_back({1, Box2D{0.0, 1.0, 0.0, 1.0, 0.0}, colored({1, 0, 0}, 0.5, {0.5, 0, 0}, 1.0)});
  doc.widgets.push_back({2, Box2D{0.0, 1.0, 0.0, 1.0, 0.0}, colored({0, 0, 1}, 0.25, {0.5, 0.2, 0}, 0.0)});
  const TfTable2D t = rasterize_2d(doc, 8, 8);
  const TfSample& e = t.at(3, 3);
  EXPECT_NEAR(e.alpha, 1 - 0.5 * 0.75, 1e-6);
  EXPECT_NEAR(e.color[0], 2.0 / 3, 1e-6);
  EXPECT_NEAR(e.color[2], 1.0 / 3, 1e-6);
  EXPECT_NEAR(e.indirect[0], 0.75, 1e-6);
  EXPECT_NEAR(e.indirect[1], 0.2, 1e-6);
  EXPECT_NEAR(e.shading, 2.0 / 3, 1e-6);
}

TEST(RasterizeCombination, IsOrderIndependent) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  TfDocument doc;
  doc.channels.opacity = {{0.1, {0.05, 0.05, 0.05}}, {0.6, {0.3, 0.3, 0.3}}};
  doc.channels.color = {{0.0, {0.2, 0.4, 0.6}}, {1.0, {0.9, 0.1, 0.3}}};
  for (WidgetId id = 1; id <= 12; ++id) {
    Widget w;
    w.id = id;
    w.style = colored({u(rng), u(rng), u(rng)}, u(rng), {u(rng), u(rng), u(rng)}, u(rng));
    w.style.use_color_map = id % 5 == 0;
    switch (id % 6) {
      case 0: w.shape = Gaussian2D{u(rng), u(rng), 0.05 + 0.2 * u(rng), 0.05 + 0.2 * u(rng), 3 * u(rng)}; break;
      case 1: w.shape = Triangle2D{u(rng), 0.1 + 0.5 * u(rng), 0.2 * u(rng), 0.5 + 0.5 * u(rng), u(rng)}; break;
      case 2: w.shape = Box2D{0.2 * u(rng), 0.3 + 0.7 * u(rng), 0.2 * u(rng), 0.3 + 0.7 * u(rng), u(rng)}; break;
      case 3: w.shape = Ramp2D{0.0, 0.5 + 0.5 * u(rng), 0.0, 1.0, RampAxis::Value, id % 2 == 0}; break;
      case 4: w.shape = Gaussian1D{u(rng), 0.02 + 0.1 * u(rng)}; break;
      default: w.shape = Box1D{0.3 * u(rng), 0.4 + 0.6 * u(rng), u(rng)}; break;
    }
    doc.widgets.push_back(sanitized(w));
  }
  apply(doc, PaintStroke{Brush{0.1, 0.5, false, {1, 1, 0}, 0.6, {0.2, 0.2, 0.2}, 0.5}, {{0.3, 0.3}, {0.6, 0.5}}});
  const TfTable2D reference = rasterize_2d(doc, 256, 128);
  const TfTable1D reference_1d = rasterize_1d(doc, 256);
  for (int trial = 0; trial < 5; ++trial) {
    TfDocument shuffled = doc;
    std::shuffle(shuffled.widgets.begin(), shuffled.widgets.end(), rng);
    std::vector<WidgetId> ids(shuffled.widgets.size());
    std::iota(ids.begin(), ids.end(), WidgetId{100});
    std::shuffle(ids.begin(), ids.end(), rng);
    for (std::size_t k = 0; k < ids.size(); ++k) shuffled.widgets[k].id = ids[k];
    EXPECT_LE(max_abs_difference(rasterize_2d(shuffled, 256, 128), reference), 1e-6f) << trial;
    const TfTable1D t1 = rasterize_1d(shuffled, 256);
    for (std::size_t i = 0; i < 256; ++i) ASSERT_NEAR(t1.entries[i].alpha, reference_1d.entries[i].alpha, 1e-6);
  }
  // And the value is the product rule, not a compositing order: check one entry by hand.
  const std::size_t i = 77, j = 40;
  const double s = s_of(i, 256), g = s_of(j, 128);
  double transmittance = 1.0 - evaluate(doc.channels.opacity, Channel::Opacity, s)[0];
  for (const Widget& w : doc.widgets) transmittance *= 1.0 - w.style.opacity * shape_value(w.shape, s, g);
  transmittance *= 1.0 - doc.paint.at(i, j).alpha;
  EXPECT_NEAR(reference.at(i, j).alpha, 1.0 - transmittance, 1e-6);
}

TEST(RasterizeCombination, TwoDRowsEqualTheOneDTableWhereNoTwoDWidgetReaches) {
  TfDocument doc;
  doc.channels.opacity = {{0.2, {0.1, 0.1, 0.1}}, {0.7, {0.6, 0.6, 0.6}}};
  doc.channels.color = {{0.0, {1, 0, 0}}, {1.0, {0, 1, 0}}};
  doc.channels.shading = {{0.0, {0.2, 0.2, 0.2}}, {1.0, {0.9, 0.9, 0.9}}};
  doc.widgets.push_back({1, Gaussian1D{0.4, 0.05}, colored({0, 0, 1}, 0.5)});
  doc.widgets.push_back({2, Box2D{0.0, 1.0, 0.7, 1.0, 0.0}, colored({1, 1, 1}, 0.9)});
  const TfTable1D t1 = rasterize_1d(doc, 64);
  const TfTable2D t2 = rasterize_2d(doc, 64, 32);
  for (std::size_t j : {0u, 5u, 20u})  // g < 0.7
    for (std::size_t i = 0; i < 64; ++i) {
      ASSERT_EQ(t2.at(i, j).alpha, t1.entries[i].alpha);
      ASSERT_EQ(t2.at(i, j).color, t1.entries[i].color);
      ASSERT_EQ(t2.at(i, j).shading, t1.entries[i].shading);
    }
  EXPECT_GT(t2.at(10, 31).alpha, t1.entries[10].alpha);  // the box adds on top
}

TEST(RasterizeCombination, WithoutOpacityColourAndShadingComeFromTheChannels) {
  TfDocument doc;
  doc.channels.color = {{0.0, {0.1, 0.2, 0.3}}};
  doc.channels.shading = {{0.0, {0.4, 0.4, 0.4}}};
  const TfTable2D t = rasterize_2d(doc, 4, 4);
  for (const TfSample& e : t.entries) {
    EXPECT_EQ(e.alpha, 0.f);
    EXPECT_NEAR(e.color[2], 0.3f, 1e-7);
    EXPECT_NEAR(e.shading, 0.4f, 1e-7);
  }
  const TfTable1D empty = rasterize_1d(TfDocument{}, 2);
  EXPECT_EQ(empty.entries[0].color, (std::array<float, 3>{1, 1, 1}));
}

TEST(RasterizeStyle, UseColorMapTakesTheColourChannelAtS) {
  TfDocument doc;
  doc.channels.color = {{0.0, {1, 0, 0}}, {1.0, {0, 0, 1}}};
  WidgetStyle st = colored({0, 1, 0}, 0.5);
  st.use_color_map = true;
  doc.widgets.push_back({1, Box2D{0.0, 1.0, 0.0, 1.0, 0.0}, st});
  const TfTable2D t = rasterize_2d(doc, 5, 3);
  EXPECT_NEAR(t.at(1, 1).color[0], 0.75f, 1e-6);
  EXPECT_NEAR(t.at(1, 1).color[1], 0.f, 1e-6);
  EXPECT_NEAR(t.at(1, 1).color[2], 0.25f, 1e-6);
}

TEST(RasterizeFauxShading, EachContributorsColourRampsToBlackWithItsProfile) {
  const Gaussian2D gw{100.0 / 255, 50.0 / 127, 20.0 / 255, 10.0 / 127, 0.0};
  TfDocument doc = with(gw, colored({0.9, 0.6, 0.3}, 0.6));
  doc.faux_shading = true;
  const TfTable2D t = rasterize_2d(doc, 256, 128);
  EXPECT_NEAR(t.at(100, 50).color[0], 0.9f, 1e-6);      // full colour at the peak
  EXPECT_NEAR(t.at(120, 50).color[0], 0.9 / kE, 1e-6);  // f = 1/e on the contour
  EXPECT_NEAR(t.at(120, 50).alpha, 0.6 / kE, 1e-6);     // opacity untouched
  EXPECT_EQ(t.at(250, 120).color[0], 0.f);              // black where it is transparent

  TfDocument one_d;
  one_d.faux_shading = true;
  one_d.channels.opacity = {{0.0, {0, 0, 0}}, {1.0, {0.5, 0.5, 0.5}}};
  one_d.channels.color = {{0.0, {1, 1, 1}}};
  const TfTable1D t1 = rasterize_1d(one_d, 5);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(t1.entries[i].color[1], i / 4.0, 1e-6);  // alpha / max alpha
}

TEST(RasterizePaint, StrokesShowAndResampleToOtherResolutions) {
  TfDocument doc;
  doc.resolution = {256, 64, 32};
  const Brush brush{0.1, 0.0, false, {0, 1, 0}, 0.8, {0.4, 0.4, 0.4}, 0.3};
  apply(doc, PaintStroke{brush, {{0.5, 0.5}}});
  ASSERT_EQ(doc.paint.width, 64u);
  ASSERT_EQ(doc.paint.height, 32u);
  const TfTable2D same = rasterize_2d(doc, 64, 32);
  EXPECT_NEAR(same.lookup(0.5, 0.5).alpha, 0.8f, 1e-5);
  EXPECT_NEAR(same.lookup(0.5, 0.5).color[1], 1.f, 1e-5);
  EXPECT_NEAR(same.lookup(0.5, 0.5).shading, 0.3f, 1e-5);
  EXPECT_EQ(same.lookup(0.9, 0.9).alpha, 0.f);
  const TfTable2D finer = rasterize_2d(doc, 255, 125);  // another grid: bilinear resampling
  EXPECT_NEAR(finer.lookup(0.5, 0.5).alpha, 0.8f, 1e-4);
  EXPECT_EQ(finer.lookup(0.9, 0.9).alpha, 0.f);
  // Erasing removes the paint again.
  Brush eraser = brush;
  eraser.erase = true;
  eraser.radius = 0.3;
  apply(doc, PaintStroke{eraser, {{0.5, 0.5}}});
  EXPECT_EQ(rasterize_2d(doc, 64, 32).lookup(0.5, 0.5).alpha, 0.f);
}

TEST(RasterizeDocument, DefaultDocumentIsTheDefaultTf) {
  const TfDocument doc = default_document();
  EXPECT_EQ(document_problem(doc), "");
  EXPECT_LE(max_abs_difference(rasterize_2d(doc, 256, 128), make_default_tf_2d(256, 128)), 2e-6f);
  EXPECT_LE(max_abs_difference(rasterize_2d(doc, 37, 19), make_default_tf_2d(37, 19)), 2e-6f);
}

TEST(RasterizeDocument, AnyResolutionInRangeAndClearErrorsOutside) {
  const TfDocument doc = default_document();
  EXPECT_EQ(rasterize_1d(doc, 4096).size(), 4096u);
  EXPECT_EQ(rasterize_1d(doc, 2).size(), 2u);
  const TfTable2D t = rasterize_2d(doc, 2, 2, 0.5);
  EXPECT_EQ(t.entries.size(), 4u);
  EXPECT_DOUBLE_EQ(t.l0, 0.5);
  EXPECT_EQ(rasterize_2d(doc).value_bins, 256u);
  EXPECT_EQ(rasterize_2d(doc).gradient_bins, 128u);
  EXPECT_THROW(rasterize_1d(doc, 1), std::invalid_argument);
  EXPECT_THROW(rasterize_1d(doc, 4097), std::invalid_argument);
  EXPECT_THROW(rasterize_2d(doc, 256, 0), std::invalid_argument);
}
