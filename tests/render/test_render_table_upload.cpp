// Table uploads after an edit (SliceRenderer::set_transfer_function, set_preintegration): only
// the box of texels that changed is sent, nothing for a no-op, new storage for another size or
// kind, and the image equals that of a renderer given the new table from scratch.
#include <gtest/gtest.h>

#include "classify/preintegration/preintegration_2d.h"
#include "classify/preintegration/preintegration_update.h"
#include "render/slicer/slice_renderer.h"
#include "support/gl_test_fixture.h"
#include "support/render_test_scenes.h"

namespace tfwb {
namespace {

class TableUploadTest : public test::GlContextTest {
 protected:
  static constexpr std::size_t kN = 24;  // voxels per edge
  ScalarField field = test::blob_field(kN);
  GradientVolume gradients = GradientVolume::from_vectors(field.dims, test::blob_gradient(kN), 0.1);

  FrameSettings settings(RenderMode mode) const {
    FrameSettings s;
    s.mode = mode;
    s.width = s.height = 40;
    s.slices_per_voxel = 1.0;
    return s;
  }
  double slab_mm() const { return slice_spacing_mm(settings(RenderMode::Preint), field.extent_mm(), field.spacing_mm); }

  // The image of a renderer that got every table of `scene` from scratch.
  RgbaImage fresh_image(SceneData scene, RenderMode mode) {
    scene.volume = &field;
    scene.gradients = &gradients;
    SliceRenderer fresh(context());
    load_scene(fresh, scene, settings(mode));
    return fresh.render(settings(mode));
  }
  // How far `renderer`'s image is from that of a renderer loaded from scratch with `scene`.
  double difference_from_fresh(SliceRenderer& renderer, SceneData scene, RenderMode mode) {
    return compare_images(renderer.render(settings(mode)), fresh_image(scene, mode)).max_abs;
  }
  void load(SliceRenderer& r) {
    r.set_volume(field);
    r.set_gradients(gradients);
  }
};

TEST_F(TableUploadTest, OneNodeEditOfA1DTfUploadsOneTexel) {
  SliceRenderer renderer(context());
  load(renderer);
  TfTable1D tf = test::ramp_tf(0.3, 0.9, 0.4);
  const TableUpload first = renderer.set_transfer_function(tf);
  EXPECT_TRUE(first.reallocated);
  EXPECT_EQ(first.texels, 2 * tf.size());  // colour + alpha, indirect + shading weight
  renderer.render(settings(RenderMode::Post));

  tf.entries[150].alpha = 0.9f;  // colour and alpha only: one texel of one texture
  const TableUpload edit = renderer.set_transfer_function(tf);
  EXPECT_FALSE(edit.reallocated);
  EXPECT_EQ(edit.texels, 1u);
  EXPECT_EQ(difference_from_fresh(renderer, {.tf_1d = &tf}, RenderMode::Post), 0.0);

  for (std::size_t i = 100; i <= 119; ++i) tf.entries[i].alpha *= 0.5f;  // a range of 20 nodes
  EXPECT_EQ(renderer.set_transfer_function(tf).texels, 20u);
  tf.entries[7].shading = 0.5f;
  tf.entries[9].indirect = {0.1f, 0.2f, 0.3f};  // the other texture: texels 7..9 of it
  EXPECT_EQ(renderer.set_transfer_function(tf).texels, 3u);
  EXPECT_EQ(difference_from_fresh(renderer, {.tf_1d = &tf}, RenderMode::Post), 0.0);
}

TEST_F(TableUploadTest, NoOpEditUploadsNothing) {
  SliceRenderer renderer(context());
  load(renderer);
  const TfTable1D tf = test::ramp_tf(0.3, 0.9, 0.4);
  renderer.set_transfer_function(tf);
  const TableUpload again = renderer.set_transfer_function(tf);
  EXPECT_EQ(again.texels, 0u);
  EXPECT_FALSE(again.reallocated);
  const TfTable2D tf_2d = test::boundary_tf_2d();
  renderer.set_transfer_function(tf_2d);
  EXPECT_EQ(renderer.set_transfer_function(tf_2d).texels, 0u);
}

TEST_F(TableUploadTest, AnotherSizeOrKindReallocates) {
  SliceRenderer renderer(context());
  load(renderer);
  renderer.set_transfer_function(test::ramp_tf(0.3, 0.9, 0.4, 256));
  const TfTable1D smaller = test::ramp_tf(0.3, 0.9, 0.4, 128);
  const TableUpload resized = renderer.set_transfer_function(smaller);
  EXPECT_TRUE(resized.reallocated);
  EXPECT_EQ(resized.texels, 2 * 128u);
  EXPECT_EQ(difference_from_fresh(renderer, {.tf_1d = &smaller}, RenderMode::Post), 0.0);
  const TfTable2D tf_2d = test::boundary_tf_2d(64, 32);
  EXPECT_TRUE(renderer.set_transfer_function(tf_2d).reallocated);  // 1D -> 2D
  const TableUpload other_2d = renderer.set_transfer_function(test::boundary_tf_2d(64, 16));
  EXPECT_TRUE(other_2d.reallocated);
  EXPECT_EQ(other_2d.texels, 2 * 64u * 16u);
}

TEST_F(TableUploadTest, RectangleEditOfA2DTfUploadsItsSubRectangle) {
  SliceRenderer renderer(context());
  load(renderer);
  TfTable2D tf = test::boundary_tf_2d(64, 32);
  renderer.set_transfer_function(tf);
  for (std::size_t j = 5; j <= 8; ++j)
    for (std::size_t i = 10; i <= 19; ++i) tf.at(i, j).alpha = 0.6f;
  tf.at(40, 20).color = {1.f, 0.f, 0.f};  // the bounding rectangle grows to [10, 40] x [5, 20]
  const TableUpload edit = renderer.set_transfer_function(tf);
  EXPECT_FALSE(edit.reallocated);
  EXPECT_EQ(edit.texels, 31u * 16u);
  EXPECT_EQ(difference_from_fresh(renderer, {.tf_2d = &tf}, RenderMode::Post), 0.0);
}

// A 1D TF's table: entry (f, b) changes when f and b lie on either side of an edited node, so
// the bounding rectangle of an edit spans the table; what the edit saves there is the
// recomputation (classify), and a no-op sends nothing.
TEST_F(TableUploadTest, PreintegrationTableOfA1DTfUpdatesAfterAnEdit) {
  SliceRenderer renderer(context());
  load(renderer);
  TfTable1D tf = test::ramp_tf(0.3, 0.9, 0.6, 64);
  PreintegrationCache cache;
  const auto texture = [&] { return PreintegrationTexture::from_table(cache.table(tf, slab_mm()), true); };
  renderer.set_transfer_function(tf);
  const TableUpload first = renderer.set_preintegration(texture());
  EXPECT_TRUE(first.reallocated);
  EXPECT_EQ(first.texels, 2u * 64 * 64);  // RGBA and indirect
  renderer.render(settings(RenderMode::Preint));

  // A colour edit changes the associated colours only: the RGBA texture, not the indirect one
  // (indirect opacities and the slab opacity).
  tf.entries[40].color = {1.f, 0.f, 0.f};
  renderer.set_transfer_function(tf);
  const TableUpload colour = renderer.set_preintegration(texture());
  EXPECT_FALSE(colour.reallocated);
  EXPECT_EQ(colour.texels, 64u * 64u);
  // An opacity edit changes both (the indirect texture carries the slab opacity as A).
  tf.entries[40].alpha = 0.05f;
  renderer.set_transfer_function(tf);
  const PreintegrationTexture edited = texture();
  const TableUpload edit = renderer.set_preintegration(edited);
  EXPECT_FALSE(edit.reallocated);
  EXPECT_EQ(edit.texels, 2u * 64u * 64u);
  EXPECT_EQ(difference_from_fresh(renderer, {.tf_1d = &tf, .preintegration = &edited}, RenderMode::Preint), 0.0);
  EXPECT_EQ(renderer.set_preintegration(edited).texels, 0u);
}

// A 2D TF's 3D table: only the gradient nodes whose row changed are uploaded.
TEST_F(TableUploadTest, PreintegrationTableOfA2DTfUploadsTheChangedGradientNodes) {
  SliceRenderer renderer(context());
  load(renderer);
  TfTable2D tf = test::boundary_tf_2d(32, 16);
  PreintegrationCache cache;
  const auto texture = [&] { return PreintegrationTexture::from_table(cache.table(tf, slab_mm(), tf.gradient_bins)); };
  renderer.set_transfer_function(tf);
  EXPECT_EQ(renderer.set_preintegration(texture()).texels, 32u * 32u * 16u);
  for (std::size_t j = 6; j <= 8; ++j) tf.at(15, j).alpha = 0.8f;
  renderer.set_transfer_function(tf);
  const PreintegrationTexture edited = texture();
  EXPECT_EQ(cache.last_update().tables_updated, 3u);
  const TableUpload edit = renderer.set_preintegration(edited);
  EXPECT_FALSE(edit.reallocated);
  EXPECT_EQ(edit.texels, 32u * 32u * 3u);
  EXPECT_EQ(difference_from_fresh(renderer, {.tf_2d = &tf, .preintegration = &edited}, RenderMode::Preint), 0.0);
  // Another slab length: the cache rebuilds, the texture keeps its size (no new storage).
  const PreintegrationTexture longer = PreintegrationTexture::from_table(cache.table(tf, 2.0 * slab_mm(), tf.gradient_bins));
  EXPECT_FALSE(renderer.set_preintegration(longer).reallocated);
  EXPECT_TRUE(renderer.set_preintegration(PreintegrationTexture::from_table(cache.table(tf, slab_mm(), 8))).reallocated);
}

// A texture filled into another texture's memory (the workbench recycles the one it showed
// before) is the texture made fresh: sizes, length and every float, the indirect channels only
// when asked for.
TEST(PreintegrationTextureTest, FilledIntoARecycledTextureItIsTheFreshOne) {
  const PreintegrationTable3D table = build_preintegration_table_2d(test::boundary_tf_2d(16, 5), 1.5, 5);
  const PreintegrationTable3D other = build_preintegration_table_2d(test::boundary_tf_2d(12, 4), 0.7, 4);
  const PreintegrationTexture first = PreintegrationTexture::from_table(other, true);
  const PreintegrationTexture plain = PreintegrationTexture::from_table(table, false);
  const PreintegrationTexture recycled = PreintegrationTexture::from_table(table, false, PreintegrationTexture(first));
  EXPECT_EQ(recycled.size, plain.size);
  EXPECT_EQ(recycled.gradient_bins, plain.gradient_bins);
  EXPECT_EQ(recycled.segment_length_mm, plain.segment_length_mm);
  EXPECT_EQ(recycled.rgba, plain.rgba);
  EXPECT_TRUE(recycled.indirect_rgba.empty()) << "not asked for: the recycled texture's are dropped";
  const PreintegrationTexture with = PreintegrationTexture::from_table(table, true, PreintegrationTexture(plain));
  EXPECT_EQ(with.rgba, plain.rgba);
  EXPECT_EQ(with.indirect_rgba, table.indirect_rgba());
}

}  // namespace
}  // namespace tfwb
