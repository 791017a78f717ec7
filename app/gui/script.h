#pragma once
// Workbench scripts (`tfwb gui --script FILE`): recorded input and named actions, replayed one
// frame at a time at a fixed window size, so a script gives the same pictures on every run.
// The format (docs/gui.md has it with examples): one command per line, words separated by
// blanks, `#` starts a comment; coordinates X Y are window pixels from the top left.
//
//   wait [N]                           let N frames pass (1)
//   move X Y [FRAMES]                  move the pointer there, in FRAMES steps (1)
//   move_to ITEM [DX DY [FRAMES]]      move it to the centre of a named panel item (as drawn in
//                                      the frame before), DX DY pixels off it (right, down)
//   press [BUTTON] / release [BUTTON]  left (default), right or middle
//   click X Y [BUTTON]                 move, press, release
//   drag X0 Y0 X1 Y1 [BUTTON] [FRAMES] press at (X0, Y0), move to (X1, Y1) in FRAMES steps (10), release
//   scroll X Y STEPS                   mouse wheel at (X, Y); positive zooms in
//   key KEY                            press and release, e.g. r, delete, ctrl+z, ctrl+shift+z, f1
//   key_down KEY / key_up KEY          hold a key (p to probe while moving, shift to pan) / let it go
//   resize WIDTH HEIGHT                resize the window (the layout follows)
//   type TEXT                          text into the field that has the keyboard
// Named actions (independent of the layout):
//   create_widget KIND [S [G]]         a registered shape's name (gaussian triangle ramp box ... 2D,
//                                      gaussian1d box1d ramp1d 1D), centred at (S, G) (default: the
//                                      middle), selected
//   select ID... / select none         select widgets by id
//   delete                             remove the selected widgets
//   tool NAME                          select, a 2D shape's name, or brush (the 2D editor's tool)
//   tf_drag S0 G0 S1 G1 [FRAMES]       a left-button drag in the 2D editor between TF points
//   tf1d_drag S0 A0 S1 A1 [FRAMES]     the same in the 1D editor (A = opacity)
//   tf_click S G [BUTTON] / tf1d_click S A [BUTTON]   a click at a TF point of an editor (TF
//                                      points go through the editor's zoomed view)
//   probe X Y                          probe the ray through window pixel (X, Y) of the render view
//   classify_here [first|boundary|material]  place (or move the selected 2D widget) on the feature
//   suggest [K]                        the materials (at most K, default the panel's) and boundaries
//                                      found in the 2D histogram as the TF, one undoable edit
//   color_map NAME                     the colour-map library's map NAME (its words joined by single
//                                      blanks, e.g. Viridis (matplotlib)) as the 1D colour channel
//   widget_color_map NAME              the selected widgets' colour from that map at their centre
//   save_preset PATH / load_preset PATH / import_paraview PATH / export_paraview FOLDER
//   open_volume SPEC                   open another volume (File > Open volume...): waits until it is
//                                      loaded and shown; fails naming the file when it cannot be read
//   drop PATH...                       the paths dropped on the window (the first is opened), waiting
//                                      as open_volume does
//   gallery_generate [COUNT [SHOWN]]  a design gallery of COUNT TFs around the document, SHOWN
//                                      of them shown (the Gallery panel's; waits until it is shown)
//   gallery_pick INDEX                 load the gallery's TF INDEX (its label, from 0): one undoable edit
//   undo / redo
//   set NAME VALUE                     mode post|preint|preclass|mip|iso, shading on|off,
//                                      surface_scalar on|off, lighting none|shadows|translucent,
//                                      slices_per_voxel R, blur_angle_deg A, phase_g G, iso_value S;
//                                      and of the view, contour_spectrum on|off (the 1D editor's),
//                                      overlay_opacity A (the 2D editor's TF overlay, 0..1)
//   crop X0:X1,Y0:Y1,Z0:Z1 | off       the view's crop box in voxels (half-open ranges)
//   clip_plane NX,NY,NZ,D | off        the view's clip plane: keeps n . p <= D, p in mm from the centre
//   view AZIMUTH ELEVATION [ZOOM] / reset_view
//   zoom_2d S0 S1 G0 G1 / zoom_1d S0 S1   show that part of an editor's TF domain (each interval
//                                      inside [0, 1], at least 0.01 wide); zoom_reset: all of both
//   screenshot PATH                    the whole window as PNG, after this frame is drawn
//   save_render PATH [WxH]             the render view's image alone, at full quality, as PNG (File >
//                                      Save render view image...; size: the view's)
//   turntable N PATH [WxH]             N frames turning the view's azimuth by 360/N degrees each, as
//                                      PNGs of a %d pattern or a .avi/.mp4/.mkv video (File > Turntable...)
//   start_save_render PATH [WxH] / start_turntable N PATH [WxH]
//                                      the same as the dialogs do them: drawn in steps across UI
//                                      frames while the script goes on (dump_state's render_output)
//   dump_state PATH                    the workbench's state as JSON (panels, document, probe, render)
//   quit                               leave (the session ends cleanly)
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "widgets/render_settings.h"

namespace tfwb::app::gui {

// Where the pointer is: window pixels, a point of one of the TF editors' domains, or pixels off
// the centre of a named item (resolved through that editor's or item's placement in the frame
// it is used).
struct ScriptPoint {
  enum class Space { Window, Editor2D, Editor1D, Item };
  Space space = Space::Window;
  double x = 0.0, y = 0.0;
  std::string item;  // Space::Item: the name the panel recorded it under (panels.h, record_item)

  ScriptPoint() = default;
  ScriptPoint(Space space_, double x_, double y_, std::string item_ = {})
      : space(space_), x(x_), y(y_), item(std::move(item_)) {}
  bool operator==(const ScriptPoint&) const = default;
};

// A named action with its words (the name first), and the script line it came from.
struct ScriptAction {
  std::vector<std::string> words;
  std::size_t line = 0;
  const std::string& name() const { return words.front(); }
};

// The input of one frame: everything held in this frame, not only what changed.
struct ScriptFrame {
  std::optional<ScriptPoint> pointer;  // nullopt: outside the window
  std::array<bool, 3> buttons{};       // left, right, middle
  float wheel = 0.f;
  std::vector<int> keys;               // GLFW key codes held
  bool ctrl = false, shift = false, alt = false;
  std::string text;
  std::vector<ScriptAction> actions;   // run at the start of the frame, in order
  std::optional<std::array<int, 2>> resize;  // window size asked for at the start of the frame
  std::size_t line = 0;
};

struct Script {
  std::string source;
  std::vector<ScriptFrame> frames;
  bool quits = false;  // ends with quit
};

// Parses the text into frames. Throws tfwb::Error(source, "line N", ...) naming the first bad
// command, argument or key, or the line where the script runs past 324,000 frames (an hour and a
// half at 60 frames a second: the most a script may expand to).
Script parse_script(const std::string& text, const std::string& source);
Script load_script(const std::string& path);

// The GLFW key code of a key name ("a".."z", "0".."9", "f1".."f12", "delete", "backspace",
// "escape", "enter", "tab", "space", "left", "right", "up", "down", "home", "end", and the
// modifiers "shift", "ctrl", "alt"); -1 if none.
int key_code(const std::string& name);

// "WIDTHxHEIGHT" with both in 8..8192 (the sizes of save_render and turntable); empty otherwise.
std::optional<std::array<int, 2>> parse_script_size(std::string_view text);

// `set extra_lights` VALUE: "none", or up to three lights "x,y,z" or "x,y,z,r,g,b" joined by ';'
// (eye-space directions, not zero; colours in [0, 1]); empty when it is not that.
std::optional<std::vector<RenderLight>> parse_script_lights(std::string_view text);

}  // namespace tfwb::app::gui
