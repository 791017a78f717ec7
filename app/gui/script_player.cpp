#include "app/gui/script_player.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <nlohmann/json.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <cfloat>
#include <chrono>

#include "app/gui/panels.h"
#include "app/gui/view_camera.h"
#include "app/gui/workbench_actions.h"
#include "classify/analysis/histogram.h"
#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/text_parse.h"
#include "classify/reconstruction_filter.h"
#include "classify/render_mode.h"
#include "render/gl/gl_context.h"
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <span>
#include "widgets/preset_json.h"

namespace tfwb::app::gui {
namespace {

double number(const std::string& word) { return *parse_double(word); }

nlohmann::json rect_json(const PixelRect& r) { return {r.x0, r.y0, r.x1, r.y1}; }

nlohmann::json sample_json(const ProbeSample& s) {
  return {{"position_mm", {s.position_mm[0], s.position_mm[1], s.position_mm[2]}},
          {"value", s.value},
          {"s", s.s},
          {"g", s.g},
          {"t_mm", s.t_mm}};
}

nlohmann::json feature_json(const ProbeResult& r, const ProbeFeature& f) {
  if (!f.found()) return nullptr;
  nlohmann::json j = {{"s", f.s}, {"g", f.g}, {"index", f.index}, {"begin", f.begin}, {"end", f.end}};
  std::vector<double> g;
  for (std::size_t i = f.begin; i < f.end && i < r.samples.size(); ++i) g.push_back(r.samples[i].g);
  j["samples_g"] = g;
  return j;
}

// The render view's frame: what it drew, how (frames in steps and their UI frames) and the clipping.
nlohmann::json render_json(const RenderViewState& v) {
  nlohmann::json j = {{"renders", v.renders},
                 {"width", v.last_settings.width},
                 {"height", v.last_settings.height},
                 {"mode", mode_name(v.drawn_mode)},
                 {"table_pending", v.table_pending},
                 {"shading", v.last_settings.shading},
                 {"surface_scalar", v.last_settings.surface_scalar},
                 {"filter", filter_name(v.last_settings.filter)},
                 {"extra_lights", v.last_settings.local_shading.extra_lights.size()},
                 {"slices", v.info.slice_count},
                 {"slice_spacing_mm", v.info.slice_spacing_mm},
                 {"samples_per_slab", v.info.samples_per_slab},
                 {"slices_per_voxel", v.last_settings.slices_per_voxel},
                 {"full_quality", v.full_quality},
                 {"frame_ms", v.frame_ms},
                 {"interactive_load", v.interactive_load},
                 {"prepare_ms", v.prepare_ms},
                 {"upload_ms", v.upload_ms},
                 {"error", v.error}};
  std::vector<double> ms = v.latency.ui_frame_ms;
  std::sort(ms.begin(), ms.end());
  j["in_steps"] = {{"drawing", v.in_steps.has_value()},
                             {"step_budget_ms", v.step_budget_ms},
                             {"last_frame_ui_frames", v.last_frame_ui_frames},
                             {"last_upload_ui_frames", v.last_upload_ui_frames},
                             {"ui_frames_while_drawing", v.latency.ui_frames},
                             {"inputs_while_drawing", v.latency.inputs},
                             {"ui_frame_ms_median", ms.empty() ? 0.0 : ms[ms.size() / 2]},
                             {"ui_frame_ms_p95", ms.empty() ? 0.0 : ms[ms.size() * 95 / 100]},
                             {"ui_frame_ms_max", ms.empty() ? 0.0 : ms.back()},
                             {"ui_frames_over_100_ms", std::count_if(ms.begin(), ms.end(), [](double t) { return t > 100.0; })}};
  const ClipSettings& clip = v.last_settings.clip;  // as the last frame drew it
  j["clip"] = {{"crop", clip.crop},
                         {"crop_lo_mm", {clip.crop_lo.x, clip.crop_lo.y, clip.crop_lo.z}},
                         {"crop_hi_mm", {clip.crop_hi.x, clip.crop_hi.y, clip.crop_hi.z}},
                         {"plane", clip.plane},
                         {"plane_normal", {clip.plane_normal.x, clip.plane_normal.y, clip.plane_normal.z}},
                         {"plane_offset_mm", clip.plane_offset}};
  return j;
}

}  // namespace

std::string state_json(Workbench& wb) {
  const ImGuiIO& io = ImGui::GetIO();
  nlohmann::json j;
  j["frame"] = wb.frame;
  // Wall-clock seconds (steady clock; only differences mean anything): scripts run at a fixed
  // frame time, so ImGui's clock is not the wall's.
  j["time_s"] = std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  j["peak_rss_mib"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
  const Volume& volume = wb.analysis->volume();
  const Histogram1D& h = wb.analysis->histogram_1d({.bins = kDefaultHistogramBins, .window = wb.value_window()});
  j["volume"] = {{"spec", wb.options.volume},
                 {"dims", volume.dims()},
                 {"spacing_mm", {volume.spacing_mm()[0], volume.spacing_mm()[1], volume.spacing_mm()[2]}},
                 {"default_window", {volume.default_window().lo, volume.default_window().hi}},
                 {"histogram_1d", {{"window", {h.window.lo, h.window.hi}}, {"counts", h.counts}, {"total", h.total()}}},
                 {"recent", wb.open_volume.recent},
                 {"loading", wb.open_volume.running},
                 {"error", wb.open_volume.error}};
  j["display"] = {io.DisplaySize.x, io.DisplaySize.y};
  j["panels"] = {{"render_view", rect_json(wb.render_view_rect)},
                 {"editor_2d", rect_json(wb.editor_2d_rect)},
                 {"editor_1d", rect_json(wb.editor_1d_rect)}};
  nlohmann::json items = nlohmann::json::object();
  for (const auto& [name, rect] : wb.item_rects) items[name] = rect_json(rect);
  j["items"] = items;
  nlohmann::json layout = nlohmann::json::object();
  for (const auto& [name, rect] : wb.panel_rects) layout[name] = rect_json(rect);
  j["layout"] = layout;
  j["clipped_items"] = wb.clipped_items;
  j["title"] = window_title(wb);
  j["unsaved"] = has_unsaved_changes(wb);
  j["preset_path"] = wb.preset_path;
  j["restored"] = wb.restored;
  j["tool"] = tool_name(wb.tool);
  j["undo_steps"] = wb.editor.history().undo_steps();
  j["redo_steps"] = wb.editor.history().redo_steps();
  j["selection"] = wb.doc().selection;
  j["revision"] = wb.doc().revision;
  j["document"] = nlohmann::json::parse(preset_to_json(current_preset(wb)));
  j["render"] = render_json(wb.view);
  j["render_output"] = {{"busy", wb.render_output.busy()}, {"ui_frames", wb.render_output.ui_frames}};
  const RenderViewState& v = wb.view;
  const EdgeLabels labels = edge_labels(v.camera, wb.analysis->volume().metadata().space);
  j["camera"] = {{"azimuth_deg", v.camera.azimuth_deg},
                 {"elevation_deg", v.camera.elevation_deg},
                 {"zoom", v.camera.zoom},
                 {"pan_mm", {v.camera.pan_mm.x, v.camera.pan_mm.y}},
                 {"axis_view", v.camera.axis.has_value()},
                 {"edge_labels", {{"left", labels.left}, {"right", labels.right}, {"top", labels.top}, {"bottom", labels.bottom}}}};
  if (wb.probe) {
    const ProbeResult& r = wb.probe->result;
    nlohmann::json p = {{"view_px", {wb.probe->view_x, wb.probe->view_y}}, {"samples", r.samples.size()}};
    p["first_feature"] = r.first_feature ? sample_json(r.samples[*r.first_feature]) : nlohmann::json(nullptr);
    p["boundary"] = feature_json(r, r.boundary);
    p["material"] = feature_json(r, r.material);
    // With a y volume: y along the ray and at the first feature (the TF's second coordinate there).
    if (!wb.probe->y.empty()) {
      p["y"] = wb.probe->y;
      p["first_feature_y"] = r.first_feature ? nlohmann::json(wb.probe->y[*r.first_feature]) : nlohmann::json(nullptr);
    }
    j["probe"] = p;
  } else {
    j["probe"] = nullptr;
  }
  j["autosave"] = {{"enabled", wb.autosave.enabled()},
                   {"path", wb.autosave.autosave_path().string()},
                   {"saves", wb.autosave.saves()},
                   {"message", wb.autosave.message()}};
  j["status"] = wb.status;
  j["gallery"] = {{"shown", wb.gallery.documents.size()},
                  {"running", wb.gallery.running},
                  {"picked", wb.gallery.picked},
                  {"error", wb.gallery.error}};
  const auto range_json = [](const ViewRange& r) { return nlohmann::json::array({r.lo, r.hi}); };
  j["views"] = {{"editor_2d", {{"s", range_json(wb.view_2d.s)}, {"g", range_json(wb.view_2d.y)}}},
                {"editor_1d", {{"s", range_json(wb.view_1d.s)}, {"opacity", range_json(wb.view_1d.y)}}}};
  nlohmann::json axes = nlohmann::json::object();
  for (const auto& [axis, labels] : wb.axis_labels) {
    nlohmann::json list = nlohmann::json::array();
    for (const DrawnAxisLabel& l : labels) list.push_back({{"value", l.value}, {"text", l.text}, {"rect", rect_json(l.rect)}});
    axes[axis] = list;
  }
  j["axes"] = axes;
  j["overlay_opacity"] = wb.textures.overlay_strength;
  j["value_window"] = {wb.value_window().lo, wb.value_window().hi};
  j["g_max"] = wb.g_max();
  if (const std::optional<ValueWindow> y = wb.y_range())
    j["y_axis"] = {{"volume", wb.y_name}, {"range", {y->lo, y->hi}}};
  else
    j["y_axis"] = "gradient_magnitude";
  j["contour_spectrum"] = {{"shown", wb.show_contour_spectrum},
                           {"curves_made", wb.textures.spectrum_1d.has_value()},
                           {"computed", wb.analysis->compute_counts().contour_spectrum}};
  return j.dump(2) + "\n";
}

void write_screenshot(Workbench& wb, const std::string& path) {
  int width = 0, height = 0;
  wb.window->framebuffer_size(width, height);
  const RgbaImage pixels = read_window_pixels(*wb.window, width, height);
  // Opaque 8-bit RGB (what the window shows), compressed hard: screenshots go into docs.
  cv::Mat bgr(height, width, CV_8UC3);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const float* p = pixels.pixel(x, y);
      auto* q = bgr.ptr<unsigned char>(y) + 3 * x;
      for (int c = 0; c < 3; ++c) q[2 - c] = static_cast<unsigned char>(std::lround(255.f * p[c]));
    }
  std::vector<unsigned char> png;
  if (!cv::imencode(".png", bgr, png, {cv::IMWRITE_PNG_COMPRESSION, 9}))
    throw Error(path, "", "cannot encode the screenshot as PNG");
  write_file_atomic(path, std::span<const std::byte>(reinterpret_cast<const std::byte*>(png.data()), png.size()));
}

namespace {

// The script's `set KEY VALUE` (the parser checked KEY and VALUE's form): the view's own settings,
// else the document's render settings as one edit.
void set_setting(Workbench& wb, const std::string& key, const std::string& value) {
  if (key == "contour_spectrum") {
    wb.show_contour_spectrum = value == "on";
    return;
  }
  if (key == "overlay_opacity") {
    wb.textures.overlay_strength = static_cast<float>(number(value));
    return;
  }
  if (key == "step_budget_ms") {
    wb.view.step_budget_ms = number(value);
    return;
  }
  change_render_settings(wb, [&](RenderSettings& r) {
    if (key == "mode") {
      if (const auto mode = parse_mode(value)) r.mode = *mode;
    } else if (key == "shading") {
      r.shading = value == "on";
    } else if (key == "surface_scalar") {
      r.surface_scalar = value == "on";
    } else if (key == "lighting") {
      r.lighting = value == "shadows" ? Lighting::Shadows : value == "translucent" ? Lighting::Translucent : Lighting::None;
    } else if (key == "slices_per_voxel") {
      r.slices_per_voxel = number(value);
    } else if (key == "blur_angle_deg") {
      r.blur_angle_deg = number(value);
    } else if (key == "phase_g") {
      r.phase_g = number(value);
    } else if (key == "iso_value") {
      r.iso_value = number(value);
    } else if (key == "filter") {
      if (const auto filter = parse_filter(value)) r.filter = *filter;
    } else if (key == "extra_lights") {
      if (const auto lights = parse_script_lights(value)) r.extra_lights = *lights;
    }
  });
}

}  // namespace

void ScriptPlayer::run(Workbench& wb, const ScriptAction& a) {
  const auto fail = [&](const std::string& message) -> void {
    throw Error(script_.source, line_position(a.line), a.name() + ": " + message);
  };
  const std::vector<std::string>& w = a.words;
  const std::string& name = a.name();
  try {
    if (name == "create_widget") {
      const Vec2 at{w.size() > 2 ? number(w[2]) : 0.5, w.size() > 3 ? number(w[3]) : 0.5};
      if (create_widget(wb, w[1], at) == 0) fail(wb.status);
    } else if (name == "select") {
      Select select;
      if (w[1] != "none")
        for (std::size_t i = 1; i < w.size(); ++i) select.ids.push_back(static_cast<WidgetId>(*parse_int64(w[i])));
      if (!apply_edit(wb, select)) fail(wb.status);
    } else if (name == "delete") {
      if (wb.doc().selection.empty()) fail("nothing is selected");
      delete_selection(wb);
    } else if (name == "tool") {
      if (const auto tool = tool_named(w[1])) wb.tool = *tool;
    } else if (name == "probe") {
      const double x = number(w[1]), y = number(w[2]);
      const PixelRect& r = wb.render_view_rect;
      if (!r.contains(static_cast<float>(x), static_cast<float>(y)))
        fail("(" + w[1] + ", " + w[2] + ") is not inside the render view (" + std::to_string(r.x0) + ", " +
             std::to_string(r.y0) + ") .. (" + std::to_string(r.x1) + ", " + std::to_string(r.y1) + ")");
      if (!probe_view_pixel(wb, x - r.x0, y - r.y0)) fail(wb.status);
    } else if (name == "classify_here") {
      const std::string choice = w.size() > 1 ? w[1] : "first";
      const FeatureChoice c = choice == "boundary" ? FeatureChoice::Boundary
                              : choice == "material" ? FeatureChoice::Material
                                                     : FeatureChoice::First;
      if (!classify_here(wb, c)) fail(wb.status);
    } else if (name == "suggest") {
      std::optional<int> k;
      if (w.size() > 1) k = static_cast<int>(*parse_int64(w[1]));
      if (!apply_suggestion(wb, k)) fail(wb.status);
    } else if (name == "color_map" || name == "widget_color_map") {
      std::string map = w[1];
      for (std::size_t i = 2; i < w.size(); ++i) map += " " + w[i];
      if (!(name == "color_map" ? apply_color_map(wb, map) : apply_widget_color_map(wb, map))) fail(wb.status);
    } else if (name == "save_preset") {
      save_preset_file(wb, w[1]);
    } else if (name == "load_preset") {
      load_preset_file(wb, w[1]);
    } else if (name == "import_paraview") {
      import_paraview_file(wb, w[1]);
    } else if (name == "export_paraview") {
      export_paraview_folder(wb, w[1]);
    } else if (name == "open_volume" || name == "drop") {
      if (name == "open_volume") start_open_volume(wb, w[1]);
      else open_dropped_paths(wb, std::vector<std::string>(w.begin() + 1, w.end()));
      if (const std::string error = wait_open_volume(wb); !error.empty()) fail(error);
    } else if (name == "gallery_generate") {
      if (w.size() > 1) wb.gallery.count = static_cast<int>(*parse_int64(w[1]));
      if (w.size() > 2) wb.gallery.clusters = static_cast<int>(*parse_int64(w[2]));
      start_gallery(wb, /*wait=*/true);
      if (!wb.gallery.error.empty()) fail(wb.gallery.error);
    } else if (name == "gallery_pick") {
      if (!gallery_pick(wb, static_cast<std::size_t>(*parse_int64(w[1])))) fail(wb.status);
    } else if (name == "undo") {
      if (!undo(wb)) fail("nothing to undo");
    } else if (name == "redo") {
      if (!redo(wb)) fail("nothing to redo");
    } else if (name == "set") {
      set_setting(wb, w[1], w[2]);
      if (wb.status_is_error) fail(wb.status);
    } else if (name == "view" && w.size() == 2) {
      if (!set_anatomical_view(wb.view.camera, w[1], wb.analysis->volume().metadata()))
        fail("view " + w[1] + " needs a volume with an anatomical orientation (LPS or RAS space); " +
             wb.analysis->volume().source() + " has no orientation");
    } else if (name == "view") {
      wb.view.camera.axis.reset();
      wb.view.camera.azimuth_deg = number(w[1]);
      wb.view.camera.elevation_deg = number(w[2]);
      if (w.size() > 3) {
        if (!(number(w[3]) > 0.0)) fail("the zoom must be positive");
        wb.view.camera.zoom = number(w[3]);
      }
    } else if (name == "crop" || name == "clip_plane") {
      run_clip_action(wb, name, w[1]);
    } else if (name == "reset_view") {
      reset_view(wb);
    } else if (name == "save_render" || name == "turntable" || name == "start_save_render" || name == "start_turntable") {
      const bool turntable = name == "turntable" || name == "start_turntable";
      const bool sized = w.size() > (turntable ? 3u : 2u);
      const std::array<int, 2> size = sized ? *parse_script_size(w.back()) : std::array<int, 2>{0, 0};
      if (name == "save_render") save_render_image(wb, w[1], size[0], size[1]);
      else if (name == "turntable") run_turntable(wb, w[2], static_cast<int>(*parse_int64(w[1])), size[0], size[1]);
      else if (name == "start_save_render") start_render_image(wb, w[1], size[0], size[1]);
      else start_turntable(wb, w[2], static_cast<int>(*parse_int64(w[1])), size[0], size[1]);
    } else if (name == "zoom_2d") {
      wb.view_2d = {{number(w[1]), number(w[2])}, {number(w[3]), number(w[4])}};
    } else if (name == "zoom_1d") {
      wb.view_1d = {{number(w[1]), number(w[2])}, {}};
    } else if (name == "zoom_reset") {
      wb.view_2d = wb.view_1d = DomainView{};
    } else if (name == "screenshot") {
      request_screenshot(w[1]);
    } else if (name == "dump_state") {
      write_file_atomic(w[1], state_json(wb));
    } else if (name == "quit") {
      wb.quit = true;
    }
  } catch (const Error& e) {
    if (e.file() == script_.source) throw;
    fail(e.what());
  }
}

void ScriptPlayer::begin_frame(Workbench& wb) {
  if (done()) return;
  const ScriptFrame& f = script_.frames[next_++];
  wb.status_is_error = false;
  reads_render_ = std::any_of(f.actions.begin(), f.actions.end(), [](const ScriptAction& a) {
    return a.name() == "screenshot" || a.name() == "dump_state" || a.name() == "probe" || a.name() == "quit";
  });
  // A volume opened through the dialog or a drop is in place before what reads the render.
  if (reads_render_ && wb.open_volume.running) wait_open_volume(wb);
  // The last frame was drawn while a table or preclass's voxels were built, or is being drawn in
  // steps: draw it to its end (with the table or the voxels) first.
  if (reads_render_ && (wb.view.table_pending || wb.view.in_steps))
    update_render(wb, /*wait=*/true);
  const bool input = std::any_of(std::begin(f.buttons), std::end(f.buttons), [](bool b) { return b; }) || !f.keys.empty();
  if (input && wb.view.in_steps) ++wb.view.latency.inputs;
  if (f.resize) glfwSetWindowSize(wb.window->window(), (*f.resize)[0], (*f.resize)[1]);
  for (const ScriptAction& a : f.actions) run(wb, a);

  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);
  if (f.pointer) {
    const ScriptPoint& p = *f.pointer;
    const PixelRect* editor = p.space == ScriptPoint::Space::Editor2D   ? &wb.editor_2d_rect
                              : p.space == ScriptPoint::Space::Editor1D ? &wb.editor_1d_rect
                                                                         : nullptr;
    if (editor) {
      // Through the editor's view: a TF point outside it is outside the canvas.
      const DomainView& view = p.space == ScriptPoint::Space::Editor2D ? wb.view_2d : wb.view_1d;
      const auto at = CanvasMap{{editor->x0, editor->y0, editor->x1, editor->y1}, view}.to_pixel({p.x, p.y});
      io.MousePos = ImVec2(static_cast<float>(at[0]), static_cast<float>(at[1]));
    } else if (p.space == ScriptPoint::Space::Item) {
      const auto item = wb.item_rects.find(p.item);
      if (item != wb.item_rects.end()) {
        const PixelRect& r = item->second;
        io.MousePos = ImVec2(0.5f * (r.x0 + r.x1) + static_cast<float>(p.x), 0.5f * (r.y0 + r.y1) + static_cast<float>(p.y));
      } else if (p == last_point_) {
        io.MousePos = last_mouse_;  // held where move_to left it, though the item is gone (a tab changed)
      } else {
        std::string drawn;
        for (const auto& [name, rect] : wb.item_rects) drawn += (drawn.empty() ? "" : ", ") + name;
        throw Error(script_.source, line_position(f.line),
                    "move_to: no item '" + p.item + "' was drawn in the frame before (drawn: " +
                        (drawn.empty() ? "none" : drawn) + "; the render settings' items show while their tab is open)");
      }
    } else {
      io.MousePos = ImVec2(static_cast<float>(p.x), static_cast<float>(p.y));
    }
    last_point_ = p;
    last_mouse_ = io.MousePos;
  }
  std::fill(std::begin(io.MouseDown), std::end(io.MouseDown), false);
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = f.buttons[b];
  io.MouseWheel = f.wheel;
  io.MouseWheelH = 0.f;
  std::fill(std::begin(io.KeysDown), std::end(io.KeysDown), false);
  for (const int key : f.keys)
    if (key >= 0 && key < static_cast<int>(std::size(io.KeysDown))) io.KeysDown[key] = true;
  io.KeyCtrl = f.ctrl;
  io.KeyShift = f.shift;
  io.KeyAlt = f.alt;
  io.KeySuper = false;
  if (!f.text.empty()) io.AddInputCharactersUTF8(f.text.c_str());
  io.DeltaTime = 1.f / 60.f;  // the same timing on every run (double clicks, key repeat)
}

void ScriptPlayer::end_frame(Workbench& wb) {
  for (const std::string& path : screenshots_) {
    try {
      write_screenshot(wb, path);
    } catch (const Error& e) {
      throw Error(script_.source, "", std::string("screenshot: ") + e.what());
    }
  }
  screenshots_.clear();
}

}  // namespace tfwb::app::gui
