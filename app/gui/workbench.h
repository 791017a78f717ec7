#pragma once
// The workbench's state: one volume, the TF editing session (widgets/tf_editor.h) and what the
// panels show of it. The document and its history live in the editor; this holds only view
// state (camera, tool, probe, dialogs) and the caches the views draw from. Panels read it and
// turn input into editing actions (app/gui/workbench_actions.h).
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/gui/autosave.h"
#include "app/gui/gallery_state.h"
#include "app/gui/open_volume_state.h"
#include "app/gui/script.h"
#include "app/gui/tools.h"
#include "classify/analysis/boundary_tf.h"
#include "classify/analysis/derivative_analysis.h"
#include "classify/analysis/probe.h"
#include "classify/analysis/volume_analysis.h"
#include "classify/volume.h"
#include "render/camera.h"
#include "render/gl/render_target.h"
#include "render/gl/window_display.h"
#include "render/slicer/slice_renderer.h"
#include "scene/document_scene.h"
#include "scene/turntable.h"
#include "widgets/control_points.h"
#include "widgets/domain_view.h"
#include "widgets/handles.h"
#include "widgets/material_suggest_tf.h"
#include "widgets/paint_layer.h"
#include "widgets/tf_editor.h"

namespace tfwb {
class GlfwWindowContext;
}

namespace tfwb::app::gui {

struct WorkbenchOptions {
  std::string volume = "synthetic:phantom";
  std::string preset;             // "" = the default document
  std::string script;             // "" = interactive
  std::string screenshot;         // written when the script ends (then the workbench quits)
  int width = 1280, height = 800;
  std::filesystem::path state_dir;  // "" = default_state_dir()
};

// A rectangle in window pixels (y down).
struct PixelRect {
  float x0 = 0.f, y0 = 0.f, x1 = 0.f, y1 = 0.f;
  float width() const { return x1 - x0; }
  float height() const { return y1 - y0; }
  bool contains(float x, float y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

// The last probe: where in the render view (pixels of the full-size view) and what the ray met.
struct ProbeState {
  double view_x = 0.0, view_y = 0.0;
  ProbeRay ray;           // in the volume's physical frame (mm)
  ProbeResult result;
  std::vector<float> y;   // with a y volume: y at each sample (probe_y), else empty
  int count = 0;          // probes so far
};

// A frame the view draws in steps across UI frames (app/gui/view_frames.cpp), so that the
// window answers input while a slow frame is drawn.
struct FrameInSteps {
  FrameSettings drawn;          // what the renderer draws: the asked-for frame or its reduced one
  bool reduced = false;         // the reduced frame of a drag, or the preview before a slow full frame
  std::optional<FrameSettings> full_follows;  // a preview: the full frame that begins when it ends
  // The scene's textures go up first, a slab per step (DocumentScene::upload_step); then the
  // frame is drawn at once (its kind took less than the step budget last time) or begins.
  bool uploading = true;
  bool at_once = false;
  bool begun = false;           // the renderer's frame (SliceRenderer::begin_frame)
  int ui_frames = 0;            // UI frames it has spanned so far
  double ms = 0.0;              // drawing it so far (glFinish after each step)
  double ms_per_slice = 0.0;    // of its last step (0: none measured yet)
  int step_slices = 1;          // slices its last step drew
};

// UI frames while the view was busy (a frame began in them, with the scene brought up to date
// for it, or was being drawn in steps): how many, and how long each took (window frame to window
// frame), for the input-latency measurement in dump_state.
struct DrawingLatency {
  int ui_frames = 0;
  int inputs = 0;  // script frames with mouse buttons or keys that came while a frame was drawn in steps
  std::vector<double> ui_frame_ms;  // the last 4096
};
inline void record_drawing_frame(DrawingLatency& l, std::chrono::steady_clock::duration d) {
  ++l.ui_frames;
  if (l.ui_frame_ms.size() >= 4096) l.ui_frame_ms.erase(l.ui_frame_ms.begin());
  l.ui_frame_ms.push_back(std::chrono::duration<double, std::milli>(d).count());
}

struct Workbench;
// One UI frame's time, recorded in the view's DrawingLatency when the view was busy in it (a
// frame of the view or of a render view image or turntable) and no script waited for a frame to
// its end in it.
class BusyFrameWatch {
 public:
  explicit BusyFrameWatch(const Workbench& wb);
  void record(Workbench& wb) const;

 private:
  std::chrono::steady_clock::time_point start_;
  int frames_begun_, waits_, output_ui_frames_;
};

// The render view: its renderer, the camera and what the last frame was.
struct RenderViewState {
  CameraSpec camera;
  std::unique_ptr<SliceRenderer> renderer;
  std::optional<RenderTarget> shown;       // the last frame drawn to its end: what the view shows
  std::optional<FrameInSteps> in_steps;    // the frame being drawn, if any
  double step_budget_ms = 25.0;            // drawing per UI frame while a frame is drawn in steps
  double full_frame_ms = -1.0, reduced_frame_ms = -1.0;  // the last ones drawn (-1: none yet)
  // interactive_settings' further reduction, steered after each reduced frame so that the next
  // one is drawn within kInteractiveFrameShare of the step budget: at once, one a UI frame.
  double interactive_load = 1.0;
  int last_frame_ui_frames = 0;            // UI frames the last frame drawn to its end spanned
  int last_upload_ui_frames = 0;           // UI frames the last frame's upload steps spanned
  int frames_begun = 0;
  int waits = 0;  // waits for a script (a frame drawn to its end, a volume's load): not counted as latency
  DrawingLatency latency;
  bool interacting = false;      // a drag (camera or TF) is in progress: reduced quality
  bool was_interacting = false;  // the previous frame's
  bool full_quality = false;     // the shown image
  FrameSettings last_settings;   // asked for
  double last_settings_load = 1.0;  // interactive_load when they were (the drag's reduced frame was made with it)
  RenderMode drawn_mode = RenderMode::Post;  // the mode drawn: post while preint's table or preclass's voxels are built
  bool table_pending = false;    // the pre-integration table is being built (in the background)
  std::uint64_t last_scene_generation = ~std::uint64_t{0};
  bool has_image = false;
  FrameInfo info;
  double frame_ms = 0.0;    // drawing the slices (glFinish)
  double prepare_ms = 0.0;  // bringing the scene's tables up to date for the last frame begun
  double upload_ms = 0.0;   // its upload steps, over however many UI frames they spanned
  int renders = 0;
  std::string error;             // why the last frame could not be drawn
  // Clipping of the view (render/frame_settings.h ClipSettings), and the crop box in voxels
  // [x0, x1) [y0, y1) [z0, z1) as the panel edits it (render/clip.h set_crop_voxels).
  ClipSettings clip;
  std::array<int, 6> crop_voxels{};
};

// The contour spectrum's curves under the 1D histogram, each over the histogram's bins and divided
// by its own maximum (classify/analysis/contour_spectrum.h; NaN where a bin has no mean gradient).
struct SpectrumCurves {
  std::vector<float> area, enclosed_volume, mean_gradient;
};

inline constexpr float kDefaultOverlayStrength = 0.4f;

// Textures of the histogram views and the TF overlay, rebuilt when what they show changed, and the
// spectrum's curves, made with the 1D histogram's texture (once per window).
struct EditorTextures {
  std::unique_ptr<ImageTexture> histogram_1d, histogram_2d, overlay_2d;
  std::optional<ValueWindow> window_1d;  // the 1D histogram's window
  std::optional<SpectrumCurves> spectrum_1d;
  std::optional<ValueWindow> window;  // the histograms' window
  double histogram_1d_max_count = 0.0;  // of the 1D histogram in the texture (its count axis)
  std::uint64_t overlay_revision = ~std::uint64_t{0};
  // The TF overlay's opacity over the 2D histogram (times sqrt(alpha) per cell, so transparent
  // cells do not tint). The default 0.4 keeps 87 % of the phantom's arch edge contrast under its
  // default TF, where 0.75 kept 75 % (tests/app/test_gui_overlay_contrast.cpp, docs/gui.md).
  float overlay_strength = kDefaultOverlayStrength;
};

// A pan of an editor's view in progress: the mouse button that drags it (-1: none).
struct CanvasPan {
  int button = -1;
};

// An axis label as drawn in the last frame (what dump_state reports): its value in data units
// (a count on a count axis), its text and its rectangle in window pixels.
struct DrawnAxisLabel {
  double value = 0.0;
  std::string text;
  PixelRect rect;
};

// A drag in one of the TF editors, from mouse down to mouse up (one undo step).
struct EditorDrag {
  enum class Kind { None, Widget, Create, Point, Paint };
  Kind kind = Kind::None;
  WidgetId widget = 0;
  HandleKind handle = HandleKind::Body;
  Widget original;       // the widget when the drag began: each frame applies dragged(original, ...)
  Vec2 from;             // where the drag began (domain)
  const ShapeInfo* create_shape = nullptr;  // Kind::Create
  std::size_t point = 0;  // control point index
  std::vector<Vec2> stroke;
  bool moved = false;
};

// The boundaries panel's emphasis (width 0: twice the estimated sigma), the second-derivative
// data it computed once asked, and the last profile it applied.
struct BoundaryPanelState {
  double width_mm = 0.0;
  double height = BoundaryEmphasis{}.height;
  double offset_mm = 0.0;
  bool one_d = false;
  std::unique_ptr<DerivativeAnalysis> derivatives;  // of Workbench::analysis
  std::optional<BoundaryProfile> profile;
};

// The suggest panel's cap on the materials and the last suggestion it applied.
struct SuggestPanelState {
  int max_materials = static_cast<int>(SuggestOptions{}.max_materials);
  std::optional<SuggestedTf> last;
};

struct PresetDialogState {
  enum class Kind { None, Open, Save, ImportParaview, ExportParaview };
  Kind kind = Kind::None;
  bool just_opened = false;
  char path[1024] = {};
  std::string error;
};

// A full-quality frame for a render view image or a turntable, drawn through the view's renderer
// and scene in steps across UI frames as the view's own frames are (app/gui/view_frames.cpp
// draw_output_step); the view shows its last frame meanwhile.
struct OutputFrame {
  FrameSettings settings;
  bool uploading = false;  // the scene's upload steps for it have begun
  bool begun = false;      // the renderer's frame
  std::uint64_t scene_generation = 0;  // of the scene when it began: a change begins it again
  double ms_per_slice = 0.0;
  int step_slices = 1;
  std::optional<RgbaImage> image{};  // once drawn; written in the UI frame after (`write_next`)
  bool write_next = false;
};

// File > Turntable... and File > Save render view image...: the dialog's fields, and the image or
// turntable being drawn and written (app/gui/render_output_action.cpp).
struct RenderOutputState {
  enum class Kind { None, Turntable, Image };
  Kind kind = Kind::None;
  bool just_opened = false;
  char path[1024] = {};
  int width = 0, height = 0;  // the view's size when the dialog opened
  int frames = 36;
  std::string error;
  std::unique_ptr<Turntable> running;
  std::string saving;                 // a render view image being drawn, to be written here
  std::optional<OutputFrame> frame;   // the frame being drawn for `running` or `saving`
  bool started = false;  // the dialog started `running` or `saving` (it closes when that is written)
  bool busy() const { return running || !saving.empty(); }
  int ui_frames = 0;  // UI frames the last (or current) image or turntable spanned
};

struct Workbench {
  WorkbenchOptions options;
  GlfwWindowContext* window = nullptr;
  std::unique_ptr<VolumeAnalysis> analysis;
  TfEditor editor;
  std::unique_ptr<DocumentScene> scene;
  // The 2D TF's y axis from a second volume (tfwb gui --y-volume, docs/multivariate.md): its file
  // name, empty for the gradient magnitude. The volume itself is the analysis' y_volume().
  std::string y_name;
  Autosave autosave;
  bool restored = false;  // the document came from a crashed session's autosave

  // The document's file and its saved state.
  std::string preset_path;
  std::string preset_name = "untitled";
  std::string preset_description;
  TfDocument saved_document;  // as last loaded or saved (selection cleared)
  std::uint64_t unsaved_checked_revision = ~std::uint64_t{0};
  bool unsaved = false;
  std::vector<std::string> recent_presets;
  std::uint64_t autosaved_revision = ~std::uint64_t{0};
  std::chrono::steady_clock::time_point last_autosave{};

  // View state.
  Tool tool;  // the 2D editor's (tools.h)
  Brush brush;
  Channel channel = Channel::Opacity;  // the 1D editor's channel
  std::optional<std::size_t> selected_point;
  EditorDrag drag_2d, drag_1d;
  DomainView view_2d, view_1d;  // the part of the TF domain each editor shows (zoom, pan)
  CanvasPan pan_2d, pan_1d;
  std::optional<ProbeState> probe;
  RenderViewState view;
  EditorTextures textures;
  PresetDialogState dialog;
  RenderOutputState render_output;
  BoundaryPanelState boundaries;
  GalleryPanelState gallery;
  OpenVolumeState open_volume;
  SuggestPanelState suggest;
  bool show_help = false;
  bool show_contour_spectrum = false;  // the 1D editor draws the contour spectrum under its histogram
  int probe_tab_shown_for = 0;  // the probe count the probe tab was last brought forward for

  // Placement of the views in the last frame (what scripts resolve TF points through), and of
  // the named items the panels recorded (record_item; what scripts' move_to aims at).
  PixelRect render_view_rect, editor_2d_rect, editor_1d_rect;
  std::map<std::string, PixelRect> item_rects;
  // The panels' rectangles in the last frame (menu, render_view, editor_2d, editor_1d, inspector,
  // settings, status: they tile the window), and what was drawn beyond the part of its panel that
  // shows it (fit_text.h: check_panel_fits, draw_text_fitted); empty while the layout holds.
  std::map<std::string, PixelRect> panel_rects;
  std::vector<std::string> clipped_items;
  // The editors' axis labels drawn in the last frame, by axis ("editor_2d.value",
  // "editor_2d.gradient", "editor_1d.value", "editor_1d.count").
  std::map<std::string, std::vector<DrawnAxisLabel>> axis_labels;

  std::string status;  // the last message shown in the status bar
  bool status_is_error = false;
  std::uint64_t frame = 0;
  bool quit = false;

  explicit Workbench(WorkbenchOptions o);
  bool scripted() const { return !options.script.empty(); }
  const TfDocument& doc() const { return editor.document(); }
  ValueWindow value_window() const;
  double g_max();
  // The y axis' range in the y volume's data units, none for the gradient magnitude.
  std::optional<ValueWindow> y_range() const { return scene ? scene->y_range() : std::nullopt; }
};

// What the workbench opens, read and checked before any window exists.
struct WorkbenchInput {
  Volume volume;
  std::shared_ptr<const Volume> y_volume;  // --y-volume, checked against the volume's grid; null without
  std::string y_name;                      // its file name
  std::optional<ValueWindow> y_range;      // the preset's y range, none for the y volume's min..max
  std::optional<Preset> preset;  // options.preset, loaded
  std::optional<Script> script;  // options.script, parsed
};

// Opens the window and runs the workbench until it is closed (or the script quits). Returns the
// exit status (1 when a script action failed; the message is on stderr). Throws GlError when no
// window can be opened.
int run_workbench(const WorkbenchOptions& options, WorkbenchInput input);

}  // namespace tfwb::app::gui
