// Preclass's voxels built in the background (DocumentScene::set_background_tables, the workbench's
// mode; scene/background_preclassification.h): prepare() returns at once with the voxels pending,
// the voxels installed later draw bit for bit what the synchronous scene draws (1D TF, 2D TF with
// gradients made on the worker or on the CPU, 2D TF over a y volume), an edit or a new window
// during a build never lets stale voxels through, another mode stops a stale build, and the
// scene goes cleanly while a build runs.
#include <gtest/gtest.h>

#include <memory>

#include "classify/io/synthetic_volumes.h"
#include "render/gl/gl_context.h"
#include "render/slicer/slice_renderer.h"
#include "scene/document_scene.h"
#include "support/scene_documents.h"
#include "support/render_test_scenes.h"
#include "widgets/edit_action.h"

namespace tfwb {
namespace {

using test::move_triangle;
using test::ramp_document;
using test::triangle_document;

FrameSettings preclass_frame(bool shading = true) {
  FrameSettings s = test::oblique_square(40);
  s.mode = RenderMode::Preclass;
  s.shading = shading;
  s.slices_per_voxel = 2.0;
  return s;
}

// u8 y rising along x on a 28^3 grid: a 2D TF over it reads y, not g.
std::shared_ptr<const Volume> ramp_y_volume() {
  Volume y({28, 28, 28}, ScalarType::U8);
  auto v = y.mutable_voxels<std::uint8_t>();
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<std::uint8_t>(9 * (i % 28));
  return std::make_shared<const Volume>(std::move(y));
}

// The frame a scene without background builds draws for `doc` (gradients on the CPU).
RgbaImage synchronous_frame(VolumeAnalysis& analysis, GlContext& context, const TfDocument& doc, const FrameSettings& s) {
  DocumentScene scene(analysis);
  scene.set_document(doc);
  scene.prepare(s);
  SliceRenderer renderer(context);
  scene.upload(renderer, s);
  return renderer.render(s);
}

// The scene's renderer is one for the whole test, as the workbench's view has one: the scene
// knows the renderer it uploaded to by its address (a renderer made where the last one was would
// look like it).
RgbaImage frame_of(DocumentScene& scene, SliceRenderer& renderer, const FrameSettings& s) {
  scene.upload(renderer, s);
  return renderer.render(s);
}

double total(const RgbaImage& image) {
  double sum = 0.0;
  for (float v : image.pixels) sum += v;
  return sum;
}

}  // namespace

TEST(DocumentScenePreclass, BackgroundVoxelsArePendingUntilBuiltAndDrawWhatTheSynchronousOnesDraw) {
  const auto context = create_osmesa_context();
  VolumeAnalysis phantom(make_synthetic("synthetic:phantom:28"));
  VolumeAnalysis with_y(make_synthetic("synthetic:phantom:28"));
  with_y.set_y_volume(ramp_y_volume());
  const struct {
    const char* name;
    VolumeAnalysis& analysis;
    TfDocument doc;
    bool gradients_on_cpu;
  } cases[] = {{"1D TF", phantom, ramp_document(), false},
               {"2D TF, gradients made on the worker", phantom, triangle_document(), false},
               {"2D TF, gradients on the CPU", phantom, triangle_document(), true},
               {"2D TF over a y volume", with_y, triangle_document(), false}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const FrameSettings s = preclass_frame();
    DocumentScene scene(c.analysis);
    scene.set_background_tables(true);
    scene.set_gradients_on_cpu(c.gradients_on_cpu);
    scene.set_document(c.doc);
    scene.prepare(s);
    EXPECT_TRUE(scene.preclassification_pending());
    EXPECT_EQ(scene.build_counts().preclassified, 0);
    SliceRenderer renderer(*context);
    EXPECT_THROW(scene.upload(renderer, s), std::logic_error) << "no voxels to send yet: the caller draws post";
    const std::uint64_t before = scene.generation();
    scene.wait_for_tables();
    scene.prepare(s);
    EXPECT_FALSE(scene.preclassification_pending());
    EXPECT_NE(scene.generation(), before) << "the installed voxels make the view redraw";
    const RgbaImage image = frame_of(scene, renderer, s);
    EXPECT_GT(total(image), 1.0) << "the phantom shows";
    EXPECT_EQ(image.pixels, synchronous_frame(c.analysis, *context, c.doc, s).pixels);
    const auto counts = scene.build_counts();
    EXPECT_EQ(counts.preclassified, 1);
    EXPECT_EQ(counts.background_preclassifications, 1u);

    // Nothing changed: nothing is built again, and post waits for nothing.
    scene.prepare(s);
    FrameSettings post = s;
    post.mode = RenderMode::Post;
    scene.prepare(post);
    EXPECT_FALSE(scene.preclassification_pending());
    EXPECT_EQ(scene.build_counts().background_preclassifications, 1u);
  }
}

TEST(DocumentScenePreclass, EditsAndWindowsDuringABuildNeverInstallStaleVoxels) {
  const auto context = create_osmesa_context();
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:32"));
  const FrameSettings s = preclass_frame();
  DocumentScene scene(analysis);
  SliceRenderer renderer(*context);
  scene.set_background_tables(true);
  scene.set_gradients_on_cpu(false);
  TfDocument doc = triangle_document();
  scene.set_document(doc);
  scene.prepare(s);
  scene.wait_for_tables();  // the first TF's voxels are done but not installed yet

  // Two quick edits and a new window: the finished voxels and those of the middle TF are stale.
  move_triangle(doc, 0.6);
  scene.set_document(doc);
  scene.prepare(s);
  EXPECT_TRUE(scene.preclassification_pending()) << "the voxels of the TF before the edit are not installed";
  move_triangle(doc, 0.5);
  apply(doc, SetWindow{ValueWindow{10.0, 200.0}});
  scene.set_document(doc);
  scene.prepare(s);
  EXPECT_TRUE(scene.preclassification_pending());
  scene.wait_for_tables();
  scene.prepare(s);
  ASSERT_FALSE(scene.preclassification_pending());
  EXPECT_EQ(scene.build_counts().preclassified, 1) << "only the last TF's voxels were installed";
  EXPECT_EQ(frame_of(scene, renderer, s).pixels, synchronous_frame(analysis, *context, doc, s).pixels);

  // An edit while another mode draws: its build is asked for when preclass draws again.
  move_triangle(doc, 0.7);
  scene.set_document(doc);
  FrameSettings post = s;
  post.mode = RenderMode::Post;
  scene.prepare(post);
  EXPECT_FALSE(scene.preclassification_pending());
  const std::uint64_t started = scene.build_counts().background_preclassifications;
  scene.prepare(s);
  EXPECT_TRUE(scene.preclassification_pending());
  scene.wait_for_tables();
  EXPECT_EQ(scene.build_counts().background_preclassifications, started + 1);
  scene.prepare(s);
  EXPECT_EQ(frame_of(scene, renderer, s).pixels, synchronous_frame(analysis, *context, doc, s).pixels);
}

TEST(DocumentScenePreclass, DestroyingTheSceneOrSwitchingBuildsOffWhileItClassifiesIsClean) {
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:64"));
  for (int i = 0; i < 3; ++i) {
    DocumentScene scene(analysis);
    scene.set_background_tables(true);
    scene.set_gradients_on_cpu(false);
    scene.set_document(triangle_document());
    scene.prepare(preclass_frame());
    EXPECT_TRUE(scene.preclassification_pending());
  }  // each goes while its build may run: the build is stopped and joined
  DocumentScene scene(analysis);
  scene.set_background_tables(true);
  scene.set_document(triangle_document());
  scene.prepare(preclass_frame());
  scene.set_background_tables(false);  // stops the build: the scene classifies synchronously again
  scene.prepare(preclass_frame());
  EXPECT_FALSE(scene.preclassification_pending());
  EXPECT_EQ(scene.build_counts().preclassified, 1);
}

}  // namespace tfwb
