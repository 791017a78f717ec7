// The render view's frames (app/gui/panels.h update_render): which frame to draw for the view
// now, and drawing it so that the window keeps answering input. A frame whose kind was last
// drawn within the step budget is drawn at once; others are drawn in steps
// (SliceRenderer::begin_frame / draw_step), about step_budget_ms of slices per UI frame, while
// the view goes on showing the last frame drawn to its end (RenderViewState::shown). Before a
// slow full-quality frame its reduced frame (render/slicer/interactive_settings.h) is drawn
// first, also in steps, so that a change shows at once. A change drops a full frame in steps and
// begins again; a drag's reduced frame is drawn to its end and the next one then takes the
// latest camera and TF. A script's screenshot or state (wait) draws the frame to its end first.
#include <algorithm>
#include <chrono>
#include <climits>
#include <cmath>

#include "app/gui/panels.h"
#include "app/gui/view_camera.h"
#include "app/gui/workbench_actions.h"
#include "render/gl/gl_context.h"
#include "render/slicer/interactive_settings.h"

namespace tfwb::app::gui {
namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) { return std::chrono::duration<double, std::milli>(Clock::now() - start).count(); }

// The frame settings of the view now: full quality, or the reduced ones while interacting.
FrameSettings view_settings(const Workbench& wb, int width, int height, bool interactive) {
  FrameSettings s = frame_settings_for(wb.doc().render);
  s.camera = oriented_camera(wb.view.camera, wb.analysis->volume().metadata());
  s.width = width;
  s.height = height;
  s.clip = wb.view.clip;
  return interactive ? interactive_settings(s, wb.view.interactive_load) : s;
}

// A reduced frame should take at most this share of the step budget: drawn at once, a drag
// then shows a new frame every UI frame.
constexpr double kInteractiveFrameShare = 0.8;

// The renderer's frame, drawn to its end, becomes the one the view shows.
void show_frame(Workbench& wb, const FrameInfo& info, bool reduced, double ms, int ui_frames) {
  RenderViewState& view = wb.view;
  const RenderTarget& drawn = view.renderer->target();
  if (!view.shown || view.shown->width() != drawn.width() || view.shown->height() != drawn.height())
    view.shown.emplace(*wb.window, drawn.width(), drawn.height());
  view.shown->copy_color_from(drawn);
  view.info = info;
  view.frame_ms = ms;
  (reduced ? view.reduced_frame_ms : view.full_frame_ms) = ms;
  if (reduced)
    view.interactive_load = next_interactive_load(view.interactive_load, ms, kInteractiveFrameShare * view.step_budget_ms);
  view.full_quality = !reduced;
  view.last_frame_ui_frames = ui_frames;
  view.has_image = true;
  ++view.renders;
}

// Slabs of at most this many bytes of texels per upload step: a 256 x 256 slice of gradients
// (8 bytes a texel) is 512 KiB, made in about 1.5 ms here.
constexpr std::size_t kViewUploadSlabBytes = std::size_t{2} << 20;

// Begins the frame: the scene's textures go up first, slab by slab, then the frame is drawn at
// once when its kind was drawn within the budget last time (or a script waits for it), else in
// steps. `shows_its_reduced`: the view shows this frame's reduced frame already (a drag that just
// ended).
void begin_view_frame(Workbench& wb, const FrameSettings& settings, bool interactive, bool wait, bool shows_its_reduced) {
  RenderViewState& view = wb.view;
  FrameSettings drawn = settings;
  // While the table is built, preint is drawn as post at the same rate: the closest correct image.
  view.table_pending = wb.scene->preintegration_pending();
  if (view.table_pending) {
    drawn.mode = RenderMode::Post;
    wb.scene->prepare(drawn);
  }
  view.in_steps.reset();
  ++view.frames_begun;
  view.renderer->cancel_frame();
  wb.scene->begin_upload(*view.renderer, drawn, kViewUploadSlabBytes);
  view.drawn_mode = drawn.mode;
  FrameInSteps f;
  f.drawn = drawn;
  f.reduced = interactive;
  const double last_ms = interactive ? view.reduced_frame_ms : view.full_frame_ms;
  f.at_once = wait || (last_ms >= 0.0 && last_ms < view.step_budget_ms);
  // A slow full frame shows its reduced frame first, unless that is what the view shows already
  // (the drag that just ended drew it).
  const bool slow = view.full_frame_ms < 0.0 || view.full_frame_ms > 4.0 * view.step_budget_ms;
  if (!f.at_once && !interactive && slow && !shows_its_reduced) {
    f.drawn = interactive_settings(drawn, view.interactive_load);
    f.reduced = true;
    f.full_follows = drawn;
  }
  view.in_steps = std::move(f);
}

// The scene's upload steps for what is left of the budget (to their end with `wait`); returns
// whether they are done.
bool continue_upload(Workbench& wb, bool wait, Clock::time_point start) {
  RenderViewState& view = wb.view;
  const auto uploading = Clock::now();
  bool done = false;
  while (!(done = wb.scene->upload_step()) && (wait || ms_since(start) < view.step_budget_ms)) {
  }
  view.upload_ms += ms_since(uploading);
  return done;
}

// One step of the renderer's frame with `left` ms of the budget (to its end with `wait`); the
// frame's info once it is done, and the step's time. Slices near the box's corners are small and
// those through its middle large (one cost 3.7 times the last step's here, engine with shadows):
// a step aims at half of what is left of the budget, the next one in this UI frame at half the
// rest, and draws at most twice the slices of the one before, so that the estimate follows the
// growing cost. `ms_per_slice` and `step_slices` carry the estimate from step to step.
struct SliceStep {
  std::optional<FrameInfo> done;
  double ms = 0.0;
};
SliceStep draw_slices(SliceRenderer& renderer, double left, bool wait, double& ms_per_slice, int& step_slices) {
  const double fit = ms_per_slice > 0.0 ? std::floor(0.5 * left / ms_per_slice) : 1.0;
  const int slices = wait ? INT_MAX : static_cast<int>(std::clamp(fit, 1.0, 2.0 * step_slices));
  const auto step = Clock::now();
  SliceStep result{renderer.draw_step(slices)};
  renderer.finish();
  result.ms = ms_since(step);
  if (!result.done && !wait) {  // not done: all `slices` were drawn
    ms_per_slice = result.ms / slices;
    step_slices = slices;
  }
  return result;
}

// Uploads, then draws the frame in steps for about the step budget (to its end with `wait`).
void continue_view_frame(Workbench& wb, bool wait) {
  RenderViewState& view = wb.view;
  const auto start = Clock::now();
  while (view.in_steps) {
    FrameInSteps& f = *view.in_steps;
    if (f.uploading) {
      if (!continue_upload(wb, wait, start)) break;
      f.uploading = false;
      view.last_upload_ui_frames = f.ui_frames + 1;
    }
    if (f.at_once) {
      const auto drawing = Clock::now();
      const FrameInfo info = view.renderer->draw(f.drawn);
      view.renderer->finish();
      show_frame(wb, info, f.reduced, ms_since(drawing), f.ui_frames + 1);
      view.in_steps.reset();
      break;
    }
    if (!f.begun) {
      view.renderer->begin_frame(f.drawn);
      f.begun = true;
    }
    const double left = view.step_budget_ms - ms_since(start);
    if (!wait && left <= 0.0) break;
    const SliceStep step = draw_slices(*view.renderer, left, wait, f.ms_per_slice, f.step_slices);
    f.ms += step.ms;
    if (const std::optional<FrameInfo>& done = step.done) {
      const FrameInSteps ended = std::move(f);
      show_frame(wb, *done, ended.reduced, ended.ms, ended.ui_frames + 1);
      view.in_steps.reset();
      if (ended.full_follows) {  // its slices cost far more than the preview's: measured again
        FrameInSteps full;
        full.drawn = *ended.full_follows;
        full.uploading = false;
        view.in_steps = std::move(full);
      }
    }
    if (!wait && ms_since(start) >= view.step_budget_ms) break;
  }
  if (view.in_steps) ++view.in_steps->ui_frames;
}

}  // namespace

BusyFrameWatch::BusyFrameWatch(const Workbench& wb)
    : start_(Clock::now()),
      frames_begun_(wb.view.frames_begun),
      waits_(wb.view.waits),
      output_ui_frames_(wb.render_output.ui_frames) {}

void BusyFrameWatch::record(Workbench& wb) const {
  // Busy: a frame began (with the scene brought up to date for it) or is being drawn in steps.
  const RenderViewState& view = wb.view;
  const bool busy = view.in_steps || view.frames_begun != frames_begun_ || wb.render_output.ui_frames != output_ui_frames_;
  if (view.waits != waits_ || !busy) return;
  record_drawing_frame(wb.view.latency, Clock::now() - start_);
}

std::optional<RgbaImage> draw_output_step(Workbench& wb, OutputFrame& f, bool wait) {
  RenderViewState& view = wb.view;
  const auto start = Clock::now();
  wb.scene->set_document(wb.doc());
  wb.scene->prepare(f.settings);
  if (wait) {
    wb.scene->wait_for_tables();
    wb.scene->prepare(f.settings);
  }
  if (wb.scene->preintegration_pending()) return std::nullopt;
  // An edit, or another frame drawn with the renderer (a script's save_render) meanwhile: again.
  if ((f.uploading && wb.scene->generation() != f.scene_generation) || (f.begun && !view.renderer->frame_pending()))
    f = OutputFrame{f.settings};
  if (!f.uploading) {
    if (view.in_steps) {  // the view's frame in steps is dropped: it begins again afterwards
      view.in_steps.reset();
      view.last_scene_generation = ~std::uint64_t{0};
    }
    view.renderer->cancel_frame();
    wb.scene->begin_upload(*view.renderer, f.settings, kViewUploadSlabBytes);
    f.uploading = true;
    f.scene_generation = wb.scene->generation();
  }
  if (!continue_upload(wb, wait, start)) return std::nullopt;
  if (!f.begun) {
    view.renderer->begin_frame(f.settings);
    f.begun = true;
  }
  for (;;) {
    const double left = view.step_budget_ms - ms_since(start);
    if (!wait && left <= 0.0) return std::nullopt;
    if (draw_slices(*view.renderer, left, wait, f.ms_per_slice, f.step_slices).done) return view.renderer->read();
  }
}

void update_render(Workbench& wb, bool wait) {
  RenderViewState& view = wb.view;
  // An image or turntable is being drawn with the view's renderer: the view shows its last frame.
  if (wb.render_output.busy()) return;
  const int width = static_cast<int>(wb.render_view_rect.width()), height = static_cast<int>(wb.render_view_rect.height());
  if (width < 8 || height < 8 || !view.renderer) return;
  const bool interactive = view.interacting;
  const FrameSettings settings = view_settings(wb, width, height, interactive);
  if (wait) ++view.waits;
  try {
    wb.scene->set_document(wb.doc());
    const auto start = Clock::now();
    if (wait) {
      wb.scene->prepare(settings);
      wb.scene->wait_for_tables();
    }
    // Cheap when nothing changed; installs a table finished in the background (the scene's
    // generation changes, so the view redraws).
    wb.scene->prepare(settings);
    // Another frame drawn with the renderer (a turntable's) dropped the one in steps.
    if (view.in_steps && view.in_steps->begun && !view.renderer->frame_pending()) {
      view.in_steps.reset();
      view.has_image = false;
    }
    // Shown, or being drawn (the first frame of a volume has nothing to show yet).
    const bool current = (view.has_image || view.in_steps) && wb.scene->generation() == view.last_scene_generation &&
                         settings == view.last_settings;
    // A drag's reduced frame goes on to its end; anything else changed begins again.
    const bool keep = view.in_steps && view.in_steps->reduced && !view.in_steps->full_follows && interactive && !wait;
    // The textures of a volume go up to their end whatever changes meanwhile (the next frame
    // keeps the steps and asks for what its settings need).
    if (!current && !keep) {
      const bool shows_its_reduced = view.has_image && !view.full_quality && !view.in_steps &&
                                     wb.scene->generation() == view.last_scene_generation &&
                                     view.last_settings == interactive_settings(settings, view.last_settings_load);
      view.prepare_ms = ms_since(start);
      view.upload_ms = 0.0;
      view.last_settings = settings;
      view.last_settings_load = view.interactive_load;
      view.last_scene_generation = wb.scene->generation();
      begin_view_frame(wb, settings, interactive, wait, shows_its_reduced);
    }
    if (view.in_steps) continue_view_frame(wb, wait);
    view.error.clear();
  } catch (const std::exception& e) {  // settings the renderer cannot serve, GL failures
    view.error = e.what();
    view.in_steps.reset();
    wb.scene->cancel_upload();
    view.last_settings = settings;
    view.last_scene_generation = wb.scene->generation();
    view.has_image = false;
  }
}

}  // namespace tfwb::app::gui
