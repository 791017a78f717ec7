// File > Save render view image... and File > Turntable...: the render view drawn at a chosen size
// and at full quality with the view's camera and the document's render settings, through the
// view's renderer and scene (nothing is built twice), written as PNG or as a turntable
// (scene/turntable.h) a frame per workbench frame.
#include <algorithm>
#include <exception>
#include <string>

#include "app/gui/view_camera.h"
#include "app/gui/workbench_actions.h"
#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "render/image/image_io.h"

namespace tfwb::app::gui {
namespace {

// What the view draws at full quality, at width x height (0: the view's size).
FrameSettings output_settings(const Workbench& wb, int width, int height) {
  FrameSettings s = frame_settings_for(wb.doc().render);
  s.camera = oriented_camera(wb.view.camera, wb.analysis->volume().metadata());
  s.width = width > 0 ? width : std::max(8, static_cast<int>(wb.render_view_rect.width()));
  s.height = height > 0 ? height : std::max(8, static_cast<int>(wb.render_view_rect.height()));
  return s;
}

Rgbf background(const Workbench& wb) {
  const auto& bg = wb.doc().render.background;
  return {static_cast<float>(bg[0]), static_cast<float>(bg[1]), static_cast<float>(bg[2])};
}

// One frame with the view's renderer, the pre-integration table waited for; the view keeps
// showing its own last frame (a copy), and begins again one it was drawing in steps.
RgbaImage draw_full_quality(Workbench& wb, const FrameSettings& settings, const std::string& file) {
  if (!wb.view.renderer) throw Error(file, "", "the render view has no renderer");
  try {
    wb.scene->set_document(wb.doc());
    wb.scene->prepare(settings);
    wb.scene->wait_for_tables();
    wb.scene->prepare(settings);
    wb.scene->upload(*wb.view.renderer, settings);
    wb.view.renderer->draw(settings);
    return wb.view.renderer->read();
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {  // settings the renderer cannot serve, GL failures
    throw Error(file, "", std::string("the render view cannot draw this frame: ") + e.what());
  }
}

}  // namespace

void save_render_image(Workbench& wb, const std::filesystem::path& path, int width, int height) {
  check_output_paths({{"save_render", path}});
  const FrameSettings settings = output_settings(wb, width, height);
  write_png(path, composite_over(draw_full_quality(wb, settings, path.string()), background(wb)));
  set_status(wb, "saved the render view: " + path.string() + " (" + std::to_string(settings.width) + "x" +
                     std::to_string(settings.height) + ")");
}

void start_turntable(Workbench& wb, const std::string& path, int frames, int width, int height) {
  wb.render_output.running.reset();  // a turntable still running is abandoned: its files go
  wb.render_output.running = std::make_unique<Turntable>(
      output_settings(wb, width, height), parse_turntable_output(path, "", "turntable"),
      TurntableOptions{.frames = frames, .background = background(wb), .option = "turntable"});
  set_status(wb, "turntable: frame 0 of " + std::to_string(frames));
}

void step_turntable(Workbench& wb) {
  std::unique_ptr<Turntable>& t = wb.render_output.running;
  if (!t) return;
  try {
    t->add_frame(draw_full_quality(wb, t->next_settings(), t->output().path));
  } catch (const Error& e) {
    t.reset();  // its temporaries go with it: no partial turntable
    set_status(wb, std::string("turntable: ") + e.what(), true);
    throw;
  }
  if (!t->done()) {
    set_status(wb, "turntable: frame " + std::to_string(t->frames_done()) + " of " + std::to_string(t->frame_count()));
    return;
  }
  set_status(wb, "wrote the turntable " + t->summary());
  t.reset();
}

void run_turntable(Workbench& wb, const std::string& path, int frames, int width, int height) {
  start_turntable(wb, path, frames, width, height);
  while (wb.render_output.running) step_turntable(wb);
}

}  // namespace tfwb::app::gui
