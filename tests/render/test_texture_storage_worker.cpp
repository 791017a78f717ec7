// Volume textures made on the storage worker (render/gl/texture_storage_worker.h), in a hidden
// context that shares the window's objects on a thread of its own, as the workbench makes them:
// the uploads' steps wait for the texture without sending a slab, then fill it, and the frames
// drawn from it are bit for bit those of textures made on the drawing thread; steps dropped
// while a texture is being made leave nothing behind. A window needs a display: without one the
// test runs itself again under an X server of its own (tests/support/with_xvfb.sh).
#include <gtest/gtest.h>

#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <string>

#include "classify/io/synthetic_volumes.h"
#include "render/gl/gl_context.h"
#include "render/gl/leak_check_support.h"
#include "render/gl/texture_storage_worker.h"
#include "render/slicer/slice_renderer.h"
#include "support/gui_script.h"
#include "support/render_test_scenes.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

bool have_display() { return std::getenv("DISPLAY") != nullptr; }

std::string own_executable() {
  char path[PATH_MAX] = {};
  const ssize_t n = readlink("/proc/self/exe", path, sizeof path - 1);
  return n > 0 ? std::string(path, static_cast<std::size_t>(n)) : std::string();
}

// Runs this test again under Xvfb; false when there is no Xvfb to run it under.
bool rerun_under_xvfb(const std::string& test) {
  if (!test::have_xvfb()) return false;
  const test::CommandResult r =
      test::run_command(test::under_xvfb() + " " + test::quoted(own_executable()) + " --gtest_filter=" + test + " 2>&1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("[  PASSED  ] 1 test"), std::string::npos) << r.output;
  return true;
}

FrameSettings shaded_frame() {
  FrameSettings s = test::oblique_square(48);
  s.shading = true;
  s.slices_per_voxel = 2.0;
  return s;
}

}  // namespace

TEST(TextureStorageWorker, TexturesMadeOnTheWorkerDrawAsThoseMadeOnTheDrawingThread) {
  if (!have_display()) {
    if (!rerun_under_xvfb("TextureStorageWorker.TexturesMadeOnTheWorkerDrawAsThoseMadeOnTheDrawingThread"))
      GTEST_SKIP() << "no display and no Xvfb";
    return;
  }
  WindowOptions options;
  options.visible = false;
  options.width = options.height = 64;
  const auto window = create_glfw_window(options);
  keep_gl_drivers_loaded_for_leak_checks();  // as the workbench does: LeakSanitizer sees the driver's allocations
  TextureStorageWorker worker(window->create_shared_context());
  window->make_current();

  const Volume volume = make_synthetic("synthetic:sphere:40");
  const ScalarField field = ScalarField::view_of(volume, volume.default_window());
  const FrameSettings settings = shaded_frame();
  const auto draw = [&](SliceRenderer& renderer, int& waits) {
    renderer.set_transfer_function(test::boundary_tf_2d(64, 32, 0.5f));
    waits = 0;
    for (UploadSteps s = renderer.volume_upload(field, 40 * 40 * 4 * 8); !s.resume();) ++waits;
    for (UploadSteps s = renderer.gradient_upload(volume, 0.05, 40 * 40 * 8 * 8); !s.resume();) ++waits;
    return renderer.render(settings).pixels;
  };
  int at_once_steps = 0, worker_steps = 0;
  SliceRenderer on_this_thread(*window);
  const std::vector<float> expected = draw(on_this_thread, at_once_steps);
  SliceRenderer on_the_worker(*window);
  on_the_worker.make_textures_on(&worker);
  EXPECT_EQ(draw(on_the_worker, worker_steps), expected);
  EXPECT_EQ(at_once_steps, 4 + 4);  // 5 slabs of 8 slices each: 4 steps before the last
  EXPECT_GE(worker_steps, at_once_steps);  // and the waits for the worker, if any

  // Steps dropped while their texture is made: it is deleted, and the renderer keeps its own.
  {
    UploadSteps dropped = on_the_worker.volume_upload(field);
    dropped.resume();
  }
  EXPECT_EQ(on_the_worker.render(settings).pixels, expected);
}

}  // namespace tfwb
