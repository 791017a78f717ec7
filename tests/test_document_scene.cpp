// The scene a TF document makes (app/document_scene.h): each part is computed once and again only
// when what it depends on changed, and what the renderer draws from it equals a scene loaded
// from scratch.
#include <gtest/gtest.h>

#include "app/document_scene.h"
#include "classify/synthetic_volumes.h"
#include "render/gl_context.h"
#include "render/slice_renderer.h"
#include "widgets/edit_action.h"
#include "widgets/rasterize.h"

namespace tfwb::app {
namespace {

TfDocument triangle_document() {
  TfDocument doc = default_document();
  apply(doc, SetResolution{TableResolution{.entries_1d = 64, .value_bins = 64, .gradient_bins = 16}});  // quick tables
  apply(doc, AddWidget{Widget{.shape = Triangle2D{.apex_s = 0.75, .top_width = 0.3}, .style = {.opacity = 0.8}}});
  return doc;
}

FrameSettings small_frame(FrameMode mode) {
  FrameSettings s;
  s.mode = mode;
  s.width = s.height = 24;
  return s;
}

TEST(DocumentScene, GradientsOnceAndThePreintegrationTableOnlyWhenTheTfOrTheSpacingChanged) {
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:24"));
  DocumentScene scene(analysis);
  TfDocument doc = triangle_document();
  scene.set_document(doc);
  FrameSettings preint = small_frame(FrameMode::Preint);
  scene.prepare(preint);
  EXPECT_TRUE(scene.tf_is_2d());
  auto counts = scene.build_counts();
  EXPECT_EQ(counts.field, 1);
  EXPECT_EQ(counts.tf, 1);
  EXPECT_EQ(counts.gradients, 1);  // the 2D TF reads g
  EXPECT_EQ(counts.preintegration, 1);

  // The camera turns (the spacing of rate-based slices does not change), render settings change:
  // nothing is rebuilt.
  preint.camera.azimuth_deg += 40.0;
  apply(doc, SetRenderSettings{RenderSettings{.shading = false}});
  apply(doc, Select{{doc.widgets.back().id}});
  scene.set_document(doc);
  scene.prepare(preint);
  counts = scene.build_counts();
  EXPECT_EQ(counts.tf, 1);
  EXPECT_EQ(counts.preintegration, 1);
  EXPECT_EQ(counts.gradients, 1);

  // Another slice rate: a new table, same TF.
  preint.slices_per_voxel = 0.5;
  scene.prepare(preint);
  EXPECT_EQ(scene.build_counts().preintegration, 2);
  EXPECT_EQ(scene.build_counts().tf, 1);

  // A TF edit: the TF and the table are rebuilt, the gradients are not.
  Widget w = doc.widgets.back();
  std::get<Triangle2D>(w.shape).apex_s = 0.5;
  apply(doc, SetWidget{w});
  scene.set_document(doc);
  scene.prepare(preint);
  counts = scene.build_counts();
  EXPECT_EQ(counts.tf, 2);
  EXPECT_EQ(counts.preintegration, 3);
  EXPECT_EQ(counts.gradients, 1);
  EXPECT_EQ(counts.field, 1);

  // A new window rebuilds the field only.
  apply(doc, SetWindow{ValueWindow{-500.0, 1000.0}});
  scene.set_document(doc);
  scene.prepare(preint);
  counts = scene.build_counts();
  EXPECT_EQ(counts.field, 2);
  EXPECT_EQ(counts.tf, 2);
  EXPECT_EQ(counts.preintegration, 3);
}

TEST(DocumentScene, TheTableFollowsTheDocumentAndIsOneDimensionalWithoutTwoDimensionalWidgets) {
  VolumeAnalysis analysis(make_synthetic("synthetic:sphere:16"));
  DocumentScene scene(analysis);
  TfDocument doc;
  doc.channels.opacity = {{0.2, {0.0, 0.0, 0.0}}, {0.9, {0.7, 0.7, 0.7}}};
  scene.set_document(doc);
  const SceneData& data = scene.prepare(small_frame(FrameMode::Post));
  ASSERT_NE(data.tf_1d, nullptr);
  EXPECT_EQ(data.tf_2d, nullptr);
  EXPECT_EQ(data.gradients, nullptr) << "unshaded post with a 1D TF needs no gradients";
  const TfTable1D expected = rasterize_1d(doc, doc.resolution.entries_1d, scene.l0_mm());
  ASSERT_EQ(data.tf_1d->entries.size(), expected.entries.size());
  for (std::size_t i = 0; i < expected.entries.size(); ++i) EXPECT_EQ(data.tf_1d->entries[i].alpha, expected.entries[i].alpha);
  EXPECT_EQ(data.tf_1d->l0, 1.0);
}

TEST(DocumentScene, UploadingOnlyTheChangesDrawsWhatAFreshSceneDraws) {
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:24"));
  const auto context = create_osmesa_context();
  DocumentScene scene(analysis);
  SliceRenderer renderer(*context);
  TfDocument doc = triangle_document();
  for (const FrameMode mode : {FrameMode::Preint, FrameMode::Post, FrameMode::Preclass, FrameMode::Preint}) {
    // Each pass edits the TF, then draws through the long-lived scene and renderer.
    Widget w = doc.widgets.back();
    std::get<Triangle2D>(w.shape).top_width += 0.05;
    apply(doc, SetWidget{w});
    FrameSettings settings = small_frame(mode);
    settings.shading = true;
    scene.set_document(doc);
    scene.prepare(settings);
    scene.upload(renderer, settings);
    const RgbaImage incremental = renderer.render(settings);

    DocumentScene fresh_scene(analysis);
    SliceRenderer fresh_renderer(*context);
    fresh_scene.set_document(doc);
    load_scene(fresh_renderer, fresh_scene.prepare(settings), settings);
    const RgbaImage fresh = fresh_renderer.render(settings);
    EXPECT_EQ(compare_images(incremental, fresh).max_abs, 0.0) << mode_name(mode);
    double sum = 0.0;
    for (float v : fresh.pixels) sum += v;
    EXPECT_GT(sum, 1.0) << mode_name(mode) << ": the triangle shows";
  }
}

// After a control point moves, the table the scene updates in place equals one built from scratch.
TEST(DocumentScene, PreintegrationTableAfterATfEditEqualsAFullBuild) {
  VolumeAnalysis analysis(make_synthetic("synthetic:sphere:16"));
  DocumentScene scene(analysis);
  TfDocument doc;
  doc.channels.opacity = {{0.2, {0.0, 0.0, 0.0}}, {0.5, {0.4, 0.4, 0.4}}, {0.9, {0.7, 0.7, 0.7}}};
  doc.channels.color = {{0.0, {0.2, 0.4, 1.0}}, {1.0, {1.0, 0.6, 0.1}}};
  const FrameSettings preint = small_frame(FrameMode::Preint);
  scene.set_document(doc);
  scene.prepare(preint);
  apply(doc, MoveControlPoint{.channel = Channel::opacity, .index = 1, .point = {0.55, {0.9, 0.9, 0.9}}});
  scene.set_document(doc);
  const SceneData& data = scene.prepare(preint);
  ASSERT_NE(data.preintegration, nullptr);
  const double length = slice_spacing_mm(preint, scene.field().extent_mm(), scene.field().spacing_mm);
  const PreintegrationTable full = build_preintegration_table(rasterize_1d(doc, doc.resolution.entries_1d, scene.l0_mm()), length);
  EXPECT_EQ(data.preintegration->rgba, full.rgba);
  EXPECT_EQ(scene.build_counts().preintegration, 2);
}

TEST(DocumentScene, FrameSettingsComeFromTheDocumentsRenderSettings) {
  RenderSettings r;
  r.mode = RenderMode::iso;
  r.shading = false;
  r.surface_scalar = false;
  r.slices_per_voxel = 3.0;
  r.iso_value = 0.25;
  r.light_direction = {0.0, 1.0, 0.0};
  const FrameSettings f = frame_settings_for(r);
  EXPECT_EQ(f.mode, FrameMode::Iso);
  EXPECT_FALSE(f.shading);
  EXPECT_FALSE(f.surface_scalar);
  EXPECT_EQ(f.slices_per_voxel, 3.0);
  EXPECT_EQ(f.iso_value, 0.25);
  EXPECT_EQ(f.lighting.light_in_view, glm::dvec3(0.0, 1.0, 0.0));
}

}  // namespace
}  // namespace tfwb::app
