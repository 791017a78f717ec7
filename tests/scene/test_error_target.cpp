// Choosing mode and slice rate for an error target (scene/error_target.h): the chosen frame's
// error against the CPU reference is within the target, the rate is the lowest of the ladder
// whose estimate meets it, and impossible or malformed targets are clear errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "classify/error.h"
#include "classify/io/synthetic_volumes.h"
#include "render/gl/gl_context.h"
#include "render/reference/reference_integrator.h"
#include "scene/document_scene.h"
#include "scene/error_target.h"
#include "scene/timed_frame.h"
#include "support/refusal.h"
#include "support/test_support.h"
#include "widgets/edit_action.h"

namespace tfwb {
namespace {

// A 1D TF with a soft shell and a denser core on the Marschner-Lobb signal: features at several
// scales, so that the error falls with the rate over the whole ladder.
TfDocument shell_document() {
  TfDocument doc;
  doc.channels.opacity = {{0.35, {0.0, 0.0, 0.0}}, {0.5, {0.15, 0.15, 0.15}}, {0.65, {0.0, 0.0, 0.0}},
                          {0.8, {0.0, 0.0, 0.0}}, {0.95, {0.6, 0.6, 0.6}}};
  doc.channels.color = {{0.0, {0.2, 0.4, 1.0}}, {1.0, {1.0, 0.6, 0.1}}};
  return doc;
}

FrameSettings view() {
  FrameSettings s;
  s.width = 64;
  s.height = 56;
  s.camera.azimuth_deg = 30.0;
  s.camera.elevation_deg = 20.0;
  return s;
}

class ErrorTargetTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { context_ = create_osmesa_context(); }
  static void TearDownTestSuite() { context_.reset(); }
  static inline std::unique_ptr<GlContext> context_;

  VolumeAnalysis analysis{make_synthetic("synthetic:marschner-lobb:32")};
  DocumentScene scene{analysis};
  void SetUp() override { scene.set_document(shell_document()); }

  // The chosen frame's RMSE against the reference.
  double true_error(const ErrorTargetChoice& choice) {
    SliceRenderer renderer(*context_);
    const RgbaImage image = draw_timed(scene, renderer, choice.settings, 0).image;
    const RgbaImage reference = render_reference(scene.prepare(choice.settings), choice.settings, {.step_voxels = 1.0 / 16});
    return compare_images(image, reference).rmse;
  }
};

TEST_F(ErrorTargetTest, TheChosenFrameMeetsTheTargetAtTheLowestRateWhoseEstimateDoes) {
  for (const double target : {2e-2, 4e-3, 1e-3}) {
    SCOPED_TRACE("target " + std::to_string(target));
    SliceRenderer renderer(*context_);
    const ErrorTargetChoice choice = choose_for_error(scene, renderer, view(), {.max_rmse = target, .frames = 1});
    EXPECT_LE(choice.chosen.estimated_rmse, target);
    EXPECT_EQ(choice.settings.slices_per_voxel, choice.chosen.slices_per_voxel);
    EXPECT_EQ(choice.settings.mode, choice.chosen.mode);
    const double error = true_error(choice);
    std::printf("  target %.0e: %s at %.3g samples/voxel, estimate %.2e, true RMSE %.2e\n", target,
                mode_name(choice.chosen.mode), choice.chosen.slices_per_voxel, choice.chosen.estimated_rmse, error);
    EXPECT_LE(error, target) << "the estimate let an error above the target through";
    EXPECT_GT(error, 0.05 * target) << "the estimate is far too cautious";
    // Per mode, every rate below the one that met the target had an estimate above it, and
    // the faster of the modes' choices won.
    for (const ErrorTargetRun& run : choice.runs) {
      if (run.frame_ms == 0.0) {
        EXPECT_GT(run.estimated_rmse, target) << mode_name(run.mode) << " " << run.slices_per_voxel;
      } else {
        EXPECT_LE(choice.chosen.frame_ms, run.frame_ms);
      }
    }
  }
}

TEST_F(ErrorTargetTest, OneCandidateModeIsKeptAndTighterTargetsNeedHigherRates) {
  SliceRenderer renderer(*context_);
  const ErrorTargetChoice loose = choose_for_error(scene, renderer, view(), {.max_rmse = 1e-2, .modes = {RenderMode::Preint}, .frames = 1});
  const ErrorTargetChoice tight = choose_for_error(scene, renderer, view(), {.max_rmse = 1e-3, .modes = {RenderMode::Preint}, .frames = 1});
  EXPECT_EQ(loose.chosen.mode, RenderMode::Preint);
  EXPECT_EQ(tight.chosen.mode, RenderMode::Preint);
  EXPECT_LT(loose.chosen.slices_per_voxel, tight.chosen.slices_per_voxel);
  EXPECT_LE(true_error(tight), 1e-3);
}

TEST_F(ErrorTargetTest, MalformedAndUnreachableTargetsAreErrors) {
  SliceRenderer renderer(*context_);
  EXPECT_THROW(choose_for_error(scene, renderer, view(), {.max_rmse = 0.0}), Error);
  EXPECT_THROW(choose_for_error(scene, renderer, view(), {.max_rmse = 1e-3, .modes = {RenderMode::Mip}}), Error);
  try {
    choose_for_error(scene, renderer, view(), {.max_rmse = 1e-9, .modes = {RenderMode::Post}, .max_rate = 2.0});
    ADD_FAILURE() << "1e-9 is out of reach below 1 slice per voxel";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("--max-error"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("best estimate"), std::string::npos) << e.what();
  }
}

TEST(ErrorTargetCli, RendersTheChoiceAndRefusesAFixedRate) {
  test::TempDir dir;
  const auto render = [&](const std::string& out, const std::string& options) {
    return test::tfwb_exe() + " render synthetic:marschner-lobb:32 --tf ramp --size 48x40 -o " + (dir / out).string() +
           " " + options + " 2>&1";
  };
  const auto r = test::run_command(render("a.png", "--max-error 5e-3 --error-vs-reference --frames 1"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("chose "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("error vs reference"), std::string::npos) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "a.png"));
  // Refusals write nothing.
  test::expect_refused(render("b.png", "--max-error 5e-3 --slices-per-voxel 2"), "--max-error", dir / "b.png");
  test::expect_refused(render("b.png", "--max-error 5e-3 --mode mip"), "post and preint", dir / "b.png");
  test::expect_refused(render("b.png", "--max-error -1"), "--max-error expects a positive RMSE", dir / "b.png");
  test::expect_refused(render("b.png", "--max-error 1e-12 --mode post"), "best estimate", dir / "b.png");
}

}  // namespace
}  // namespace tfwb
