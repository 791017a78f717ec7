// Opening another volume in the workbench: File > Open volume... (a path field for any volume spec
// tfwb reads: a file, a DICOM folder, synthetic:NAME[:N]), File > Recent volumes and a file or
// folder dropped on the window all go through start_open_volume. The volume is read and its
// analysis (g_max, the editors' histograms) made on a worker thread while the window keeps drawing
// the old volume, with a progress bar in the status bar; a finished load replaces the volume on
// the GUI thread (a new scene, the renderer's and editors' textures remade, probe and clipping
// cleared, view reset) and keeps the TF document and its undo history. A failed one shows the
// error, naming the file, and keeps the old volume.
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "app/gui/fit_text.h"
#include "app/gui/panels.h"
#include "app/gui/view_camera.h"
#include "app/gui/workbench_actions.h"
#include "classify/analysis/histogram.h"
#include "classify/analysis/magnitude_source.h"
#include "classify/error.h"
#include "classify/io/volume_io.h"

namespace tfwb::app::gui {
namespace {

constexpr std::size_t kRecentVolumes = 8;

// The job, on the worker thread: it reads only its copies. The histograms are those the editors
// draw first (tf_editor_1d.cpp, tf_editor_2d.cpp: 256 bins over `window`, or the new volume's
// default window when the document has none), so they are cached before the volume is shown.
LatestJobWorker<OpenVolumeResult>::Job open_job(std::string spec, std::optional<ValueWindow> window,
                                                std::shared_ptr<std::atomic<double>> progress) {
  return [spec, window, progress](std::stop_token stop) -> std::optional<OpenVolumeResult> {
    LoadOptions options;
    options.read.progress = [&](double f) { progress->store(0.5 * std::clamp(f, 0.0, 1.0)); };
    auto analysis = std::make_unique<VolumeAnalysis>(load_volume(spec, options));
    progress->store(0.5);
    if (stop.stop_requested()) return std::nullopt;
    // Small volumes keep their magnitudes (4 bytes a voxel) for a new window's histogram and the
    // probe to read again; larger ones compute them where read (VolumeAnalysis::magnitude_source).
    if (holds_magnitudes(analysis->volume()))
      analysis->gradient_magnitudes([&](double f) { progress->store(0.5 + 0.2 * std::clamp(f, 0.0, 1.0)); });
    const double g = analysis->gradient_max();  // streamed (two gradient passes) above 256^3
    progress->store(0.7);
    if (stop.stop_requested()) return std::nullopt;
    const ValueWindow w = window ? *window : analysis->default_window();
    analysis->histogram_2d({.value_bins = kDefaultHistogramBins,
                            .gradient_bins = kDefaultGradientHistogramBins,
                            .window = w,
                            .gradient_max = g > 0.0 ? g : 1.0});
    progress->store(0.95);
    analysis->histogram_1d({.bins = kDefaultHistogramBins, .window = w});
    progress->store(1.0);
    return OpenVolumeResult{spec, std::move(analysis)};
  };
}

void remember_recent_volume(Workbench& wb, const std::string& spec) {
  auto& r = wb.open_volume.recent;
  r.erase(std::remove(r.begin(), r.end(), spec), r.end());
  r.insert(r.begin(), spec);
  if (r.size() > kRecentVolumes) r.resize(kRecentVolumes);
}

bool same_window(const std::optional<ValueWindow>& a, const ValueWindow& b) {
  return a && a->lo == b.lo && a->hi == b.hi;
}

// On the GUI thread, before the frame's panels: everything made from the old volume goes.
void install(Workbench& wb, OpenVolumeResult result) {
  const ValueWindow old_default = wb.analysis->default_window();
  wb.scene.reset();  // it refers to the old analysis
  wb.analysis = std::move(result.analysis);
  wb.scene = make_view_scene(*wb.analysis);
  // A value window that was the old volume's default follows the new volume (no window: the
  // volume's min..max); one the user chose is kept, in data units.
  if (same_window(wb.doc().window, old_default)) apply_edit(wb, SetWindow{std::nullopt});
  wb.boundaries.derivatives.reset();
  wb.boundaries.profile.reset();
  wb.suggest.last.reset();
  wb.probe.reset();
  // The y volume lay on the old volume's grid: the 2D TF reads g again, and the document says so
  // (an undoable edit: a preset saved now names no y volume; tfwb gui NEW --y-volume FILE opens a pair).
  wb.y_name.clear();
  if (!wb.doc().y_axis.is_gradient()) apply_edit(wb, SetYAxis{});
  wb.view.clip = ClipSettings{};
  wb.view.crop_voxels = {};
  wb.view.has_image = false;
  wb.view.full_frame_ms = wb.view.reduced_frame_ms = -1.0;  // another volume: frames of unknown cost
  wb.view.interactive_load = 1.0;
  wb.view.last_scene_generation = ~std::uint64_t{0};
  wb.view.error.clear();
  const float overlay = wb.textures.overlay_strength;
  wb.textures = EditorTextures{};
  wb.textures.overlay_strength = overlay;
  if (wb.gallery.worker) wb.gallery.worker->cancel();  // a gallery of the old volume is dropped
  wb.gallery.running = false;
  wb.options.volume = result.spec;
  remember_recent_volume(wb, result.spec);
  reset_view(wb);
  const auto& d = wb.analysis->volume().dims();
  char text[160];
  std::snprintf(text, sizeof text, "opened %zu x %zu x %zu: ", d[0], d[1], d[2]);
  set_status(wb, text + result.spec);
}

void set_dialog_path(OpenVolumeState& s, const std::string& path) {
  std::strncpy(s.path, path.c_str(), sizeof s.path - 1);
  s.path[sizeof s.path - 1] = '\0';
}

}  // namespace

void start_open_volume(Workbench& wb, const std::string& spec) {
  OpenVolumeState& s = wb.open_volume;
  if (!s.worker) s.worker = std::make_unique<LatestJobWorker<OpenVolumeResult>>();
  s.progress = std::make_shared<std::atomic<double>>(0.0);
  s.worker->submit(open_job(spec, wb.doc().window, s.progress));
  s.running = true;
  s.running_spec = spec;
  s.error.clear();
  set_status(wb, "loading " + spec);
}

void update_open_volume(Workbench& wb) {
  OpenVolumeState& s = wb.open_volume;
  if (!s.running || !s.worker) return;
  std::string error;
  try {
    std::optional<OpenVolumeResult> result = s.worker->take();
    if (!result) return;  // still running
    s.running = false;
    install(wb, std::move(*result));
    return;
  } catch (const Error& e) {
    error = e.what();
  } catch (const std::exception&) {
    error = s.running_spec + ": the volume could not be opened (out of memory?)";
  }
  s.running = false;
  s.error = error;
  set_status(wb, "cannot open the volume: " + error + " (the volume shown is kept)", true);
}

std::string wait_open_volume(Workbench& wb) {
  OpenVolumeState& s = wb.open_volume;
  if (!s.running || !s.worker) return s.error;
  ++wb.view.waits;  // a script's wait: not input latency (BusyFrameWatch)
  s.worker->wait_idle();
  update_open_volume(wb);
  return s.error;
}

void open_dropped_paths(Workbench& wb, const std::vector<std::string>& paths) {
  if (paths.empty()) return;
  start_open_volume(wb, paths.front());  // a volume is one file or one folder
}

void open_volume_dialog(Workbench& wb) {
  OpenVolumeState& s = wb.open_volume;
  s.dialog_open = s.just_opened = true;
  set_dialog_path(s, wb.options.volume);
}

void draw_open_volume_dialog(Workbench& wb) {
  OpenVolumeState& s = wb.open_volume;
  if (!s.dialog_open) return;
  const char* name = "Open volume";
  if (!begin_dialog(name, s.just_opened)) {
    s.dialog_open = false;
    return;
  }
  ImGui::SetNextItemWidth(-1.f);
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  const bool enter = ImGui::InputText("##volume", s.path, sizeof s.path, ImGuiInputTextFlags_EnterReturnsTrue);
  text_wrapped_disabled("a file, a DICOM folder or synthetic:NAME[:N]; loaded in the background");
  if (!s.recent.empty()) {
    ImGui::TextDisabled("recent:");
    for (const std::string& p : s.recent)
      if (selectable_fitted(p, "recent_volume", p == s.path)) set_dialog_path(s, p);
  }
  bool close = false;
  if ((ImGui::Button("Open") || enter) && std::strlen(s.path) > 0) {
    start_open_volume(wb, s.path);
    close = true;
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) close = true;
  if (close) {
    s.dialog_open = false;
    ImGui::CloseCurrentPopup();
  }
  check_panel_fits(wb, "open volume dialog");
  ImGui::EndPopup();
}

void draw_open_volume_progress(Workbench& wb) {
  const OpenVolumeState& s = wb.open_volume;
  if (!s.running || !s.progress) return;
  const double f = s.progress->load();
  char text[64];
  std::snprintf(text, sizeof text, "loading ... %.0f %%", 100.0 * f);
  ImGui::SameLine();
  ImGui::ProgressBar(static_cast<float>(f), ImVec2(kOpenVolumeProgressPx, 0.f), text);
}

}  // namespace tfwb::app::gui
