// The reduced frame drawn while dragging (render/slicer/interactive_settings.h): the plain
// reduction, the further one a load asks for (pixels and sample rate each by sqrt(load), with
// their floors), and the load's steering towards a target drawing time.
#include <gtest/gtest.h>

#include <cmath>

#include "render/slicer/interactive_settings.h"

namespace tfwb {
namespace {

FrameSettings full_frame() {
  FrameSettings s;
  s.width = 800;
  s.height = 600;
  s.slices_per_voxel = 2.0;
  s.mode = RenderMode::Preint;
  s.filter = ReconstructionFilter::BSpline;
  return s;
}

TEST(InteractiveSettings, WithoutLoadHalfTheSidesAQuarterOfTheRatePostAndTrilinear) {
  const FrameSettings r = interactive_settings(full_frame());
  EXPECT_EQ(r.width, 400);
  EXPECT_EQ(r.height, 300);
  EXPECT_EQ(r.slices_per_voxel, 0.5);
  EXPECT_EQ(r.mode, RenderMode::Post);
  EXPECT_EQ(r.filter, ReconstructionFilter::Trilinear);
  EXPECT_EQ(interactive_settings(full_frame(), 1.0), r);
  EXPECT_EQ(interactive_settings(full_frame(), 0.25), r) << "a load below 1 reduces nothing more";
}

TEST(InteractiveSettings, ALoadCutsPixelsAndRateEachBySqrtOfIt) {
  const FrameSettings r = interactive_settings(full_frame(), 16.0);
  EXPECT_EQ(r.width, 200);  // pixels / 4: each side / 2
  EXPECT_EQ(r.height, 150);
  EXPECT_DOUBLE_EQ(r.slices_per_voxel, 0.125);  // rate / 4
  const double plain = 400.0 * 300.0 * 0.5, loaded = r.width * r.height * r.slices_per_voxel;
  EXPECT_NEAR(plain / loaded, 16.0, 1e-9);

  FrameSettings counted = full_frame();
  counted.slice_count = 400;
  EXPECT_EQ(interactive_settings(counted, 16.0).slice_count, 25);  // 100 / 4
}

TEST(InteractiveSettings, TheLoadStopsAtSixtyFourPixelsASideAndOneSampleIn32Voxels) {
  const FrameSettings r = interactive_settings(full_frame(), kMaxInteractiveLoad * 100.0);
  EXPECT_EQ(r.width, 71);  // 400 / 1024^(1/4) = 71.1: above the floor
  EXPECT_DOUBLE_EQ(r.slices_per_voxel, 1.0 / 32.0);
  FrameSettings small = full_frame();
  small.width = small.height = 100;  // reduced: 50, below the floor already
  EXPECT_EQ(interactive_settings(small, kMaxInteractiveLoad).width, 50);
  small.width = small.height = 200;
  EXPECT_EQ(interactive_settings(small, kMaxInteractiveLoad).width, 64);
  FrameSettings counted = full_frame();
  counted.slice_count = 40;  // reduced: 10
  EXPECT_EQ(interactive_settings(counted, kMaxInteractiveLoad).slice_count, 8);
  counted.slice_count = 20;  // reduced: 5, below the floor already
  EXPECT_EQ(interactive_settings(counted, kMaxInteractiveLoad).slice_count, 5);
}

// Frames costing c / load converge to the target in a few frames, from above and from below,
// and stay within [1, kMaxInteractiveLoad].
TEST(InteractiveSettings, TheLoadConvergesToTheTargetTime) {
  const double target = 20.0;
  for (const double cost : {2500.0, 60.0, 21.0}) {
    double load = 1.0;
    for (int frame = 0; frame < 12; ++frame) load = next_interactive_load(load, cost / load, target);
    EXPECT_NEAR(cost / load, target, 0.05 * target) << "cost " << cost;
  }
  double load = 64.0;  // a cheap scene after a dear one: back down, not below 1
  for (int frame = 0; frame < 30; ++frame) load = next_interactive_load(load, 5.0 / load, target);
  EXPECT_EQ(load, 1.0);
  EXPECT_EQ(next_interactive_load(1.0, 1e9, target), kMaxInteractiveLoad);
  EXPECT_EQ(next_interactive_load(8.0, std::nan(""), target), 8.0);
  EXPECT_EQ(next_interactive_load(8.0, 0.0, target), 8.0);
}

}  // namespace
}  // namespace tfwb
