// The workbench's window and frame loop: GLFW + Dear ImGui, the panels in a layout computed from
// the window size each frame (so it survives a resize), the menu and status bars, the script
// player and the autosave.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>

#include "app/gui/fit_text.h"
#include "app/gui/panels.h"
#include "app/gui/script_player.h"
#include "app/gui/view_camera.h"
#include "app/gui/workbench_actions.h"
#include "classify/error.h"
#include "render/gl/gl_context.h"
#include "render/gl/gl_error.h"
#include "render/gl/leak_check_support.h"
#include "render/gl/texture_storage_worker.h"
#include "widgets/preset_json.h"

namespace tfwb::app::gui {
namespace {

struct Layout {
  PixelRect render_view, editor_2d, editor_1d, inspector, settings, status;
};

// Render view on the left; on the right the 2D editor over the 1D editor over the inspector and
// the settings/probe tabs. Proportions of the window, so any size works; the 1D editor at least
// kMin1dEditorPx high (its toolbar takes two rows in a narrow window), taken from the panels below
// it (they scroll), which keep at least half of their share.
constexpr float kMin1dEditorPx = 170.f;
Layout compute_layout(float width, float height, float menu_h) {
  const float status_h = std::round(ImGui::GetFrameHeight() + 4.f);
  const float top = menu_h, bottom = height - status_h;
  const float split = std::round(width * 0.45f);
  const float avail = bottom - top;
  const float y_1d = top + std::round(avail * 0.43f);
  const float y_panels = std::min(std::max(top + std::round(avail * 0.66f), y_1d + kMin1dEditorPx), bottom - std::round(avail * 0.17f));
  const float mid = std::round(split + (width - split) * 0.45f);
  Layout l;
  l.render_view = {0.f, top, split, bottom};
  l.editor_2d = {split, top, width, y_1d};
  l.editor_1d = {split, y_1d, width, y_panels};
  l.inspector = {split, y_panels, mid, bottom};
  l.settings = {mid, y_panels, width, bottom};
  l.status = {0.f, bottom, width, height};
  return l;
}

float draw_menu(Workbench& wb) {
  float height = 0.f;
  if (!ImGui::BeginMainMenuBar()) return height;
  height = ImGui::GetWindowSize().y;
  if (ImGui::BeginMenu("File")) {
    if (ImGui::MenuItem("Open volume...", "Ctrl+Shift+O")) open_volume_dialog(wb);
    if (!wb.open_volume.recent.empty() && ImGui::BeginMenu("Recent volumes")) {
      for (const std::string& v : std::vector<std::string>(wb.open_volume.recent))
        if (ImGui::MenuItem((v + "##volume").c_str())) start_open_volume(wb, v);
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Open preset...", "Ctrl+O")) open_preset_dialog(wb, PresetDialogState::Kind::Open);
    if (ImGui::MenuItem("Save preset", "Ctrl+S", false, !wb.preset_path.empty())) {
      try {
        save_preset_file(wb, wb.preset_path);
      } catch (const std::exception& e) {
        set_status(wb, e.what(), true);
      }
    }
    if (ImGui::MenuItem("Save preset as...", "Ctrl+Shift+S")) open_preset_dialog(wb, PresetDialogState::Kind::Save);
    if (ImGui::MenuItem("Import ParaView preset...", "Ctrl+I")) open_preset_dialog(wb, PresetDialogState::Kind::ImportParaview);
    if (ImGui::MenuItem("Export for ParaView...")) open_preset_dialog(wb, PresetDialogState::Kind::ExportParaview);
    ImGui::Separator();
    if (ImGui::MenuItem("Save render view image...", nullptr, false, !wb.render_output.busy()))
      open_render_output_dialog(wb, RenderOutputState::Kind::Image);
    if (ImGui::MenuItem("Turntable...", nullptr, false, !wb.render_output.busy()))
      open_render_output_dialog(wb, RenderOutputState::Kind::Turntable);
    if (!wb.recent_presets.empty() && ImGui::BeginMenu("Recent presets")) {
      for (const std::string& p : std::vector<std::string>(wb.recent_presets))
        if (ImGui::MenuItem(p.c_str())) {
          try {
            load_preset_file(wb, p);
          } catch (const std::exception& e) {
            set_status(wb, e.what(), true);
          }
        }
      ImGui::EndMenu();
    }
    ImGui::Separator();
    if (ImGui::MenuItem("Quit", "Ctrl+Q")) wb.quit = true;
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Edit")) {
    if (ImGui::MenuItem("Undo", "Ctrl+Z", false, wb.editor.can_undo())) undo(wb);
    if (ImGui::MenuItem("Redo", "Ctrl+Shift+Z", false, wb.editor.can_redo())) redo(wb);
    if (ImGui::MenuItem("Delete widget", "Del", false, !wb.doc().selection.empty())) delete_selection(wb);
    if (ImGui::MenuItem("Classify here", "C", false, wb.probe.has_value())) classify_here(wb);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("View")) {
    if (ImGui::MenuItem("Reset view", "R")) reset_view(wb);
    ImGui::MenuItem("Contour spectrum under the 1D histogram", nullptr, &wb.show_contour_spectrum);
    ImGui::EndMenu();
  }
  if (ImGui::BeginMenu("Help")) {
    if (ImGui::MenuItem("Keys and mouse", "F1")) wb.show_help = true;
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
  return height;
}

// The status bar's right part within `width` pixels: the volume, unsaved changes, the undo steps
// and the autosave, the last ones dropped first where they do not all fit, then the volume's
// name shortened.
std::string status_fields(Workbench& wb, float width) {
  char undo[64];
  std::snprintf(undo, sizeof undo, "undo %zu  redo %zu", wb.editor.history().undo_steps(), wb.editor.history().redo_steps());
  std::vector<std::string> fields;  // in the order shown, the least important last but the volume
  if (has_unsaved_changes(wb)) fields.push_back("unsaved changes");
  fields.push_back(undo);
  fields.push_back(wb.autosave.enabled() ? "autosaved" : "no autosave");
  const auto joined = [&](std::size_t n, const std::string& volume) {
    std::string text;
    for (std::size_t i = 0; i < n; ++i) text += fields[i] + "  |  ";
    return text + volume;
  };
  for (std::size_t n = fields.size() + 1; n-- > 0;)
    if (const std::string text = joined(n, wb.options.volume); ImGui::CalcTextSize(text.c_str()).x <= width || n == 0)
      return n > 0 ? text : ellipsized(text, width);
  return {};
}

void draw_status(Workbench& wb, const PixelRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.x0, rect.y0));
  ImGui::SetNextWindowSize(ImVec2(rect.width(), rect.height()));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(6.f, 3.f));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1.f, 1.f));  // the bar is lower than a window's least height
  ImGui::Begin("##status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::PopStyleVar(2);
  // The message on the left, the fields on the right: the fields get at most half the bar when both
  // do not fit, the message what is left (shortened, whole in a tooltip).
  const float gap = 24.f, avail = ImGui::GetContentRegionAvail().x;
  const float progress = wb.open_volume.running ? kOpenVolumeProgressPx + ImGui::GetStyle().ItemSpacing.x : 0.f;
  const float message_w = ImGui::CalcTextSize(wb.status.c_str()).x + progress;
  const std::string right = status_fields(wb, std::max(avail - message_w - gap, 0.5f * avail));
  const float right_w = ImGui::CalcTextSize(right.c_str()).x;
  const std::string message = ellipsized(wb.status, std::max(avail - right_w - gap - progress, 0.f));
  if (wb.status_is_error) ImGui::TextColored(ImVec4(1.f, 0.45f, 0.45f, 1.f), "%s", message.c_str());
  else ImGui::TextUnformatted(message.c_str());
  if (message != wb.status && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", wb.status.c_str());
  draw_open_volume_progress(wb);
  ImGui::SameLine(std::max(ImGui::GetWindowContentRegionMax().x - right_w, 0.f));
  ImGui::TextDisabled("%s", right.c_str());
  check_panel_fits(wb, "status bar");
  ImGui::End();
}

void draw_workbench(Workbench& wb) {
  const ImGuiIO& io = ImGui::GetIO();
  wb.item_rects.clear();
  wb.clipped_items.clear();
  const float menu_h = draw_menu(wb);
  const Layout layout = compute_layout(io.DisplaySize.x, io.DisplaySize.y, menu_h);
  wb.panel_rects = {{"menu", {0.f, 0.f, io.DisplaySize.x, menu_h}},
                    {"render_view", layout.render_view},
                    {"editor_2d", layout.editor_2d},
                    {"editor_1d", layout.editor_1d},
                    {"inspector", layout.inspector},
                    {"settings", layout.settings},
                    {"status", layout.status}};
  draw_render_view(wb, layout.render_view);
  draw_editor_2d(wb, layout.editor_2d);
  draw_editor_1d(wb, layout.editor_1d);
  draw_inspector(wb, layout.inspector);
  draw_settings_and_probe(wb, layout.settings);
  draw_status(wb, layout.status);
  draw_preset_dialog(wb);
  draw_open_volume_dialog(wb);
  draw_render_output_dialog(wb);
  draw_help(wb);
}

// Owns the ImGui context and its backends for the window's lifetime.
class ImGuiSession {
 public:
  explicit ImGuiSession(GLFWwindow* window) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;  // the layout comes from the window size, not from a file
    ImGui::StyleColorsDark();
    ImGui::GetStyle().WindowRounding = 0.f;
    if (!ImGui_ImplGlfw_InitForOpenGL(window, true) || !ImGui_ImplOpenGL3_Init("#version 410 core")) {
      ImGui::DestroyContext();
      throw GlError("cannot set up Dear ImGui on the OpenGL 4.5 window");
    }
  }
  ~ImGuiSession() {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;
};

// A file or folder dropped on the window opens as the volume (the window's user pointer is the
// workbench while it runs).
void on_drop(GLFWwindow* window, int count, const char** paths) {
  auto* wb = static_cast<Workbench*>(glfwGetWindowUserPointer(window));
  if (!wb || count <= 0) return;
  open_dropped_paths(*wb, std::vector<std::string>(paths, paths + count));
}

// Ends the gestures of items that are no longer active.
void close_dangling_gestures(Workbench& wb) {
  if (ImGui::IsAnyItemActive()) return;
  for (int i = 0; i < 16 && wb.editor.history().in_group(); ++i) wb.editor.end_gesture();
}

}  // namespace

void record_item(Workbench& wb, const char* name, float width) {
  ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  if (width > 0.f) hi.x = std::min(hi.x, lo.x + width);
  // Clipped to what the window shows (a scrolled panel may hide part of it).
  const ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 clip_lo = draw->GetClipRectMin(), clip_hi = draw->GetClipRectMax();
  const PixelRect r{std::max(lo.x, clip_lo.x), std::max(lo.y, clip_lo.y), std::min(hi.x, clip_hi.x), std::min(hi.y, clip_hi.y)};
  if (r.width() > 0.f && r.height() > 0.f) wb.item_rects[name] = r;
}

Workbench::Workbench(WorkbenchOptions o)
    : options(std::move(o)), autosave(options.state_dir.empty() ? default_state_dir() : options.state_dir) {}

ValueWindow Workbench::value_window() const { return doc().window ? *doc().window : analysis->default_window(); }

double Workbench::g_max() {
  const double g = analysis->gradient_max();  // from held magnitudes, else streamed; cached

  return g > 0.0 ? g : 1.0;
}

namespace {

// The GL objects the workbench holds, released before the window's context goes.
void release_gl_objects(Workbench& wb) {
  if (wb.scene) wb.scene->cancel_upload();  // its steps hold textures of the renderer's
  wb.view.in_steps.reset();
  wb.view.shown.reset();
  wb.view.renderer.reset();
  wb.textures = EditorTextures{};
  wb.gallery.textures.clear();
}

// The preset the session opens with (--preset).
void take_preset(Workbench& wb, const Preset& preset, const std::string& path) {
  wb.editor = TfEditor(preset.document);
  wb.preset_path = path;
  wb.preset_name = preset.name;
  wb.preset_description = preset.description;
  wb.recent_presets.push_back(path);
}

// --y-volume: the analysis' y volume, and the document's y axis, so that a saved preset records
// it (the preset's range, else y's min..max).
void attach_y_volume(Workbench& wb, WorkbenchInput& input) {
  if (!input.y_volume) return;
  wb.analysis->set_y_volume(std::move(input.y_volume));
  wb.y_name = input.y_name;
  TfDocument doc = wb.doc();
  doc.y_axis = {wb.y_name, input.y_range.value_or(wb.analysis->default_y_range())};
  wb.editor = TfEditor(doc);
}

}  // namespace

int run_workbench(const WorkbenchOptions& options, WorkbenchInput input) {
  std::optional<ScriptPlayer> player;
  if (input.script) player.emplace(std::move(*input.script));
  Workbench wb(options);
  wb.analysis = std::make_unique<VolumeAnalysis>(std::move(input.volume));
  if (input.preset) take_preset(wb, *input.preset, options.preset);
  wb.open_volume.recent.push_back(options.volume);
  attach_y_volume(wb, input);
  wb.saved_document = wb.doc();
  wb.saved_document.selection.clear();
  WindowOptions window_options;
  window_options.width = options.width;
  window_options.height = options.height;
  window_options.title = window_title(wb);
  window_options.vsync = !wb.scripted();
  // Shown once its first frame is drawn: that frame makes ImGui's fonts and the histograms'
  // textures (about 150 ms here), and no input can wait on a window not yet shown.
  window_options.visible = false;
  const auto window = create_glfw_window(window_options);
  wb.window = window.get();
  keep_gl_drivers_loaded_for_leak_checks();
  // The volume textures are made in a context of their own on a worker thread: the driver's
  // allocation (a quarter of a second for a 256^3 gradient texture on llvmpipe) holds no UI frame.
  TextureStorageWorker texture_storage(window->create_shared_context());
  window->make_current();
  wb.view.camera = default_view_camera();
  wb.scene = make_view_scene(*wb.analysis);
  if (wb.analysis->y_volume()) wb.scene->set_y_range(wb.doc().y_axis.range);

  int exit_code = 0;
  {
    ImGuiSession imgui(window->window());
    // GL objects go before the window's context does, however the loop ends.
    struct GlResources {
      Workbench& wb;
      ~GlResources() { release_gl_objects(wb); }
    } gl_resources{wb};
    wb.view.renderer = std::make_unique<SliceRenderer>(*window);
    wb.view.renderer->make_textures_on(&texture_storage);
    glfwSetWindowUserPointer(window->window(), &wb);
    glfwSetDropCallback(window->window(), on_drop);
    // The session starts (and may restore a crashed one's work) once its window and GL objects exist.
    if (const auto recovered = wb.autosave.begin_session(options.volume)) {
      wb.editor = TfEditor(recovered->preset.document);
      wb.unsaved_checked_revision = ~std::uint64_t{0};  // a new editor counts revisions from 0 again
      wb.restored = true;
      std::cout << "tfwb gui: " << wb.autosave.message() << " (it was made on " << recovered->volume << ")\n";
    } else if (!wb.autosave.message().empty()) {
      std::cerr << "tfwb gui: " << wb.autosave.message() << "\n";
    }
    wb.autosaved_revision = wb.doc().revision;  // only an edit autosaves, never an untouched session
    set_status(wb, wb.restored ? wb.autosave.message() : "F1: keys and mouse");
    std::string title = window_options.title;
    bool final_screenshot_due = false;
    try {
      while (!wb.quit) {
        const BusyFrameWatch watch(wb);
        const bool busy = wb.scripted() || wb.frame < 3 || ImGui::IsAnyMouseDown() || wb.view.was_interacting ||
                          wb.render_output.busy() || wb.view.in_steps;
        if (busy) glfwPollEvents();
        else glfwWaitEventsTimeout(0.05);
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        const bool script_running = player && !player->done();
        if (script_running) player->begin_frame(wb);
        if (player && player->done() && !options.screenshot.empty() && !script_running) final_screenshot_due = true;
        update_open_volume(wb);    // a volume loaded on its worker replaces the shown one
        update_render_output(wb);  // a turntable's next frame, before the view draws itself again
        // A script's screenshots and state see the render a synchronous table build would give.
        update_render(wb, final_screenshot_due || (script_running && player->frame_reads_render()));
        update_gallery(wb);  // a gallery finished on its worker is shown
        ImGui::NewFrame();
        wb.view.was_interacting = wb.view.interacting;
        wb.view.interacting = false;
        // Whatever an active item edits until it is let go is one undo step (a colour picker's
        // drag, a slider); close_dangling_gestures ends it.
        if (ImGui::IsAnyItemActive() && !wb.editor.history().in_group()) wb.editor.begin_gesture();
        draw_workbench(wb);
        // A slider or field being dragged counts as interaction too (reduced frames).
        if (ImGui::IsAnyItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) wb.view.interacting = true;
        handle_shortcuts(wb);
        close_dangling_gestures(wb);
        ImGui::Render();
        int fb_w = 0, fb_h = 0;
        window->framebuffer_size(fb_w, fb_h);
        clear_window(*window, fb_w, fb_h, {0.1f, 0.1f, 0.11f});
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        if (player) player->end_frame(wb);
        if (final_screenshot_due || (wb.quit && player && !options.screenshot.empty())) {
          write_screenshot(wb, options.screenshot);
          wb.quit = true;
        }
        // A script ends the session when it runs out of lines, whether or not it says quit (with
        // --screenshot, once the final screenshot is written, above).
        if (player && player->done() && options.screenshot.empty()) wb.quit = true;
        window->swap_buffers();
        if (wb.frame == 0) glfwShowWindow(window->window());
        if (const std::string t = window_title(wb); t != title) {
          glfwSetWindowTitle(window->window(), t.c_str());
          title = t;
        }
        autosave_if_changed(wb);
        // Not the first UI frame: the window is shown after it, so no input can wait for it.
        if (wb.frame > 0) watch.record(wb);
        ++wb.frame;
        if (window->should_close()) wb.quit = true;
      }
    } catch (const Error& e) {
      std::cerr << "tfwb: error: " << e.what() << "\n";
      exit_code = 1;
    }
    autosave_if_changed(wb);
  }
  glfwSetDropCallback(window->window(), nullptr);
  glfwSetWindowUserPointer(window->window(), nullptr);
  wb.autosave.end_session();
  return exit_code;
}

}  // namespace tfwb::app::gui
