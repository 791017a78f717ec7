#pragma once
// What the workbench does, as functions the menus, the shortcuts, the panels and scripts share:
// edits through the editor (undoable), presets, probing and dual-domain placement, the view.
#include <filesystem>
#include <optional>
#include <string>

#include "app/gui/workbench.h"
#include "widgets/dual_domain.h"
#include "widgets/edit_action.h"

namespace tfwb::app::gui {

void set_status(Workbench& wb, std::string message, bool error = false);

// Applies an edit through the editor (recorded for undo); an edit the document refuses is shown
// in the status bar and changes nothing. Returns whether it applied.
bool apply_edit(Workbench& wb, const EditAction& action);
bool undo(Workbench& wb);
bool redo(Workbench& wb);

// A new widget of `kind` (a registered shape's name: "gaussian", "triangle", ..., "gaussian1d",
// ...) with the shape's default, its centre moved to `at` (x = s; y = g, or opacity for 1D kinds),
// added on top and selected; its colour is the colour channel at its centre. Returns its id.
WidgetId create_widget(Workbench& wb, const std::string& kind, Vec2 at);
void delete_selection(Workbench& wb);
// The selected widget, if exactly one is selected.
const Widget* selected_widget(const Workbench& wb);

// Presets. Loading replaces the document in one undoable step (none when nothing changes) and
// remembers the file; errors throw tfwb::Error naming the file.
void load_preset_file(Workbench& wb, const std::filesystem::path& path);
void save_preset_file(Workbench& wb, const std::filesystem::path& path);
void import_paraview_file(Workbench& wb, const std::filesystem::path& path);
// render.py and README.txt for ParaView's pvbatch in `dir` (and volume.vti where ParaView cannot
// read the volume's file), with the view's camera and size (app/gui/paraview_export_action.cpp).
// Throws tfwb::Error naming the folder or file.
void export_paraview_folder(Workbench& wb, const std::filesystem::path& dir);
// The render view's image at `width` x `height` (0: the view's size), drawn at full quality (the
// pre-integration table waited for) with the view's camera, over the background, as PNG; and a
// turntable of it (scene/turntable.h: `frames` PNGs of a %d pattern, or a video).
// save_render_image and run_turntable draw and write at once (scripts). start_render_image and
// start_turntable check the names and begin; step_render_output, once a UI frame, draws a step of
// the next frame (to its end with `wait`), writes it when done and reports the files in the
// status bar; cancel_render_output drops what is unfinished, writing nothing.
// Throw tfwb::Error naming the file (a failed turntable leaves none of its files).
void save_render_image(Workbench& wb, const std::filesystem::path& path, int width = 0, int height = 0);
void start_render_image(Workbench& wb, const std::filesystem::path& path, int width = 0, int height = 0);
void start_turntable(Workbench& wb, const std::string& path, int frames, int width = 0, int height = 0);
void step_render_output(Workbench& wb, bool wait = false);
void cancel_render_output(Workbench& wb);
void run_turntable(Workbench& wb, const std::string& path, int frames, int width = 0, int height = 0);
Preset current_preset(const Workbench& wb);
std::vector<std::string> shipped_presets();  // the .json files of the presets/ folder

// Probes the ray through pixel (x, y) of the render view at its full size (view pixels, y down).
// False (and the status says why) when the ray misses the volume.
bool probe_view_pixel(Workbench& wb, double x, double y);
// Places a widget on the probed feature, or moves the selected 2D widget there (dual_domain.h).
bool classify_here(Workbench& wb, FeatureChoice choice = FeatureChoice::First);

// The library's colour map `name` (widgets/color_map_library.h) as the 1D colour channel over the
// value window, or as the colour of the selected widgets (the map's colour at each one's centre
// s; their "colour from the 1D colour channel" turned off): one undoable edit. False (the status
// says why) for an unknown name or, for widgets, an empty selection (app/gui/color_map_actions.cpp).
bool apply_color_map(Workbench& wb, const std::string& name);
bool apply_widget_color_map(Workbench& wb, const std::string& name);

void reset_view(Workbench& wb);
// The view's scene on `analysis` (which it refers to): pre-integration tables built in the
// background, gradients made for OpenGL only.
std::unique_ptr<DocumentScene> make_view_scene(VolumeAnalysis& analysis);
// Applies `change` to a copy of the document's render settings as one edit.
template <class Change>
bool change_render_settings(Workbench& wb, Change change) {
  RenderSettings r = wb.doc().render;
  change(r);
  if (r == wb.doc().render) return false;
  return apply_edit(wb, SetRenderSettings{r});
}

// Whether the document differs from the saved one (cached per revision), the window title with
// the unsaved marker, and the autosave (after each change, at most once a second when
// interactive, never inside a gesture).
bool has_unsaved_changes(Workbench& wb);
std::string window_title(Workbench& wb);
void autosave_if_changed(Workbench& wb);

}  // namespace tfwb::app::gui
