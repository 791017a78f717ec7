// A turntable drawn from one DocumentScene (scene/turntable.h, as `tfwb render --turntable` and the
// workbench draw it): every part of the scene is built once for all frames, and each frame is the
// image the renderer draws with the turned camera on its own.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "classify/io/synthetic_volumes.h"
#include "render/image/image_io.h"
#include "render/slicer/slice_renderer.h"
#include "scene/document_scene.h"
#include "scene/timed_frame.h"
#include "scene/turntable.h"
#include "support/gl_test_fixture.h"
#include "support/test_support.h"
#include "widgets/edit_action.h"

namespace tfwb {
namespace {

class TurntableRender : public test::GlContextTest {};

TEST_F(TurntableRender, BuildsTheSceneOnceAndTurnsOnlyTheCamera) {
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:24"));
  DocumentScene scene(analysis);
  scene.set_preintegration_sources({.tf_1d = PreintegrationSource::Table, .tf_2d = PreintegrationSource::Table});
  TfDocument doc = default_document();
  apply(doc, SetResolution{TableResolution{.entries_1d = 64, .value_bins = 64, .gradient_bins = 16}});
  scene.set_document(doc);
  FrameSettings settings;
  settings.mode = RenderMode::Preint;
  settings.shading = true;
  settings.width = 32;
  settings.height = 24;
  settings.camera.azimuth_deg = 10.0;
  SliceRenderer renderer(context());

  test::TempDir dir;
  Turntable turntable(settings, parse_turntable_output((dir / "f%d.png").string(), "", "-o"), {.frames = 3});
  std::vector<double> azimuths;
  std::vector<int> progress;
  render_turntable(
      turntable,
      [&](const FrameSettings& s) {
        azimuths.push_back(s.camera.azimuth_deg);
        EXPECT_EQ(s.mode, settings.mode);
        EXPECT_EQ(s.width, 32);
        return draw_timed(scene, renderer, s, 0).image;
      },
      [&](int done, int count) {
        EXPECT_EQ(count, 3);
        progress.push_back(done);
      });
  EXPECT_EQ(azimuths, (std::vector<double>{10.0, 130.0, 250.0}));
  EXPECT_EQ(progress, (std::vector<int>{1, 2, 3}));
  const DocumentScene::BuildCounts counts = scene.build_counts();
  EXPECT_EQ(counts.field, 1);
  EXPECT_EQ(counts.tf, 1);
  EXPECT_EQ(counts.gradients, 1);
  EXPECT_EQ(counts.preintegration, 1);  // one slab length for every view

  // Frame 2 is the image of the camera turned by 240 degrees, drawn on its own.
  FrameSettings turned = settings;
  turned.camera.azimuth_deg = 250.0;
  const RgbaImage alone = composite_over(draw_timed(scene, renderer, turned, 0).image, {0.f, 0.f, 0.f});
  const RgbaImage frame = read_png(dir / "f2.png");
  ASSERT_EQ(frame.width, 32);
  ASSERT_EQ(frame.height, 24);
  EXPECT_LE(compare_images(frame, alone).max_abs, 0.5 / 255.0 + 1e-6);
  EXPECT_GT(compare_images(read_png(dir / "f0.png"), frame).max_abs, 0.05);  // the view turned
}

}  // namespace
}  // namespace tfwb
