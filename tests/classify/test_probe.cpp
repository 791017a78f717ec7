// Probing a ray through a volume: clipping to the box, trilinear reconstruction of s and g,
// and the first feature along the ray.
#include <gtest/gtest.h>

#include <cmath>

#include "classify/analysis/probe.h"
#include "support/probe_test_volumes.h"

using namespace tfwb;
using namespace tfwb::test;

namespace {

// f(x, y, z) = 2x + 3y - z + 5 in mm, anisotropic spacing and a shifted origin.
Volume linear_volume() {
  Volume v({9, 7, 5}, ScalarType::F32, {0.5, 1.0, 2.0}, {10.0, -3.0, 4.0});
  auto vox = v.mutable_voxels<float>();
  for (std::size_t z = 0; z < 5; ++z)
    for (std::size_t y = 0; y < 7; ++y)
      for (std::size_t x = 0; x < 9; ++x) {
        const double px = 10.0 + 0.5 * x, py = -3.0 + 1.0 * y, pz = 4.0 + 2.0 * z;
        vox[v.index(x, y, z)] = static_cast<float>(2 * px + 3 * py - pz + 5);
      }
  return v;
}

double linear_value(const Vec3d& p) { return 2 * p[0] + 3 * p[1] - p[2] + 5; }

}  // namespace

TEST(ProbeClip, EntersAndLeavesAtTheVoxelCellBox) {
  const Volume v = linear_volume();  // box: x [9.75, 14.25], y [-3.5, 3.5], z [3, 13]
  const auto hit = clip_ray_to_box(v, {{0.0, 0.0, 8.0}, {2.0, 0.0, 0.0}});
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->first, 9.75, 1e-12);
  EXPECT_NEAR(hit->second, 14.25, 1e-12);
  EXPECT_FALSE(clip_ray_to_box(v, {{0.0, 5.0, 8.0}, {1.0, 0.0, 0.0}}));   // passes beside it
  EXPECT_FALSE(clip_ray_to_box(v, {{20.0, 0.0, 8.0}, {1.0, 0.0, 0.0}}));  // box is behind the origin
  const auto inside = clip_ray_to_box(v, {{12.0, 0.0, 8.0}, {0.0, 0.0, -1.0}});
  ASSERT_TRUE(inside);
  EXPECT_EQ(inside->first, 0.0);  // the origin is inside: start there
  EXPECT_NEAR(inside->second, 5.0, 1e-12);
}

TEST(Probe, SamplesOnlyInsideTheBoxAtTheChosenStep) {
  const Volume v = linear_volume();
  const std::vector<float> g(v.voxel_count(), 1.f);
  const ProbeRay ray{{0.0, 0.5, 8.0}, {1.0, 0.0, 0.0}};
  ProbeOptions o;
  o.step_mm = 0.1;
  const ProbeResult r = probe_ray(v, {0.0, 100.0}, g, 1.0, ray, o);
  ASSERT_EQ(r.samples.size(), 46u);  // (14.25 - 9.75) / 0.1 + 1
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    EXPECT_NEAR(r.samples[k].t_mm, 9.75 + 0.1 * k, 1e-9);
    EXPECT_NEAR(r.samples[k].position_mm[0], r.samples[k].t_mm, 1e-9);
    EXPECT_EQ(r.samples[k].position_mm[1], 0.5);
  }
  o.step_mm = 0.0;  // default: half the smallest spacing (0.25 mm)
  const ProbeResult d = probe_ray(v, {0.0, 100.0}, g, 1.0, ray, o);
  ASSERT_GE(d.samples.size(), 2u);
  EXPECT_NEAR(d.samples[1].t_mm - d.samples[0].t_mm, 0.25, 1e-12);
  EXPECT_TRUE(probe_ray(v, {0.0, 1.0}, g, 1.0, {{0.0, 50.0, 8.0}, {1.0, 0.0, 0.0}}).samples.empty());
}

TEST(Probe, TrilinearReconstructionIsExactOnALinearFieldInPhysicalCoordinates) {
  const Volume v = linear_volume();
  std::vector<float> mags(v.voxel_count());
  for (std::size_t i = 0; i < mags.size(); ++i) mags[i] = static_cast<float>(i % 7);  // arbitrary
  const ValueWindow w{0.0, 60.0};
  // An oblique ray through the interior (voxel centres span x [10, 14], y [-3, 3], z [4, 12]).
  const ProbeRay ray{{10.2, -2.5, 4.5}, {3.0, 4.0, 6.0}};
  ProbeOptions o;
  o.step_mm = 0.37;
  const ProbeResult r = probe_ray(v, w, mags, 6.0, ray, o);
  ASSERT_GT(r.samples.size(), 5u);
  int interior = 0;
  for (const ProbeSample& p : r.samples) {
    const Vec3d& q = p.position_mm;
    if (q[0] < 10 || q[0] > 14 || q[1] < -3 || q[1] > 3 || q[2] < 4 || q[2] > 12) continue;  // clamped half cells
    ++interior;
    EXPECT_NEAR(p.value, linear_value(q), 1e-4);
    EXPECT_NEAR(p.s, std::clamp(linear_value(q) / 60.0, 0.0, 1.0), 1e-6);
    EXPECT_GE(p.g, 0.f);
    EXPECT_LE(p.g, 1.f);
  }
  EXPECT_GT(interior, 5);
}

TEST(Probe, GradientMagnitudeIsInterpolatedAndNormalizedByGMax) {
  Volume v({4, 4, 4}, ScalarType::U8);
  std::vector<float> mags(v.voxel_count());
  for (std::size_t z = 0; z < 4; ++z)
    for (std::size_t y = 0; y < 4; ++y)
      for (std::size_t x = 0; x < 4; ++x) mags[v.index(x, y, z)] = 10.f * x;  // 0, 10, 20, 30 along x
  ProbeOptions o;
  o.step_mm = 0.25;
  const ProbeResult r = probe_ray(v, {0.0, 1.0}, mags, 20.0, {{-1.0, 1.5, 2.0}, {1.0, 0.0, 0.0}}, o);
  for (const ProbeSample& p : r.samples) {
    const double x = std::clamp(p.position_mm[0], 0.0, 3.0);
    EXPECT_NEAR(p.g, std::min(1.0, 10.0 * x / 20.0), 1e-6) << x;  // clamped at g_max
  }
  const ProbeResult none = probe_ray(v, {0.0, 1.0}, mags, 0.0, {{-1.0, 1.5, 2.0}, {1.0, 0.0, 0.0}}, o);
  for (const ProbeSample& p : none.samples) EXPECT_EQ(p.g, 0.f);  // g_max 0: no gradient domain
}

TEST(Probe, FindsTheFirstBoundaryAndTheMaterialBehindIt) {
  Shells sh;  // air 0 | soft 400 | bone 1000 inside; window 0..1000
  const Volume v = make_shells(sh);
  const std::vector<float> mags = gradient_magnitudes(v);
  const Vec3d c = shells_centre(sh);
  const ProbeRay ray{{-10.0, c[1], c[2]}, {1.0, 0.0, 0.0}};
  const ProbeResult r = probe_ray(v, {0.0, 1000.0}, mags, max_of(mags), ray);
  ASSERT_TRUE(r.boundary.found());
  ASSERT_TRUE(r.first_feature);
  EXPECT_EQ(*r.first_feature, r.boundary.index);
  const ProbeSample& b = r.samples[r.boundary.index];
  // The air/soft-tissue boundary at radius 16 mm, where s is halfway between 0 and 0.4.
  EXPECT_NEAR(c[0] - b.position_mm[0], sh.r_outer, 0.26);
  EXPECT_NEAR(b.s, 0.2, 0.035);  // within half a step (0.25 mm) of the true boundary
  EXPECT_LT(r.boundary.begin, r.boundary.index);
  EXPECT_GT(r.boundary.end, r.boundary.index + 1);
  for (std::size_t i = r.boundary.begin; i < r.boundary.end; ++i) EXPECT_GE(r.samples[i].g, 0.5f * b.g);
  EXPECT_NEAR(r.boundary.s, 0.2, 0.01);  // refined between samples: the mid value
  EXPECT_GE(r.boundary.g, b.g);  // the peak sample
  // Not the stronger soft/bone boundary further in.
  EXPECT_GT(c[0] - b.position_mm[0], sh.r_inner + 4.0);

  ASSERT_TRUE(r.material.found());
  EXPECT_EQ(r.material.kind, FeatureKind::Material);
  EXPECT_GE(r.material.begin, r.boundary.end);
  EXPECT_NEAR(r.material.s, 0.4, 0.01);
  for (std::size_t i = r.material.begin; i < r.material.end; ++i) {
    EXPECT_NEAR(r.samples[i].s, 0.4, 0.03);
    const double radius = c[0] - r.samples[i].position_mm[0];
    EXPECT_GT(radius, sh.r_inner);
    EXPECT_LT(radius, sh.r_outer);
  }
}

TEST(Probe, WithoutGradientsFallsBackToTheFirstMaterialChange) {
  Volume v({16, 4, 4}, ScalarType::F32);
  auto vox = v.mutable_voxels<float>();
  for (std::size_t i = 0; i < v.voxel_count(); ++i) vox[i] = (i % 16) >= 10 ? 100.f : 0.f;
  const std::vector<float> zero(v.voxel_count(), 0.f);
  const ProbeResult r = probe_ray(v, {0.0, 100.0}, zero, 1.0, {{-2.0, 1.5, 1.5}, {1.0, 0.0, 0.0}});
  EXPECT_FALSE(r.boundary.found());
  ASSERT_TRUE(r.material.found());
  ASSERT_TRUE(r.first_feature);
  const ProbeSample& m = r.samples[*r.first_feature];
  EXPECT_GT(m.position_mm[0], 9.0);
  EXPECT_LE(m.position_mm[0], 10.0);
  EXPECT_NEAR(r.samples[r.material.index].s, 1.0, 1e-6);

  const std::vector<float> flat(v.voxel_count(), 0.f);
  Volume c({4, 4, 4}, ScalarType::F32);
  const ProbeResult nothing = probe_ray(c, {0.0, 1.0}, std::vector<float>(64, 0.f), 1.0,
                                        {{-2.0, 1.5, 1.5}, {1.0, 0.0, 0.0}});
  EXPECT_FALSE(nothing.first_feature);
  EXPECT_FALSE(nothing.material.found());
}

TEST(Probe, RejectsBadRaysAndMismatchedGradients) {
  const Volume v = linear_volume();
  const std::vector<float> g(v.voxel_count(), 0.f);
  EXPECT_THROW(probe_ray(v, {0, 1}, g, 1.0, {{0, 0, 0}, {0, 0, 0}}), std::invalid_argument);
  EXPECT_THROW(probe_ray(v, {0, 1}, g, 1.0, {{0, 0, 0}, {NAN, 0, 1}}), std::invalid_argument);
  EXPECT_THROW(probe_ray(v, {0, 1}, g, 1.0, {{INFINITY, 0, 0}, {0, 0, 1}}), std::invalid_argument);
  EXPECT_THROW(probe_ray(v, {0, 1}, std::vector<float>(3), 1.0, {{0, 0, 0}, {1, 0, 0}}), std::invalid_argument);
  ProbeOptions tiny;
  tiny.step_mm = 1e-9;
  EXPECT_THROW(probe_ray(v, {0, 1}, g, 1.0, {{0, 0, 8}, {1, 0, 0}}, tiny), std::invalid_argument);
}
