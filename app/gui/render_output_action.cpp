// File > Save render view image... and File > Turntable...: the render view drawn at a chosen size
// and at full quality with the view's camera and the document's render settings, through the
// view's renderer and scene (nothing is built twice), written as PNG or as a turntable
// (scene/turntable.h). From the dialogs each frame is drawn in steps across UI frames
// (draw_output_step), so the window answers input meanwhile; scripts draw them to their end.
#include <algorithm>
#include <exception>
#include <optional>
#include <string>
#include <utility>

#include "app/gui/panels.h"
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

// One step of an output frame through the view's renderer (to its end with `wait`); the image
// once drawn. Errors name `file`.
std::optional<RgbaImage> output_step(Workbench& wb, OutputFrame& frame, bool wait, const std::string& file) {
  if (!wb.view.renderer) throw Error(file, "", "the render view has no renderer");
  try {
    return draw_output_step(wb, frame, wait);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {  // settings the renderer cannot serve, GL failures
    throw Error(file, "", std::string("the render view cannot draw this frame: ") + e.what());
  }
}

void write_render_image(Workbench& wb, const std::string& path, const RgbaImage& image) {
  write_png(path, composite_over(image, background(wb)));
  set_status(wb, "saved the render view: " + path + " (" + std::to_string(image.width) + "x" +
                     std::to_string(image.height) + ")");
}

}  // namespace

void save_render_image(Workbench& wb, const std::filesystem::path& path, int width, int height) {
  check_output_paths({{"save_render", path}});
  OutputFrame frame{output_settings(wb, width, height)};
  write_render_image(wb, path.string(), *output_step(wb, frame, /*wait=*/true, path.string()));
}

void start_render_image(Workbench& wb, const std::filesystem::path& path, int width, int height) {
  check_output_paths({{"save_render", path}});
  RenderOutputState& out = wb.render_output;
  out.running.reset();
  out.saving = path.string();
  out.frame = OutputFrame{output_settings(wb, width, height)};
  out.ui_frames = 0;
  set_status(wb, "drawing the render view image: " + out.saving);
}

void start_turntable(Workbench& wb, const std::string& path, int frames, int width, int height) {
  wb.render_output.saving.clear();
  wb.render_output.frame.reset();
  wb.render_output.running.reset();  // a turntable still running is abandoned: its files go
  wb.render_output.running = std::make_unique<Turntable>(
      output_settings(wb, width, height), parse_turntable_output(path, "", "turntable"),
      TurntableOptions{.frames = frames, .background = background(wb), .option = "turntable"});
  wb.render_output.ui_frames = 0;
  set_status(wb, "turntable: frame 0 of " + std::to_string(frames));
}

void cancel_render_output(Workbench& wb) {
  RenderOutputState& out = wb.render_output;
  out.running.reset();  // nothing of a turntable is written
  out.saving.clear();
  out.frame.reset();
}

void step_render_output(Workbench& wb, bool wait) {
  RenderOutputState& out = wb.render_output;
  if (out.busy()) ++out.ui_frames;
  // A frame drawn is written in the next UI frame (its PNG or video frame takes tens of ms).
  const auto drawn = [&](const std::string& file) -> bool {
    if (!out.frame->image) out.frame->image = output_step(wb, *out.frame, wait, file);
    return out.frame->image && (wait || std::exchange(out.frame->write_next, true));
  };
  if (!out.saving.empty()) {
    try {
      if (!drawn(out.saving)) return;
      const RgbaImage image = std::move(*out.frame->image);
      const std::string path = std::exchange(out.saving, {});
      out.frame.reset();
      write_render_image(wb, path, image);
    } catch (const Error& e) {
      cancel_render_output(wb);
      set_status(wb, std::string("save render view image: ") + e.what(), true);
      throw;
    }
    return;
  }
  std::unique_ptr<Turntable>& t = out.running;
  if (!t) return;
  try {
    if (!out.frame) out.frame = OutputFrame{t->next_settings()};
    if (!drawn(t->output().path)) return;
    const RgbaImage image = std::move(*out.frame->image);
    out.frame.reset();
    t->add_frame(image);
  } catch (const Error& e) {
    cancel_render_output(wb);  // its temporaries go with it: no partial turntable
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
  while (wb.render_output.running) step_render_output(wb, /*wait=*/true);
}

}  // namespace tfwb::app::gui
