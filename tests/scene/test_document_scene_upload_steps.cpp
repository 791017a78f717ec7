// A document scene's upload in steps (DocumentScene::begin_upload / upload_step), as the
// workbench sends a volume over several UI frames: the textures go up one slab a step, the
// frame drawn afterwards is bit for bit the one after a plain upload(), settings asked for
// between the steps add what they need, and a new value window drops the steps, the renderer
// keeping what it held.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "classify/io/synthetic_volumes.h"
#include "render/gl/gl_context.h"
#include "render/slicer/slice_renderer.h"
#include "scene/document_scene.h"
#include "support/render_test_scenes.h"

namespace tfwb {
namespace {

FrameSettings settings_for(RenderMode mode, bool shading) {
  FrameSettings s = test::oblique_square(48);
  s.mode = mode;
  s.shading = shading;
  s.slices_per_voxel = 2.0;
  return s;
}

// A 40^3 sphere's scene, its gradient texture made slab by slab as the workbench makes it.
struct SphereScene {
  VolumeAnalysis analysis{make_synthetic("synthetic:sphere:40")};
  std::unique_ptr<GlContext> context = create_osmesa_context();
  DocumentScene scene{analysis};
  SphereScene() { scene.set_gradients_on_cpu(false); }
};

// One slice of 40 x 40 gradient texels (8 bytes each) a step; the sphere's float scalars (4 bytes
// a texel) go up two slices a step. Steps yield between slabs: 19 + 39 before the last.
constexpr std::size_t kSlabBytes = 40 * 40 * 8;
constexpr int kStepsBeforeTheLast = 19 + 39;

// The frame of `settings` after a plain upload to a renderer of its own.
RgbaImage uploaded_at_once(DocumentScene& scene, GlContext& context, const FrameSettings& settings) {
  SliceRenderer renderer(context);
  scene.prepare(settings);
  scene.upload(renderer, settings);
  return renderer.render(settings);
}

std::vector<float> pixels(SliceRenderer& renderer, const FrameSettings& settings) { return renderer.render(settings).pixels; }

// Steps until the upload is done; returns how many steps were not the last.
int steps_to_the_end(DocumentScene& scene) {
  int steps = 0;
  while (!scene.upload_step()) ++steps;
  return steps;
}

}  // namespace

TEST(DocumentSceneUploadSteps, AVolumeGoesUpSlabBySlabAndDrawsAsAPlainUpload) {
  SphereScene sphere;
  auto& [analysis, context, scene] = sphere;
  scene.set_table(test::boundary_tf_2d(64, 32, 0.5f));
  const FrameSettings shaded = settings_for(RenderMode::Post, true);
  const RgbaImage expected = uploaded_at_once(scene, *context, shaded);

  SliceRenderer renderer(*context);
  scene.prepare(shaded);
  scene.begin_upload(renderer, shaded, kSlabBytes);
  ASSERT_TRUE(scene.upload_pending());
  ASSERT_EQ(scene.field().levels, 0) << "float scalars";
  EXPECT_EQ(steps_to_the_end(scene), kStepsBeforeTheLast);
  EXPECT_FALSE(scene.upload_pending());
  EXPECT_EQ(pixels(renderer, shaded), expected.pixels);
  // Nothing left to send: the next upload is one step.
  scene.begin_upload(renderer, shaded, kSlabBytes);
  EXPECT_EQ(steps_to_the_end(scene), 0);
}

TEST(DocumentSceneUploadSteps, SettingsAskedForBetweenTheStepsAddWhatTheyNeed) {
  SphereScene sphere;
  auto& [analysis, context, scene] = sphere;
  scene.set_table(test::boundary_tf_2d(64, 32, 0.5f));
  const FrameSettings unshaded = settings_for(RenderMode::Mip, false), shaded = settings_for(RenderMode::Post, true);
  const RgbaImage expected = uploaded_at_once(scene, *context, shaded);

  SliceRenderer renderer(*context);
  scene.prepare(unshaded);  // MIP reads no gradients
  scene.begin_upload(renderer, unshaded, kSlabBytes);
  for (int i = 0; i < 3; ++i) ASSERT_FALSE(scene.upload_step());
  // A shaded 2D TF asked for while the scalars go up: the steps go on and send gradients too.
  scene.prepare(shaded);
  scene.begin_upload(renderer, shaded, kSlabBytes);
  EXPECT_EQ(steps_to_the_end(scene), kStepsBeforeTheLast - 3);
  EXPECT_EQ(pixels(renderer, shaded), expected.pixels);
}

TEST(DocumentSceneUploadSteps, ANewWindowDropsTheStepsAndTheRendererKeepsWhatItHeld) {
  SphereScene sphere;
  auto& [analysis, context, scene] = sphere;
  scene.set_table(test::ramp_tf(0.2, 0.8, 0.5f));
  const FrameSettings post = settings_for(RenderMode::Post, false);
  SliceRenderer renderer(*context);
  scene.prepare(post);
  scene.upload(renderer, post);
  const RgbaImage before = renderer.render(post);

  // Another window: its field is sent in steps, dropped halfway by a third window.
  const ValueWindow w = analysis.default_window();
  const double width = w.hi - w.lo;
  scene.set_table(test::ramp_tf(0.2, 0.8, 0.5f), ValueWindow{w.lo, w.lo + 0.5 * width});
  scene.prepare(post);
  scene.begin_upload(renderer, post, kSlabBytes);
  ASSERT_FALSE(scene.upload_step());
  scene.set_table(test::ramp_tf(0.2, 0.8, 0.5f), ValueWindow{w.lo + 0.2 * width, w.lo + 0.9 * width});
  EXPECT_FALSE(scene.upload_pending());
  EXPECT_EQ(pixels(renderer, post), before.pixels) << "steps dropped halfway changed what the renderer holds";

  // A plain upload afterwards sends the latest window's field whole.
  scene.prepare(post);
  scene.upload(renderer, post);
  EXPECT_EQ(pixels(renderer, post), uploaded_at_once(scene, *context, post).pixels);
  EXPECT_NE(pixels(renderer, post), before.pixels);
}

}  // namespace tfwb
