#pragma once
// A frame drawn with empty-space skipping off and on (FrameSettings::skipping): the largest
// difference of the two images, checking that the second frame skipped and left some bricks out.
// The fixture of the tests that an image does not change with skipping.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "render/image/image.h"
#include "render/slicer/scene_data.h"
#include "render/slicer/slice_renderer.h"

namespace tfwb::test {

// Renders `settings` with skipping off and on; returns the largest difference, checking that
// skipping was used and left some bricks out.
inline double skipping_difference(GlContext& context, const SceneData& scene, FrameSettings settings) {
  // Every slab corrected per fragment: the corrected TF table, which only skipping's interior
  // slabs read, errs by its own tolerance (test_render_corrected_tf.cpp).
  settings.corrected_tf_table = false;
  SliceRenderer renderer(context);
  load_scene(renderer, scene, settings);
  settings.skipping = EmptySpaceSkipping::Off;
  const FrameInfo off_info = renderer.draw(settings);
  const RgbaImage whole = renderer.read();
  settings.skipping = EmptySpaceSkipping::On;
  const FrameInfo on_info = renderer.draw(settings);
  const RgbaImage skipped = renderer.read();
  EXPECT_FALSE(off_info.skipped_empty_space);
  EXPECT_TRUE(on_info.skipped_empty_space);
  EXPECT_EQ(on_info.slice_count, off_info.slice_count);
  EXPECT_LT(on_info.visible_brick_fraction, 0.8);
  EXPECT_GT(on_info.visible_brick_fraction, 0.0);
  double peak = 0.0;
  for (float v : whole.pixels) peak = std::max(peak, double(v));
  EXPECT_GT(peak, 0.05) << "the scene must show something";
  const ImageError e = compare_images(skipped, whole);
  std::printf("  %s%s %s visible %.2f: max abs %.2g\n", mode_name(settings.mode), settings.shading ? " shaded" : "",
              filter_name(frame_filter(settings)), on_info.visible_brick_fraction, e.max_abs);
  return e.max_abs;
}

}  // namespace tfwb::test
