// Classify-here's triangles fit the arch of the boundary they were placed on: the top width is
// the value span between the two materials the boundary separates (read along the probed ray),
// not the width that would enclose every low-g sample of the transition. On the CT-like
// phantom (materials known), the engine CT and a head CT of the shared data (materials read
// off the ray here, at the lowest g within 4 mm either side of the boundary's peak).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <memory>

#include "classify/analysis/volume_analysis.h"
#include "classify/io/synthetic_volumes.h"
#include "classify/io/volume_io.h"
#include "support/probe_test_volumes.h"
#include "support/test_support.h"
#include "widgets/dual_domain.h"

using namespace tfwb;

namespace {

struct Fit {
  ProbeResult probe;
  Triangle2D triangle;
};

// Probes the ray from voxel coordinates `from` along `direction` with the volume's default window
// and g_max (what the workbench does) and places the boundary's triangle.
Fit fit(VolumeAnalysis& a, Vec3d from, Vec3d direction) {
  const Volume& v = a.volume();
  ProbeRay ray{{}, direction};
  for (int k = 0; k < 3; ++k) ray.origin_mm[k] = v.origin_mm()[k] + from[k] * v.spacing_mm()[k];
  Fit f{probe_ray(v, a.default_window(), a.gradient_magnitudes(), a.gradient_max(), ray), {}};
  EXPECT_TRUE(f.probe.boundary.found());
  if (!f.probe.boundary.found()) return f;
  const auto shape = shape_for_feature(f.probe, FeatureChoice::Boundary);
  f.triangle = std::get<Triangle2D>(*shape);
  return f;
}

// The top's value range [apex - w/2, apex + w/2].
std::pair<double, double> top_range(const Triangle2D& t) { return {t.apex_s - 0.5 * t.top_width, t.apex_s + 0.5 * t.top_width}; }

// The materials' s on either side: at the lowest g within `reach_mm` before and after the peak.
std::pair<double, double> materials_along(const ProbeResult& r, double reach_mm = 4.0) {
  const auto& smp = r.samples;
  const double t_peak = smp[r.boundary.index].t_mm;
  std::size_t front = r.boundary.index, back = r.boundary.index;
  for (std::size_t i = 0; i < smp.size(); ++i) {
    if (smp[i].t_mm >= t_peak - reach_mm && smp[i].t_mm < t_peak && smp[i].g < smp[front].g) front = i;
    if (smp[i].t_mm > t_peak && smp[i].t_mm <= t_peak + reach_mm && smp[i].g < smp[back].g) back = i;
  }
  return std::minmax(double(smp[front].s), double(smp[back].s));
}

// The s noise of a material plateau (the phantom's soft tissue carries texture of about 0.01):
// a sample above half the peak may already sit on the plateau, a little beyond the material's value.
constexpr double kNoise = 0.02;

// The properties every placement has: the top at most the span between the materials (plus
// `margin`), its corners over the arch (inside [s_a, s_b]), the top covering the s of the samples
// with g above half the peak, and the samples near the peak (g >= 0.8 of it) inside.
void expect_fits(const Fit& f, std::pair<double, double> materials, double margin, const char* what) {
  SCOPED_TRACE(what);
  const auto [s_a, s_b] = materials;
  const Triangle2D& t = f.triangle;
  const auto [lo, hi] = top_range(t);
  std::printf("%s: top width %.3f of the value range (materials at s %.3f and %.3f)\n", what, t.top_width, s_a, s_b);
  EXPECT_LE(t.top_width, s_b - s_a + margin);
  EXPECT_GE(lo, s_a - margin);
  EXPECT_LE(hi, s_b + margin);
  const auto& smp = f.probe.samples;
  double peak = 0.0;
  for (std::size_t i = f.probe.boundary.begin; i < f.probe.boundary.end; ++i) peak = std::max(peak, double(smp[i].g));
  for (std::size_t i = f.probe.boundary.begin; i < f.probe.boundary.end; ++i) {
    ASSERT_GE(smp[i].g, 0.5 * peak - 1e-6) << i;  // the boundary run is the samples above half the peak
    EXPECT_GE(smp[i].s, lo - kNoise) << i;
    EXPECT_LE(smp[i].s, hi + kNoise) << i;
    if (smp[i].g >= 0.8 * peak) {
      EXPECT_GT(shape_value(t, smp[i].s, smp[i].g), 0.0) << i;
    }
  }
}

double s_of(const ValueWindow& w, double value) { return (value - w.lo) / (w.hi - w.lo); }

}  // namespace

TEST(DualDomainFit, PhantomTrianglesStayInsideTheirArches) {
  using M = PhantomMaterials;
  VolumeAnalysis a(make_synthetic("synthetic:phantom"));  // 128^3, 1 mm
  const ValueWindow w = a.default_window();
  const double c = 63.5;
  // From outside through the centre: the skin, air | soft tissue.
  const Fit skin = fit(a, {-5.0, c, c}, {1.0, 0.0, 0.0});
  expect_fits(skin, {s_of(w, M::air), s_of(w, M::soft_tissue)}, 0.0, "phantom air | soft tissue");
  EXPECT_NEAR(skin.triangle.apex_s, s_of(w, 0.5 * (M::air + M::soft_tissue)), 0.03);
  EXPECT_GT(skin.triangle.top_width, 0.8 * (s_of(w, M::soft_tissue) - s_of(w, M::air)));
  // From the centre outwards: soft tissue | bone.
  const Fit bone = fit(a, {c, c, c}, {-1.0, 0.0, 0.0});
  expect_fits(bone, {s_of(w, M::soft_tissue), s_of(w, M::bone)}, 0.0, "phantom soft tissue | bone");
  EXPECT_NEAR(bone.triangle.apex_s, s_of(w, 0.5 * (M::soft_tissue + M::bone)), 0.03);
  EXPECT_GT(bone.triangle.top_width, 0.8 * (s_of(w, M::bone) - s_of(w, M::soft_tissue)));
}

TEST(DualDomainFit, EngineTrianglesFitTheBoundaryTheyWerePlacedOn) {
  TFWB_REQUIRE_SHARED_DATA();
  VolumeAnalysis a(load_volume((test::shared_data_dir() / "engine" / "engine.nii.gz").string()));
  struct Ray {
    Vec3d from, direction;
    const char* what;
  };
  for (const Ray& r : {Ray{{-5.0, 128.0, 64.0}, {1.0, 0.0, 0.0}, "engine along +x"},
                       Ray{{128.0, -5.0, 64.0}, {0.0, 1.0, 0.0}, "engine along +y"},
                       Ray{{128.0, 128.0, -5.0}, {0.0, 0.0, 1.0}, "engine along +z"},
                       Ray{{128.0, 100.0, 64.0}, {1.0, 0.0, 0.0}, "engine from inside along +x"}}) {
    const Fit f = fit(a, r.from, r.direction);
    if (!f.probe.boundary.found()) continue;
    expect_fits(f, materials_along(f.probe), 0.02, r.what);
  }
}

TEST(DualDomainFit, HeadCtTrianglesFitTheBoundaryTheyWerePlacedOn) {
  TFWB_REQUIRE_SHARED_DATA();
  VolumeAnalysis a(load_volume((test::shared_data_dir() / "ct_pitch_head" / "CT_pitch.nii.gz").string()));
  // Through the middle slice: air | skin from the side, air | skull from the front.
  const Fit side = fit(a, {-5.0, 124.0, 29.0}, {1.0, 0.0, 0.0});
  if (side.probe.boundary.found()) expect_fits(side, materials_along(side.probe), 0.02, "head CT along +x");
  const Fit front = fit(a, {87.0, -5.0, 29.0}, {0.0, 1.0, 0.0});
  if (front.probe.boundary.found()) expect_fits(front, materials_along(front.probe), 0.02, "head CT along +y");
}

// A ray that starts inside a transition holds one material only: the corners are as far from the
// apex as that one (the shells' air | soft tissue, 0 | 0.4, entered 0.5 mm before its mid radius).
TEST(DualDomainFit, ARayStartingInsideTheTransitionSizesTheTriangleFromTheOtherMaterial) {
  test::Shells sh;
  const Volume v = test::make_shells(sh);
  const std::vector<float> g = test::gradient_magnitudes(v);
  const double g_max = *std::max_element(g.begin(), g.end());
  const Vec3d c = test::shells_centre(sh);
  const ProbeResult r = probe_ray(v, {0.0, 1000.0}, g, g_max, {{c[0] - sh.r_outer - 0.5, c[1], c[2]}, {1.0, 0.0, 0.0}});
  ASSERT_TRUE(r.boundary.found());
  ASSERT_GE(r.samples.front().g, 0.5 * r.samples[r.boundary.index].g) << "the ray starts inside the transition";
  const Triangle2D t = std::get<Triangle2D>(*shape_for_feature(r, FeatureChoice::Boundary));
  EXPECT_NEAR(t.apex_s, 0.2, 0.02);
  const auto [lo, hi] = top_range(t);
  EXPECT_GE(lo, -0.01);
  EXPECT_LE(hi, 0.41);
  EXPECT_GT(t.top_width, 0.3);  // not the sliver up to the first sample's value
}
