// Dual-domain interaction: a ray aimed at a feature places (or moves) a widget over it in the
// TF domain. On shells built here and on the CT-like synthetic phantom.
#include <gtest/gtest.h>

#include <algorithm>

#include "classify/io/synthetic_volumes.h"
#include "support/probe_test_volumes.h"
#include "widgets/dual_domain.h"
#include "widgets/rasterize.h"

using namespace tfwb;
using namespace tfwb::test;

namespace {

double percentile(std::vector<float> v, double p) {
  const std::size_t k = static_cast<std::size_t>(p / 100.0 * static_cast<double>(v.size() - 1));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

struct Probed {
  Volume volume;
  std::vector<float> magnitudes;
  double g_max;
  ValueWindow window;
  ProbeResult probe(const ProbeRay& ray) const { return probe_ray(volume, window, magnitudes, g_max, ray); }
};

Probed prepare(Volume v, ValueWindow window) {
  std::vector<float> g = gradient_magnitudes(v);
  const double g_max = percentile(g, 99.9);
  return {std::move(v), std::move(g), g_max, window};
}

double s_of(const ValueWindow& w, double value) { return (value - w.lo) / (w.hi - w.lo); }

// The triangle's value range at its top and at a gradient g.
std::pair<double, double> value_range(const Triangle2D& t) { return {t.apex_s - 0.5 * t.top_width, t.apex_s + 0.5 * t.top_width}; }

}  // namespace

TEST(DualDomain, BoundaryBecomesATriangleAtItsMidValue) {
  Shells sh;  // air 0 | soft 400 | bone 1000, window 0..1000
  const Probed p = prepare(make_shells(sh), {0.0, 1000.0});
  const Vec3d c = shells_centre(sh);
  const ProbeResult r = p.probe({{-10.0, c[1], c[2]}, {1.0, 0.0, 0.0}});
  TfDocument doc;
  const auto edit = dual_domain_edit(doc, r, FeatureChoice::First);
  ASSERT_TRUE(edit);
  ASSERT_TRUE(std::holds_alternative<AddWidget>(*edit));
  const Widget w = std::get<AddWidget>(*edit).widget;
  ASSERT_TRUE(std::holds_alternative<Triangle2D>(w.shape));
  const Triangle2D t = std::get<Triangle2D>(w.shape);
  EXPECT_NEAR(t.apex_s, 0.2, 0.01);  // halfway between air (0) and soft tissue (0.4)
  const auto [lo, hi] = value_range(t);
  EXPECT_LT(lo, 0.2);
  EXPECT_GT(hi, 0.2);
  // Its g range brackets the boundary's peak gradient, the boundary samples near the peak are
  // inside, and its top spans the boundary's samples' values, within air (0) .. soft tissue (0.4).
  const double g_peak = r.samples[r.boundary.index].g;
  EXPECT_LT(t.g_lo, g_peak);
  EXPECT_GT(t.g_hi, g_peak);
  for (std::size_t i = r.boundary.begin; i < r.boundary.end; ++i) {
    if (r.samples[i].g >= 0.8 * g_peak) {
      EXPECT_GT(shape_value(t, r.samples[i].s, r.samples[i].g), 0.0) << i;
    }
    EXPECT_GE(r.samples[i].s, lo - 0.01) << i;
    EXPECT_LE(r.samples[i].s, hi + 0.01) << i;
  }
  EXPECT_GE(lo, -0.01);
  EXPECT_LE(hi, 0.41);
  // The materials themselves (low g) stay out.
  EXPECT_EQ(shape_value(t, 0.0, 0.01), 0.0);
  EXPECT_EQ(shape_value(t, 0.4, 0.01), 0.0);
  // Applied, the TF has opacity at the boundary.
  apply(doc, *edit);
  EXPECT_GT(rasterize_2d(doc).lookup(0.2, g_peak).alpha, 0.1f);
}

TEST(DualDomain, MaterialBecomesAGaussianAtItsMeanWithMinimumSizes) {
  Shells sh;
  const Probed p = prepare(make_shells(sh), {0.0, 1000.0});
  const Vec3d c = shells_centre(sh);
  const ProbeResult r = p.probe({{-10.0, c[1], c[2]}, {1.0, 0.0, 0.0}});
  const auto shape = shape_for_feature(r, FeatureChoice::Material);
  ASSERT_TRUE(shape);
  const Gaussian2D g = std::get<Gaussian2D>(*shape);
  EXPECT_NEAR(g.center_s, 0.4, 0.02);  // soft tissue
  EXPECT_LT(g.center_g, 0.15);
  const PlacementOptions o;
  EXPECT_GE(g.radius_s, o.min_radius_s);
  EXPECT_GE(g.radius_g, o.min_radius_g);
  EXPECT_LT(g.radius_s, 0.1);
  // Its 1/e ellipse holds every material sample.
  for (std::size_t i = r.material.begin; i < r.material.end; ++i)
    EXPECT_GE(shape_value(g, r.samples[i].s, r.samples[i].g), std::exp(-1.0) * 0.999) << i;
}

TEST(DualDomain, MovesAnExistingWidgetKeepingItsIdAndStyle) {
  Shells sh;
  const Probed p = prepare(make_shells(sh), {0.0, 1000.0});
  const Vec3d c = shells_centre(sh);
  const ProbeResult r = p.probe({{-10.0, c[1], c[2]}, {1.0, 0.0, 0.0}});
  TfDocument doc;
  WidgetStyle st;
  st.color = {1, 0, 0};
  st.opacity = 0.7;
  apply(doc, AddWidget{Widget{0, Gaussian2D{0.9, 0.9, 0.05, 0.05, 0.0}, st}});
  apply(doc, AddWidget{Widget{0, Triangle2D{0.8, 0.2, 0.3, 0.9, 0.1}, st}});
  const auto move = dual_domain_edit(doc, r, FeatureChoice::Boundary, WidgetId{2});
  ASSERT_TRUE(move);
  apply(doc, *move);
  ASSERT_EQ(doc.widgets.size(), 2u);
  const Widget& w = *doc.find(2);
  EXPECT_EQ(w.style, st);
  EXPECT_NEAR(std::get<Triangle2D>(w.shape).apex_s, 0.2, 0.01);
  EXPECT_EQ(std::get<Triangle2D>(w.shape).softness, 0.1);  // kept
  const auto to_material = dual_domain_edit(doc, r, FeatureChoice::Material, WidgetId{2});
  apply(doc, *to_material);
  EXPECT_TRUE(std::holds_alternative<Gaussian2D>(doc.find(2)->shape));  // kind adapted
  EXPECT_THROW(dual_domain_edit(doc, r, FeatureChoice::First, WidgetId{9}), std::invalid_argument);
  // A ray that misses places nothing.
  EXPECT_FALSE(dual_domain_edit(doc, p.probe({{-10.0, 500.0, 0.0}, {1.0, 0.0, 0.0}}), FeatureChoice::First));
}

TEST(DualDomain, LandsOnThePhantomBoundaryItWasAimedAt) {
  using M = PhantomMaterials;
  constexpr std::size_t n = 128;  // at 64 voxels the skin and the bone shell are 2.7 voxels apart: one blur
  const ValueWindow ct{M::air, M::bone};  // a CT window: air 0, soft tissue 0.52, bone 1
  const Probed p = prepare(make_synthetic("synthetic:phantom:128"), ct);
  // synthetic_volumes.h: p in [-1, 1] spans the volume, voxel i has p = -1 + 2 (i + 0.5) / N, at i mm.
  const double centre = 0.5 * n - 0.5;
  auto mm = [&](double pc) { return (pc + 1.0) * 0.5 * n - 0.5; };

  // From outside through the centre: the first boundary is the skin, air | soft tissue.
  {
    const ProbeResult r = p.probe({{-5.0, centre, centre}, {1.0, 0.0, 0.0}});
    ASSERT_TRUE(r.boundary.found());
    EXPECT_NEAR(r.samples[r.boundary.index].position_mm[0], mm(-kPhantomSkinRadii[0]), 1.0);
    const auto shape = shape_for_feature(r, FeatureChoice::First);
    ASSERT_TRUE(shape);
    const Triangle2D t = std::get<Triangle2D>(*shape);
    const double skin = s_of(ct, 0.5 * (M::air + M::soft_tissue));
    const auto [lo, hi] = value_range(t);
    EXPECT_LE(lo, skin);
    EXPECT_GE(hi, skin);
    EXPECT_NEAR(t.apex_s, skin, 0.03);
    EXPECT_EQ(shape_value(t, s_of(ct, M::bone), 0.02), 0.0);
    EXPECT_EQ(shape_value(t, s_of(ct, M::soft_tissue), 0.01), 0.0);
  }
  // From inside the skull outwards (-x): the first boundary is soft tissue | bone.
  {
    const ProbeResult r = p.probe({{centre, centre, centre}, {-1.0, 0.0, 0.0}});
    ASSERT_TRUE(r.boundary.found());
    EXPECT_NEAR(r.samples[r.boundary.index].position_mm[0], mm(-kPhantomBoneInner * kPhantomSkinRadii[0]), 1.0);
    const Triangle2D t = std::get<Triangle2D>(*shape_for_feature(r, FeatureChoice::Boundary));
    const double inner = s_of(ct, 0.5 * (M::soft_tissue + M::bone));
    const auto [lo, hi] = value_range(t);
    EXPECT_LE(lo, inner);
    EXPECT_GE(hi, inner);
    EXPECT_NEAR(t.apex_s, inner, 0.03);
    // The material behind it is bone.
    const Gaussian2D g = std::get<Gaussian2D>(*shape_for_feature(r, FeatureChoice::Material));
    EXPECT_NEAR(g.center_s, s_of(ct, M::bone), 0.05);
  }
}
