#include "app/gui/workbench_actions.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <stdexcept>

#include "app/gui/view_camera.h"
#include "classify/error.h"
#include "widgets/handles.h"
#include "widgets/paraview_preset.h"
#include "widgets/placement_palette.h"
#include "widgets/preset_json.h"

#ifndef TFWB_PRESETS_DIR
#define TFWB_PRESETS_DIR "presets"
#endif

namespace tfwb::app::gui {
namespace {

TfDocument without_selection(TfDocument doc) {
  doc.selection.clear();
  return doc;
}

void remember_recent(Workbench& wb, const std::filesystem::path& path) {
  const std::string p = path.string();
  auto& r = wb.recent_presets;
  r.erase(std::remove(r.begin(), r.end(), p), r.end());
  r.insert(r.begin(), p);
  if (r.size() > 8) r.resize(8);
}

// The document as the file holds it now: the saved state the unsaved marker compares against.
void mark_saved(Workbench& wb, const std::filesystem::path& path, const std::string& name, const std::string& description) {
  wb.preset_path = path.string();
  wb.preset_name = name;
  wb.preset_description = description;
  wb.saved_document = without_selection(wb.doc());
  wb.unsaved_checked_revision = ~std::uint64_t{0};
  remember_recent(wb, path);
}

}  // namespace

void set_status(Workbench& wb, std::string message, bool error) {
  wb.status = std::move(message);
  wb.status_is_error = error;
  if (wb.scripted() && error) std::cerr << "tfwb gui: " << wb.status << "\n";
}

bool apply_edit(Workbench& wb, const EditAction& action) {
  try {
    wb.editor.apply(action);
    return true;
  } catch (const std::invalid_argument& e) {
    set_status(wb, std::string("edit refused: ") + e.what(), true);
    return false;
  }
}

bool undo(Workbench& wb) {
  if (!wb.editor.undo()) {
    set_status(wb, "nothing to undo");
    return false;
  }
  wb.selected_point.reset();
  set_status(wb, "undone");
  return true;
}

bool redo(Workbench& wb) {
  if (!wb.editor.redo()) {
    set_status(wb, "nothing to redo");
    return false;
  }
  wb.selected_point.reset();
  set_status(wb, "redone");
  return true;
}

WidgetId create_widget(Workbench& wb, const std::string& kind, Vec2 at) {
  const auto shape = default_shape(kind);
  if (!shape) throw std::invalid_argument("unknown widget kind '" + kind + "'");
  Widget w;
  w.shape = *shape;
  w.style.opacity = is_1d(w.shape) ? std::clamp(at.y, 0.05, 1.0) : 0.6;
  const Rgb c = evaluate(wb.doc().channels.color, Channel::Color, at.x);
  w.style.color = c;
  // Move its centre (the body handle) to `at`; 1D kinds move along s only.
  const Vec2 centre = handle_position(w, HandleKind::Body);
  w = dragged(w, HandleKind::Body, centre, is_1d(w.shape) ? Vec2{at.x, centre.y} : at);
  wb.editor.begin_gesture();
  const WidgetId id = wb.doc().next_widget_id();
  const bool ok = apply_edit(wb, AddWidget{w}) && apply_edit(wb, Select{{id}});
  wb.editor.end_gesture();
  if (!ok) return 0;
  const bool vowel = !kind.empty() && std::string("aeiou").find(kind.front()) != std::string::npos;
  set_status(wb, std::string(vowel ? "created an " : "created a ") + kind + " widget (id " + std::to_string(id) + ")");
  return id;
}

const Widget* selected_widget(const Workbench& wb) {
  if (wb.doc().selection.size() != 1) return nullptr;
  return wb.doc().find(wb.doc().selection.front());
}

void delete_selection(Workbench& wb) {
  const std::vector<WidgetId> ids = wb.doc().selection;
  if (ids.empty()) {
    set_status(wb, "nothing selected to delete");
    return;
  }
  wb.editor.begin_gesture();
  for (const WidgetId id : ids) apply_edit(wb, RemoveWidget{id});
  wb.editor.end_gesture();
  set_status(wb, "deleted " + std::to_string(ids.size()) + " widget" + (ids.size() == 1 ? "" : "s"));
}

Preset current_preset(const Workbench& wb) {
  Preset p;
  p.name = wb.preset_name.empty() ? "untitled" : wb.preset_name;
  p.description = wb.preset_description;
  p.document = wb.doc();
  p.document.selection.clear();
  return p;
}

void load_preset_file(Workbench& wb, const std::filesystem::path& path) {
  const Preset preset = load_preset(path);
  TfDocument doc = preset.document;
  if (!(without_selection(wb.doc()) == doc)) {
    wb.editor.begin_gesture();
    apply_edit(wb, ReplaceDocument{doc});
    wb.editor.end_gesture();
  }
  wb.selected_point.reset();
  mark_saved(wb, path, preset.name, preset.description);
  set_status(wb, "opened " + path.string());
}

void save_preset_file(Workbench& wb, const std::filesystem::path& path) {
  Preset p = current_preset(wb);
  if (p.name == "untitled" && !path.stem().empty()) p.name = path.stem().string();  // a new TF is named after its file
  save_preset(path, p);
  mark_saved(wb, path, p.name, p.description);
  set_status(wb, "saved " + path.string());
}

void import_paraview_file(Workbench& wb, const std::filesystem::path& path) {
  ParaViewImportOptions options;
  options.window = wb.doc().window ? *wb.doc().window : wb.analysis->default_window();
  options.l0_mm = wb.scene->l0_mm();
  const ParaViewImport imported = load_paraview_preset(path, options);
  TfDocument doc = imported.preset.document;
  doc.render = wb.doc().render;  // ParaView presets carry no render settings: keep ours
  wb.editor.begin_gesture();
  apply_edit(wb, ReplaceDocument{doc});
  wb.editor.end_gesture();
  wb.preset_name = imported.preset.name;
  wb.preset_description = imported.preset.description;
  wb.preset_path.clear();  // an import is saved as a tfwb preset under a new name
  std::string notes;
  for (const auto& n : imported.notes) notes += "; " + n;
  set_status(wb, "imported ParaView preset '" + imported.preset.name + "' from " + path.string() + notes);
}

std::vector<std::string> shipped_presets() {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& dir : {std::filesystem::path("presets"), std::filesystem::path(TFWB_PRESETS_DIR)}) {
    for (const auto& entry : std::filesystem::directory_iterator(dir, ec))
      if (entry.path().extension() == ".json") out.push_back(entry.path().string());
    if (!out.empty()) break;
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool probe_view_pixel(Workbench& wb, double x, double y) {
  const int w = std::max(1, static_cast<int>(wb.render_view_rect.width()));
  const int h = std::max(1, static_cast<int>(wb.render_view_rect.height()));
  const Volume& volume = wb.analysis->volume();
  const auto& sp = volume.spacing_mm();
  const auto& dims = volume.dims();
  const glm::dvec3 extent(dims[0] * sp[0], dims[1] * sp[1], dims[2] * sp[2]);
  const CameraSpec camera = oriented_camera(wb.view.camera, volume.metadata());
  const Ray ray = make_camera_frame(camera, extent, glm::dvec3(sp[0], sp[1], sp[2]), w, h).ray(x, y);
  // World space centres the box at the origin; the probe works in the volume's physical frame,
  // where voxel i's centre is at origin + i spacing (world (i + 1/2) spacing - extent / 2).
  const auto& origin = volume.origin_mm();
  ProbeRay probe_ray_mm;
  for (int a = 0; a < 3; ++a) {
    probe_ray_mm.origin_mm[a] = ray.origin[a] + 0.5 * extent[a] - 0.5 * sp[a] + origin[a];
    probe_ray_mm.direction[a] = ray.direction[a];
  }
  ProbeState state;
  state.view_x = x;
  state.view_y = y;
  state.ray = probe_ray_mm;
  state.result = probe_ray(volume, wb.value_window(), wb.analysis->magnitude_source(), wb.g_max(), probe_ray_mm);
  if (const std::optional<ValueWindow> y = wb.y_range()) state.y = probe_y(volume, wb.analysis->normalized_y(*y), state.result);
  state.count = wb.probe ? wb.probe->count + 1 : 1;
  if (state.result.samples.empty()) {
    wb.probe = std::move(state);
    set_status(wb, "the probe ray misses the volume", true);
    return false;
  }
  const auto& r = state.result;
  std::string what = "probed " + std::to_string(r.samples.size()) + " samples";
  if (r.boundary.found()) what += "; first boundary at s " + std::to_string(r.boundary.s) + ", g " + std::to_string(r.boundary.g);
  wb.probe = std::move(state);
  set_status(wb, what);
  return true;
}

namespace {

// The probe in the (s, y) domain of a multivariate 2D TF: each sample's second coordinate is its
// y, a feature's that of its centre sample (a material's the mean over its run); the features
// themselves stay where g found them.
ProbeResult in_y_domain(ProbeResult r, const std::vector<float>& y) {
  for (std::size_t i = 0; i < r.samples.size() && i < y.size(); ++i) r.samples[i].g = std::isfinite(y[i]) ? y[i] : 0.f;
  if (r.boundary.found()) r.boundary.g = r.samples[r.boundary.index].g;
  if (r.material.found()) {
    double sum = 0.0;
    for (std::size_t i = r.material.begin; i < r.material.end; ++i) sum += r.samples[i].g;
    const std::size_t n = r.material.end - r.material.begin;
    r.material.g = n > 0 ? static_cast<float>(sum / static_cast<double>(n)) : r.samples[r.material.index].g;
  }
  return r;
}

}  // namespace

bool classify_here(Workbench& wb, FeatureChoice choice) {
  if (!wb.probe || wb.probe->result.samples.empty()) {
    set_status(wb, "classify here: probe the render view first (click it, or hold P)", true);
    return false;
  }
  std::optional<WidgetId> target;
  if (const Widget* w = selected_widget(wb); w && !is_1d(w->shape)) target = w->id;
  // With a y volume the widget goes to the feature's (s, y).
  const ProbeResult probe = wb.probe->y.empty() ? wb.probe->result : in_y_domain(wb.probe->result, wb.probe->y);
  WidgetStyle style;  // for a new widget; a moved one keeps its own
  style.opacity = 0.6;
  style.color = next_placement_color(wb.doc());
  const auto edit = dual_domain_edit(wb.doc(), probe, choice, target, style);
  if (!edit) {
    set_status(wb, "classify here: the probed ray met no such feature", true);
    return false;
  }
  wb.editor.begin_gesture();
  const WidgetId id = target ? *target : wb.doc().next_widget_id();
  const bool ok = apply_edit(wb, *edit) && apply_edit(wb, Select{{id}});
  wb.editor.end_gesture();
  if (ok) set_status(wb, target ? "moved widget " + std::to_string(id) + " onto the probed feature"
                                : "placed widget " + std::to_string(id) + " on the probed feature");
  return ok;
}

void reset_view(Workbench& wb) {
  wb.view.camera = default_view_camera();
  set_status(wb, "view reset");
}

std::unique_ptr<DocumentScene> make_view_scene(VolumeAnalysis& analysis) {
  auto scene = std::make_unique<DocumentScene>(analysis);
  scene->set_background_tables(true);  // a 2D TF's pre-integration takes seconds: the window stays responsive
  scene->set_gradients_on_cpu(false);  // only OpenGL reads them: made slab by slab as they are sent
  return scene;
}

bool has_unsaved_changes(Workbench& wb) {
  if (wb.unsaved_checked_revision != wb.doc().revision) {
    wb.unsaved = !(without_selection(wb.doc()) == wb.saved_document);
    wb.unsaved_checked_revision = wb.doc().revision;
  }
  return wb.unsaved;
}

std::string window_title(Workbench& wb) {
  const std::string file = wb.preset_path.empty() ? wb.preset_name : std::filesystem::path(wb.preset_path).filename().string();
  return std::string(has_unsaved_changes(wb) ? "* " : "") + file + " - " + wb.options.volume + " - tfwb workbench";
}

void autosave_if_changed(Workbench& wb) {
  if (!wb.autosave.enabled() || wb.editor.history().in_group()) return;
  if (wb.autosaved_revision == wb.doc().revision) return;
  const auto now = std::chrono::steady_clock::now();
  if (!wb.scripted() && now - wb.last_autosave < std::chrono::seconds(1)) return;
  Preset p = current_preset(wb);
  p.description = "autosave of the workbench on " + wb.options.volume;
  if (wb.autosave.save(p)) {
    wb.autosaved_revision = wb.doc().revision;
    wb.last_autosave = now;
  } else {
    set_status(wb, wb.autosave.message(), true);
    wb.autosaved_revision = wb.doc().revision;  // do not retry every frame
  }
}

}  // namespace tfwb::app::gui
