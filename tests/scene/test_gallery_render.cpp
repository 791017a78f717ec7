// The design gallery's thumbnails (scene/gallery.h): each is the slice renderer's frame of its TF
// at the thumbnail settings, the same on every run; a progress callback that says stop ends the
// gallery early; the thumbnail of a smooth TF is close to the frame at the document's rate.
#include <gtest/gtest.h>

#include <memory>

#include "classify/io/synthetic_volumes.h"
#include "render/gl/gl_context.h"
#include "render/slicer/slice_renderer.h"
#include "scene/document_scene.h"
#include "scene/gallery.h"
#include "widgets/material_suggest_tf.h"

using namespace tfwb;

namespace {

GalleryOptions small_gallery() {
  GalleryOptions o;
  o.sampling.count = 6;
  o.sampling.seed = 5;
  o.clusters = 3;
  o.thumbnail_size = 32;
  return o;
}

RgbaImage frame_of(VolumeAnalysis& analysis, GlContext& context, const TfDocument& doc, const FrameSettings& settings) {
  DocumentScene scene(analysis);
  SliceRenderer renderer(context);
  scene.set_document(doc);
  scene.prepare(settings);
  scene.upload(renderer, settings);
  return renderer.render(settings);
}

}  // namespace

TEST(GalleryRender, ThumbnailsAreTheRenderersFramesOfTheirTfsAndRepeat) {
  const auto context = create_osmesa_context();
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:32"));
  const GalleryOptions o = small_gallery();
  // Without a document the gallery starts from the TF proposed from the 2D histogram.
  const TfDocument start = gallery_starting_point(analysis);
  const SuggestedTf suggested = suggest_transfer_function(analysis);
  ASSERT_FALSE(suggested.widgets.empty());
  EXPECT_EQ(start, suggested_document(suggested));
  const TfDocument current = default_document();
  EXPECT_EQ(gallery_starting_point(analysis, &current), current);
  const Gallery gallery = make_gallery(analysis, *context, start, o);
  ASSERT_EQ(gallery.samples.size(), 6u);
  ASSERT_EQ(gallery.thumbnails.size(), 6u);
  ASSERT_EQ(gallery.shown.size(), 3u);
  EXPECT_EQ(gallery.layout.cells.size(), 3u);
  const FrameSettings settings = thumbnail_settings(gallery.samples[4], o);
  EXPECT_EQ(settings.mode, RenderMode::Post);  // preint and preclass are drawn as post
  EXPECT_EQ(settings.width, 32);
  EXPECT_EQ(settings.slices_per_voxel, 0.5);
  EXPECT_FALSE(settings.global_light.enabled());
  const RgbaImage alone = frame_of(analysis, *context, gallery.samples[4], settings);
  EXPECT_EQ(compare_images(gallery.thumbnails[4], alone).max_abs, 0.0);
  const Gallery again = make_gallery(analysis, *context, start, o);
  EXPECT_EQ(again.shown, gallery.shown);
  for (std::size_t i = 0; i < gallery.thumbnails.size(); ++i)
    EXPECT_EQ(compare_images(again.thumbnails[i], gallery.thumbnails[i]).max_abs, 0.0) << i;
  double total = 0.0;
  for (const float v : gallery.thumbnails[0].pixels) total += v;
  EXPECT_GT(total, 1.0);  // not an empty frame
}

TEST(GalleryRender, AProgressThatSaysStopEndsTheGalleryWithoutShowingAny) {
  const auto context = create_osmesa_context();
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:32"));
  std::size_t calls = 0;
  const Gallery gallery = make_gallery(analysis, *context, default_document(), small_gallery(),
                                       [&](std::size_t done, std::size_t total) {
                                         ++calls;
                                         EXPECT_EQ(total, 6u);
                                         return done < 2;
                                       });
  EXPECT_EQ(calls, 2u);
  EXPECT_EQ(gallery.thumbnails.size(), 2u);
  EXPECT_TRUE(gallery.shown.empty());
}

TEST(GalleryRender, ASmoothTfsThumbnailIsCloseToItsFrameAtTheDocumentsRate) {
  const auto context = create_osmesa_context();
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:32"));
  GalleryOptions o = small_gallery();
  o.thumbnail_size = 64;
  const TfDocument doc = default_document();
  const FrameSettings thumbnail = thumbnail_settings(doc, o);
  FrameSettings full = thumbnail;
  full.slices_per_voxel = doc.render.slices_per_voxel;  // 2
  const double rmse =
      compare_images(frame_of(analysis, *context, doc, thumbnail), frame_of(analysis, *context, doc, full)).rmse;
  EXPECT_GT(rmse, 0.0);
  EXPECT_LT(rmse, 0.02);
}

TEST(GalleryRender, BadOptionsAreRefusedBeforeAnyRendering) {
  GalleryOptions o = small_gallery();
  o.clusters = 7;
  EXPECT_NE(gallery_options_problem(o).find("asked for 7"), std::string::npos);
  o.clusters = 3;
  o.thumbnail_size = 4;
  EXPECT_NE(gallery_options_problem(o).find("thumbnail size"), std::string::npos);
  const auto context = create_osmesa_context();
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:16"));
  EXPECT_THROW(make_gallery(analysis, *context, default_document(), o), std::invalid_argument);
}
