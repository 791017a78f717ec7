// A document scene on a volume with a y volume (a multivariate 2D TF, docs/multivariate.md): the
// scene's y axis is the y volume through its range in the field's form, the renderer draws it in
// post, preint and preclass as the CPU reference does, and empty-space skipping leaves out the
// bricks where y leaves the TF empty.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "classify/io/synthetic_volumes.h"
#include "render/gl/gl_context.h"
#include "render/reference/reference_integrator.h"
#include "render/slicer/slice_renderer.h"
#include "scene/document_scene.h"
#include "support/render_test_scenes.h"

namespace tfwb {
namespace {

// u8 y on a 32^3 grid: 0 for x < 20 (the TF's empty first row), rising from 40 to 95 beyond; the
// bricks of x < 16 (16-voxel bricks, reaching one voxel past their ends) see y = 0 only.
std::shared_ptr<const Volume> half_y_volume() {
  Volume y({32, 32, 32}, ScalarType::U8);
  auto v = y.mutable_voxels<std::uint8_t>();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::size_t x = i % 32;
    v[i] = static_cast<std::uint8_t>(x < 20 ? 0 : 40 + 5 * (x - 20));
  }
  return std::make_shared<const Volume>(std::move(y));
}

FrameSettings settings_for(RenderMode mode) {
  FrameSettings s;
  s.mode = mode;
  s.shading = true;
  s.width = s.height = 48;
  s.camera.azimuth_deg = 30.0;
  s.camera.elevation_deg = 20.0;
  s.slices_per_voxel = 2.0;
  return s;
}

}  // namespace

TEST(DocumentSceneYAxis, TheSceneReadsYAndTheRendererDrawsWhatTheReferenceDraws) {
  VolumeAnalysis analysis(make_synthetic("synthetic:sphere:32"));
  analysis.set_y_volume(half_y_volume());
  const auto context = create_osmesa_context();
  DocumentScene scene(analysis);
  scene.set_table(test::boundary_tf_2d(64, 32, 0.5f));
  ASSERT_TRUE(scene.y_range().has_value());
  EXPECT_EQ(scene.y_range()->lo, 0.0);
  EXPECT_EQ(scene.y_range()->hi, 95.0);
  SliceRenderer renderer(*context);
  for (const RenderMode mode : {RenderMode::Post, RenderMode::Preint, RenderMode::Preclass}) {
    const FrameSettings s = settings_for(mode);
    const SceneData& data = scene.prepare(s);
    ASSERT_NE(data.y_axis, nullptr);
    EXPECT_EQ(data.y_axis->levels, 95);  // whole steps: a 16-bit texture
    EXPECT_FLOAT_EQ(data.y_axis->s[25 + 32 * 5], 65.0f / 95.0f);  // x = 25: y 65 of 0..95
    scene.upload(renderer, s);
    const RgbaImage image = renderer.render(s);
    const RgbaImage reference = render_reference(data, s, {.integrate_preclassified = mode == RenderMode::Preclass});
    const double rmse = compare_images(image, reference).rmse;
    std::printf("  %s: RMSE %.3g against the reference\n", mode_name(mode), rmse);
    EXPECT_LT(rmse, 1e-3) << mode_name(mode);
    double sum = 0.0;
    for (float v : image.pixels) sum += v;
    EXPECT_GT(sum, 1.0) << mode_name(mode) << ": the sphere's y half shows";
  }
  EXPECT_EQ(scene.build_counts().y_axis, 1);
  scene.set_y_range(ValueWindow{0.0, 60.0});
  EXPECT_EQ(scene.prepare(settings_for(RenderMode::Post)).y_axis->s[24], 1.0f);  // y 60 and above: the last row
  EXPECT_EQ(scene.build_counts().y_axis, 2);
}

TEST(DocumentSceneYAxis, SkippingLeavesOutTheBricksWhereYLeavesTheTfEmpty) {
  VolumeAnalysis analysis(make_synthetic("synthetic:sphere:32"));
  analysis.set_y_volume(half_y_volume());
  const auto context = create_osmesa_context();
  DocumentScene scene(analysis);
  // Rows below y = 0.2 empty: the bricks' y range [0, 0] reaches a node or so into its neighbours.
  TfTable2D tf = test::boundary_tf_2d(64, 32, 0.5f);
  for (std::size_t j = 0; j < 7; ++j)
    for (std::size_t i = 0; i < tf.value_bins; ++i) tf.at(i, j).alpha = 0.0f;
  scene.set_table(tf);
  SliceRenderer renderer(*context);
  FrameSettings s = settings_for(RenderMode::Post);
  s.shading = false;
  s.skipping = EmptySpaceSkipping::Off;
  scene.prepare(s);
  scene.upload(renderer, s);
  const RgbaImage whole = renderer.render(s);
  s.skipping = EmptySpaceSkipping::On;
  const FrameInfo info = renderer.draw(s);
  EXPECT_TRUE(info.skipped_empty_space);
  EXPECT_LT(info.visible_brick_fraction, 0.75);  // the x < 16 half's bricks are empty
  EXPECT_LT(compare_images(renderer.render(s), whole).max_abs, 1e-5);
}

// A scene without a y axis drawing with a renderer that another scene gave one (the workbench
// opening another volume of the same dims): the renderer reads g again.
TEST(DocumentSceneYAxis, ASceneWithoutYDropsTheYAxisAnotherSceneLeftInTheRenderer) {
  VolumeAnalysis with_y(make_synthetic("synthetic:sphere:32"));
  with_y.set_y_volume(half_y_volume());
  VolumeAnalysis without_y(make_synthetic("synthetic:sphere:32"));
  const auto context = create_osmesa_context();
  const FrameSettings s = settings_for(RenderMode::Post);
  SliceRenderer shared(*context), fresh(*context);
  {
    DocumentScene first(with_y);
    first.set_table(test::boundary_tf_2d(64, 32, 0.5f));
    first.prepare(s);
    first.upload(shared, s);
    shared.render(s);
  }
  DocumentScene second(without_y);
  second.set_table(test::boundary_tf_2d(64, 32, 0.5f));
  second.prepare(s);
  second.upload(shared, s);
  second.upload(fresh, s);
  EXPECT_EQ(compare_images(shared.render(s), fresh.render(s)).max_abs, 0.0);
}

TEST(DocumentSceneYAxis, WithoutAYVolumeThereIsNoYAxis) {
  VolumeAnalysis analysis(make_synthetic("synthetic:sphere:16"));
  DocumentScene scene(analysis);
  scene.set_table(test::boundary_tf_2d());
  EXPECT_FALSE(scene.y_range().has_value());
  EXPECT_EQ(scene.prepare(settings_for(RenderMode::Post)).y_axis, nullptr);
}

}  // namespace tfwb
