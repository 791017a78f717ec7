// Preclass in DocumentScene: the shader classifies the voxels around each sample (the TF at the
// 8 voxels, their colours interpolated), so the scene builds nothing for it and holds nothing
// more than post: a TF edit draws at once, with background tables (the workbench's mode) too.
// Whatever gives a 2D TF its second coordinate at the voxels (the gradient texture, the
// shader's differences of the scalar texture, a y volume), the frames converge to the CPU's
// pre-classified field (render/slicer/preclassification.h through the reference integrator).
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "classify/io/synthetic_volumes.h"
#include "render/gl/gl_context.h"
#include "render/reference/reference_integrator.h"
#include "render/slicer/slice_renderer.h"
#include "scene/document_scene.h"
#include "support/render_test_scenes.h"
#include "support/scene_documents.h"

namespace tfwb {
namespace {

using test::move_triangle;
using test::ramp_document;
using test::triangle_document;

FrameSettings preclass_frame(double slices_per_voxel) {
  FrameSettings s = test::oblique_square(40);
  s.mode = RenderMode::Preclass;
  s.shading = false;
  s.slices_per_voxel = slices_per_voxel;
  return s;
}

// u8 y rising along x on a 28^3 grid: a 2D TF over it reads y, not g.
std::shared_ptr<const Volume> ramp_y_volume() {
  Volume y({28, 28, 28}, ScalarType::U8);
  auto v = y.mutable_voxels<std::uint8_t>();
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<std::uint8_t>(9 * (i % 28));
  return std::make_shared<const Volume>(std::move(y));
}

double total(const RgbaImage& image) {
  double sum = 0.0;
  for (float v : image.pixels) sum += v;
  return sum;
}

}  // namespace

TEST(DocumentScenePreclass, DrawsAtOnceAndATfEditBuildsNothing) {
  const auto context = create_osmesa_context();
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:32"));
  const FrameSettings s = preclass_frame(2.0);
  DocumentScene scene(analysis);
  scene.set_background_tables(true);
  scene.set_gradients_on_cpu(false);
  TfDocument doc = triangle_document();
  scene.set_document(doc);
  scene.prepare(s);
  EXPECT_FALSE(scene.preintegration_pending()) << "nothing is built for preclass";
  SliceRenderer renderer(*context);
  scene.upload(renderer, s);
  const RgbaImage before = renderer.render(s);
  EXPECT_GT(total(before), 1.0) << "the phantom shows";
  const DocumentScene::BuildCounts counts = scene.build_counts();
  EXPECT_EQ(counts.background_builds, 0u);

  move_triangle(doc, 0.6);
  scene.set_document(doc);
  scene.prepare(s);
  scene.upload(renderer, s);
  const RgbaImage after = renderer.render(s);
  EXPECT_NE(after.pixels, before.pixels) << "the edit shows in the next frame";
  EXPECT_EQ(scene.build_counts().gradients, counts.gradients);
  EXPECT_EQ(scene.build_counts().tf, counts.tf + 1);
  EXPECT_EQ(scene.build_counts().background_builds, 0u);
}

// Marschner-Lobb is far from constant at the box's faces, so the border voxels' g (one-sided
// differences on the CPU) shows in the image: the shader's g at a voxel must be the CPU's there
// too, not the clamped texture's half difference.
TEST(DocumentScenePreclass, EverySourceOfTheTfsSecondCoordinateConvergesToTheCpusClassification) {
  const auto context = create_osmesa_context();
  VolumeAnalysis ml(make_synthetic("synthetic:marschner-lobb:24"));
  VolumeAnalysis with_y(make_synthetic("synthetic:phantom:28"));
  with_y.set_y_volume(ramp_y_volume());
  const struct {
    const char* name;
    VolumeAnalysis& analysis;
    TfDocument doc;
    GradientSource source;
  } cases[] = {{"1D TF", ml, ramp_document(), GradientSource::Texture},
               {"2D TF, gradient texture", ml, triangle_document(), GradientSource::Texture},
               {"2D TF, shader gradients", ml, triangle_document(), GradientSource::Shader},
               {"2D TF over a y volume", with_y, triangle_document(), GradientSource::Texture}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    // The truth: the CPU's classified voxels (gradients on the CPU), interpolated and integrated.
    DocumentScene truth(c.analysis);
    truth.set_gradient_source(GradientSource::Texture);
    truth.set_document(c.doc);
    const RgbaImage reference = render_reference(truth.prepare(preclass_frame(1.0)), preclass_frame(1.0),
                                                 {.integrate_preclassified = true});
    EXPECT_GT(total(reference), 1.0);

    DocumentScene scene(c.analysis);
    scene.set_background_tables(true);
    scene.set_gradients_on_cpu(false);
    scene.set_gradient_source(c.source);
    scene.set_document(c.doc);
    SliceRenderer renderer(*context);
    double last = 1.0;
    for (const double rate : {1.0, 2.0, 4.0}) {
      const FrameSettings s = preclass_frame(rate);
      scene.prepare(s);
      scene.upload(renderer, s);
      const double rmse = compare_images(renderer.render(s), reference).rmse;
      std::printf("  %s, %g samples per voxel: RMSE %.3g\n", c.name, rate, rmse);
      EXPECT_LT(rmse, 0.5 * last) << rate << " samples per voxel";
      last = rmse;
    }
    EXPECT_LT(last, 4e-4);  // measured 3.7e-5 to 2.6e-4 (a wrong g at the border voxels: 4.5e-2)
  }
}

}  // namespace tfwb
