#pragma once
// The workbench's panels. Each draws one part of the state into its rectangle of the window and
// turns the input it receives into edits (workbench_actions.h); none holds state of its own.
#include <optional>
#include <string>
#include <vector>

#include "app/gui/workbench.h"

namespace tfwb::app::gui {

// The render view's frames (view_frames.cpp): draws the volume when anything it shows changed,
// slow frames in steps of about RenderViewState::step_budget_ms per call (call once a UI frame,
// before the panels). `wait`: wait for a table built in the background instead of drawing
// without it, and draw the frame to its end (scripts, before what reads the render).
void update_render(Workbench& wb, bool wait = false);
// The panel (render_view.cpp): the shown frame, camera and probing.
void draw_render_view(Workbench& wb, const PixelRect& rect);

void draw_editor_2d(Workbench& wb, const PixelRect& rect);   // tf_editor_2d.cpp
void draw_editor_1d(Workbench& wb, const PixelRect& rect);   // tf_editor_1d.cpp
void draw_inspector(Workbench& wb, const PixelRect& rect);   // inspector_panel.cpp
void draw_settings_and_probe(Workbench& wb, const PixelRect& rect);  // settings_panel.cpp, probe_panel.cpp
void draw_render_settings(Workbench& wb);                    // settings_panel.cpp (inside a tab)
void draw_clip_settings(Workbench& wb);                      // clip_panel.cpp (in the render settings)
// The script's `crop X0:X1,Y0:Y1,Z0:Z1|off` and `clip_plane nx,ny,nz,d|off` (clip_panel.cpp);
// throws tfwb::Error with what is wrong with `value`.
void run_clip_action(Workbench& wb, const std::string& name, const std::string& value);
void draw_probe_panel(Workbench& wb);                        // probe_panel.cpp (inside a tab)
void draw_boundary_panel(Workbench& wb);                     // boundary_panel.cpp (inside a tab)
// The boundary TF with the panel's emphasis into the document, one undoable edit (boundary_panel.cpp).
bool apply_boundaries(Workbench& wb);
void draw_gallery_panel(Workbench& wb);                      // gallery_panel.cpp (inside a tab)
// Starts a gallery around the document on the panel's worker (`wait`: blocks until it is done and
// shown, for scripts); update_gallery, once a frame, shows a finished one. gallery_pick loads the
// shown TF `index` as one undoable edit; false (the status says why) when there is none.
void start_gallery(Workbench& wb, bool wait = false);
void update_gallery(Workbench& wb);
bool gallery_pick(Workbench& wb, std::size_t index);
void draw_suggest_panel(Workbench& wb);                      // suggest_panel.cpp (inside a tab)
// The materials and boundaries found in the 2D histogram into the 2D editor, replacing the TF,
// one undoable edit (suggest_panel.cpp). `max_materials`: the panel's when absent.
bool apply_suggestion(Workbench& wb, std::optional<int> max_materials = std::nullopt);
void draw_preset_dialog(Workbench& wb);                      // preset_dialog.cpp
void open_preset_dialog(Workbench& wb, PresetDialogState::Kind kind);
// File > Save render view image... and File > Turntable... (render_output_dialog.cpp);
// update_render_output, once a frame before the view updates, draws a step of the image's or the
// running turntable's next frame and writes it when done (errors in the dialog and the status bar).
void open_render_output_dialog(Workbench& wb, RenderOutputState::Kind kind);
void draw_render_output_dialog(Workbench& wb);
void update_render_output(Workbench& wb);
// One step of an output frame within the view's step budget (to its end with `wait`, the
// pre-integration table or preclass's voxels waited for); the image once the frame is drawn. The
// view does not draw while an image or a turntable is drawn (update_render returns at once).
std::optional<RgbaImage> draw_output_step(Workbench& wb, OutputFrame& frame, bool wait);
// File > Open volume..., Recent volumes and a drop on the window (open_volume.cpp): start_open_volume
// reads SPEC (any volume spec tfwb reads) and makes its analysis on a worker thread while the old
// volume stays shown; update_open_volume, once a frame before the view updates, puts a finished
// one in place of the old (or shows the error naming the file and keeps the old).
// wait_open_volume blocks until the load ended and is in place (scripts); returns the error, ""
// on success. open_dropped_paths is what the window's drop callback calls: it opens the first.
void start_open_volume(Workbench& wb, const std::string& spec);
void update_open_volume(Workbench& wb);
std::string wait_open_volume(Workbench& wb);
void open_dropped_paths(Workbench& wb, const std::vector<std::string>& paths);
void open_volume_dialog(Workbench& wb);
void draw_open_volume_dialog(Workbench& wb);
void draw_open_volume_progress(Workbench& wb);  // inside the status bar, while a load runs
inline constexpr float kOpenVolumeProgressPx = 220.f;  // its width
void draw_help(Workbench& wb);                               // help_panel.cpp
// The keyboard shortcuts the help panel lists (help_panel.cpp), handled after the panels.
void handle_shortcuts(Workbench& wb);

// A combo of the colour-map library's maps: picking one applies it to the selected widgets
// (`widgets`) or to the 1D colour channel (color_map_actions.cpp); true when one was applied.
bool color_map_combo(Workbench& wb, const char* label, bool widgets);
// The library's maps as menu items applying to the 1D colour channel (inside a popup or menu),
// recorded for scripts as colour_map_item_0, colour_map_item_1, ... in the library's order.
void color_map_menu_items(Workbench& wb);

// An ImGui item that edits the document is one undo step from activation to deactivation.
void track_item_gesture(Workbench& wb);

// Records the last ImGui item's rectangle, as far as it is visible, under `name` for scripts
// (move_to NAME; workbench.cpp). `width` > 0: only the item's first `width` pixels, for items
// with their label on the right (sliders: ImGui::CalcItemWidth()).
void record_item(Workbench& wb, const char* name, float width = 0.f);
// The workbench's dialogs: a 640-pixel modal popup centred in the window, opened on the frame
// `just_opened` is set (which it clears); false when it is not shown (closed), else the caller
// draws its items and ends it with ImGui::EndPopup (preset_dialog.cpp).
bool begin_dialog(const char* name, bool& just_opened);

}  // namespace tfwb::app::gui
