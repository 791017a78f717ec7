#include "app/gui/script.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <new>
#include <set>
#include <sstream>

#include "app/gui/tools.h"
#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/text_parse.h"
#include "classify/reconstruction_filter.h"
#include "classify/render_mode.h"
#include "render/anatomical_view.h"
#include "widgets/domain_view.h"

namespace tfwb::app::gui {
namespace {

struct KeyChord {
  int key = -1;
  bool ctrl = false, shift = false, alt = false;
};

// What a named action takes: how many words after the name, and what each must be.
enum class Arg { Number, Integer, Word, Path, Text };
struct ActionSpec {
  std::size_t min_args, max_args;
  Arg arg;                     // the type of every argument
  std::set<std::string> words;  // for Arg::Word: the allowed words (empty: any)
};

std::set<std::string> tool_names() {
  std::set<std::string> names;
  for (const Tool& t : tools_2d()) names.insert(tool_name(t));
  return names;
}

const std::map<std::string, ActionSpec>& action_specs() {
  static const std::map<std::string, ActionSpec> specs = {
      {"create_widget", {1, 3, Arg::Text, {}}},
      {"select", {1, 64, Arg::Text, {}}},
      {"delete", {0, 0, Arg::Word, {}}},
      {"tool", {1, 1, Arg::Word, tool_names()}},
      {"probe", {2, 2, Arg::Number, {}}},
      {"classify_here", {0, 1, Arg::Word, {"first", "boundary", "material"}}},
      {"suggest", {0, 1, Arg::Integer, {}}},
      {"color_map", {1, 16, Arg::Text, {}}},         // NAME (words joined by single blanks)
      {"widget_color_map", {1, 16, Arg::Text, {}}},
      {"save_preset", {1, 1, Arg::Path, {}}},
      {"load_preset", {1, 1, Arg::Path, {}}},
      {"import_paraview", {1, 1, Arg::Path, {}}},
      {"export_paraview", {1, 1, Arg::Path, {}}},
      {"open_volume", {1, 1, Arg::Text, {}}},  // SPEC (a file, a DICOM folder, synthetic:...)
      {"drop", {1, 16, Arg::Text, {}}},        // PATH... as dropped on the window
      {"gallery_generate", {0, 2, Arg::Number, {}}},
      {"gallery_pick", {1, 1, Arg::Number, {}}},
      {"undo", {0, 0, Arg::Word, {}}},
      {"redo", {0, 0, Arg::Word, {}}},
      {"set", {2, 2, Arg::Text, {}}},
      {"view", {1, 3, Arg::Text, {}}},  // AZ EL [ZOOM], or an anatomical view
      {"reset_view", {0, 0, Arg::Word, {}}},
      {"zoom_2d", {4, 4, Arg::Number, {}}},
      {"zoom_1d", {2, 2, Arg::Number, {}}},
      {"zoom_reset", {0, 0, Arg::Word, {}}},
      {"crop", {1, 1, Arg::Text, {}}},        // X0:X1,Y0:Y1,Z0:Z1 or off
      {"clip_plane", {1, 1, Arg::Text, {}}},  // nx,ny,nz,d or off
      {"screenshot", {1, 1, Arg::Path, {}}},
      {"save_render", {1, 2, Arg::Text, {}}},  // PATH [WxH]
      {"turntable", {2, 3, Arg::Text, {}}},    // N PATH [WxH]
      {"start_save_render", {1, 2, Arg::Text, {}}},  // as save_render, drawn in steps as the dialog does
      {"start_turntable", {2, 3, Arg::Text, {}}},
      {"dump_state", {1, 1, Arg::Path, {}}},
      {"quit", {0, 0, Arg::Word, {}}},
  };
  return specs;
}

const std::map<std::string, std::set<std::string>> kSettings = {
    {"mode", {kRenderModeNames.begin(), kRenderModeNames.end()}},
    {"shading", {"on", "off"}},
    {"surface_scalar", {"on", "off"}},
    {"lighting", {"none", "shadows", "translucent"}},
    {"slices_per_voxel", {}},
    {"blur_angle_deg", {}},
    {"phase_g", {}},
    {"iso_value", {}},
    {"filter", {kReconstructionFilterNames.begin(), kReconstructionFilterNames.end()}},
    {"extra_lights", {}},  // none or lights: parse_script_lights
    {"contour_spectrum", {"on", "off"}},
    {"overlay_opacity", {}},
    {"step_budget_ms", {}},
};

constexpr std::size_t kMaxScriptFrames = 324'000;

class Parser {
 public:
  Parser(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const std::string& message) const { throw Error(source_, line_position(line_), message); }

  double number(std::string_view word) const {
    const auto v = parse_double(word);
    if (!v || !std::isfinite(*v)) fail("expected a number, got " + quote_token(word));
    return *v;
  }
  int count(std::string_view word, const char* what) const {
    const auto v = parse_int64(word);
    if (!v || *v < 1 || *v > 100000) fail(std::string(what) + " must be a whole number in 1..100000, got " + quote_token(word));
    return static_cast<int>(*v);
  }
  int button(std::string_view word) const {
    if (word == "left") return 0;
    if (word == "right") return 1;
    if (word == "middle") return 2;
    fail("expected a mouse button (left, right or middle), got " + quote_token(word));
  }
  KeyChord chord(std::string_view word) const {
    KeyChord c;
    std::string rest(word);
    for (;;) {
      const auto plus = rest.find('+');
      if (plus == std::string::npos || plus + 1 == rest.size()) break;
      const std::string mod = rest.substr(0, plus);
      if (mod == "ctrl") c.ctrl = true;
      else if (mod == "shift") c.shift = true;
      else if (mod == "alt") c.alt = true;
      else fail("unknown modifier " + quote_token(mod) + " in " + quote_token(word) + "; use ctrl+, shift+ or alt+");
      rest = rest.substr(plus + 1);
    }
    c.key = key_code(rest);
    if (c.key < 0) fail("unknown key " + quote_token(rest) + " (see docs/gui.md for the key names)");
    return c;
  }
  // A zoom's domain interval LO HI: inside [0, 1], at least the least span (kMinViewSpan) wide.
  static_assert(kMinViewSpan == 0.01, "the message below says 0.01");
  void view_range(const std::string& name, std::string_view lo_word, std::string_view hi_word, const char* axis) const {
    const double lo = number(lo_word), hi = number(hi_word);
    if (!(lo >= 0.0 && hi <= 1.0 && hi - lo >= kMinViewSpan))
      fail(name + ": " + axis + "0 " + axis + "1 must satisfy 0 <= " + axis + "0 < " + axis + "1 <= 1 with " + axis + "1 - " + axis +
           "0 >= 0.01, got " + std::string(lo_word) + " " + std::string(hi_word));
  }
  void args(const std::vector<std::string_view>& w, std::size_t lo, std::size_t hi) const {
    const std::size_t n = w.size() - 1;
    if (n < lo || n > hi)
      fail(std::string(w[0]) + " takes " + (lo == hi ? std::to_string(lo) : std::to_string(lo) + " to " + std::to_string(hi)) +
           " argument" + (hi == 1 ? "" : "s") + ", got " + std::to_string(n));
  }

  // The frame that follows the current state. The frames a script expands to are bounded (an
  // hour and a half at 60 frames a second), so that a few lines of long waits or moves cannot
  // exhaust memory while the script is parsed.
  ScriptFrame& next_frame() {
    if (script_.frames.size() == kMaxScriptFrames)
      fail("the script runs to more than " + std::to_string(kMaxScriptFrames) +
           " frames here (an hour and a half at 60 frames a second), more than a script may");
    ScriptFrame f = state_;
    f.line = line_;
    // Held modifier keys count as modifiers.
    for (const int key : f.keys) {
      f.shift = f.shift || key == GLFW_KEY_LEFT_SHIFT;
      f.ctrl = f.ctrl || key == GLFW_KEY_LEFT_CONTROL;
      f.alt = f.alt || key == GLFW_KEY_LEFT_ALT;
    }
    script_.frames.push_back(std::move(f));
    state_.wheel = 0.f;
    state_.text.clear();
    return script_.frames.back();
  }
  void move_to(const ScriptPoint& to, int frames) {
    const ScriptPoint from =
        state_.pointer && state_.pointer->space == to.space && state_.pointer->item == to.item ? *state_.pointer : to;
    for (int i = 1; i <= frames; ++i) {
      const double t = static_cast<double>(i) / frames;
      state_.pointer = ScriptPoint{to.space, from.x + t * (to.x - from.x), from.y + t * (to.y - from.y), to.item};
      next_frame();
    }
  }
  void drag(const ScriptPoint& from, const ScriptPoint& to, int button, int frames) {
    state_.pointer = from;
    next_frame();
    state_.buttons[button] = true;
    next_frame();
    move_to(to, frames);
    state_.buttons[button] = false;
    next_frame();
  }

  void command(const std::vector<std::string_view>& w) {
    const std::string name(w[0]);
    if (name == "wait") {
      args(w, 0, 1);
      const int n = w.size() > 1 ? count(w[1], "wait") : 1;
      for (int i = 0; i < n; ++i) next_frame();
    } else if (name == "move") {
      args(w, 2, 3);
      move_to({ScriptPoint::Space::Window, number(w[1]), number(w[2])}, w.size() > 3 ? count(w[3], "frames") : 1);
    } else if (name == "move_to") {
      args(w, 1, 4);
      if (w.size() == 3) fail("move_to takes an item, or an item and DX DY [FRAMES]");
      const double dx = w.size() > 2 ? number(w[2]) : 0.0, dy = w.size() > 3 ? number(w[3]) : 0.0;
      move_to({ScriptPoint::Space::Item, dx, dy, std::string(w[1])}, w.size() > 4 ? count(w[4], "frames") : 1);
    } else if (name == "press" || name == "release") {
      args(w, 0, 1);
      state_.buttons[w.size() > 1 ? button(w[1]) : 0] = name == "press";
      next_frame();
    } else if (name == "click") {
      args(w, 2, 3);
      const int b = w.size() > 3 ? button(w[3]) : 0;
      state_.pointer = ScriptPoint{ScriptPoint::Space::Window, number(w[1]), number(w[2])};
      next_frame();
      state_.buttons[b] = true;
      next_frame();
      state_.buttons[b] = false;
      next_frame();
    } else if (name == "drag") {
      args(w, 4, 6);
      int b = 0, frames = 10;
      if (w.size() > 5) {
        if (parse_int64(w[5])) frames = count(w[5], "frames");
        else b = button(w[5]);
      }
      if (w.size() > 6) frames = count(w[6], "frames");
      drag({ScriptPoint::Space::Window, number(w[1]), number(w[2])}, {ScriptPoint::Space::Window, number(w[3]), number(w[4])},
           b, frames);
    } else if (name == "tf_drag" || name == "tf1d_drag") {
      args(w, 4, 5);
      const auto space = name == "tf_drag" ? ScriptPoint::Space::Editor2D : ScriptPoint::Space::Editor1D;
      drag({space, number(w[1]), number(w[2])}, {space, number(w[3]), number(w[4])}, 0,
           w.size() > 5 ? count(w[5], "frames") : 10);
    } else if (name == "tf_click" || name == "tf1d_click") {
      args(w, 2, 3);
      const auto space = name == "tf_click" ? ScriptPoint::Space::Editor2D : ScriptPoint::Space::Editor1D;
      const int b = w.size() > 3 ? button(w[3]) : 0;
      state_.pointer = ScriptPoint{space, number(w[1]), number(w[2])};
      next_frame();
      state_.buttons[b] = true;
      next_frame();
      state_.buttons[b] = false;
      next_frame();
    } else if (name == "scroll") {
      args(w, 3, 3);
      state_.pointer = ScriptPoint{ScriptPoint::Space::Window, number(w[1]), number(w[2])};
      state_.wheel = static_cast<float>(number(w[3]));
      next_frame();
    } else if (name == "key") {
      args(w, 1, 1);
      const KeyChord c = chord(w[1]);
      ScriptFrame& down = next_frame();
      down.keys.push_back(c.key);
      down.ctrl = down.ctrl || c.ctrl, down.shift = down.shift || c.shift, down.alt = down.alt || c.alt;
      next_frame();
    } else if (name == "key_down" || name == "key_up") {
      args(w, 1, 1);
      const KeyChord c = chord(w[1]);
      auto& keys = state_.keys;
      keys.erase(std::remove(keys.begin(), keys.end(), c.key), keys.end());
      if (name == "key_down") keys.push_back(c.key);
      next_frame();
    } else if (name == "resize") {
      args(w, 2, 2);
      const int width = count(w[1], "the width"), height = count(w[2], "the height");
      if (width < 320 || height < 240 || width > 8192 || height > 8192) fail("resize expects a size from 320x240 to 8192x8192");
      next_frame().resize = std::array<int, 2>{width, height};
    } else if (name == "type") {
      if (w.size() < 2) fail("type takes the text to type");
      std::string text;
      for (std::size_t i = 1; i < w.size(); ++i) {
        if (i > 1) text.push_back(' ');
        text.append(w[i]);
      }
      state_.text = text;
      next_frame();
    } else {
      action(w);
    }
  }

  void action(const std::vector<std::string_view>& w) {
    const std::string name(w[0]);
    const auto spec = action_specs().find(name);
    if (spec == action_specs().end()) fail("unknown command " + quote_token(name) + " (docs/gui.md lists the commands)");
    args(w, spec->second.min_args, spec->second.max_args);
    for (std::size_t i = 1; i < w.size(); ++i) {
      if (spec->second.arg == Arg::Number) number(w[i]);
      if (spec->second.arg == Arg::Word && !spec->second.words.count(std::string(w[i])))
        fail(name + " does not take " + quote_token(w[i]));
    }
    if (name == "create_widget") {
      if (!find_shape(w[1]))
        fail("unknown widget kind " + quote_token(w[1]) + "; use " + shape_names(2) + ", " + shape_names(1, " or "));
      for (std::size_t i = 2; i < w.size(); ++i) number(w[i]);
    }
    if (name == "suggest" && w.size() > 1) count(w[1], "the number of materials");
    if (name == "zoom_2d" || name == "zoom_1d")
      for (std::size_t i = 1; i + 1 < w.size(); i += 2) view_range(name, w[i], w[i + 1], i == 1 ? "S" : "G");
    if (name == "set" && w[1] == "overlay_opacity" && !(number(w[2]) >= 0.0 && number(w[2]) <= 1.0))
      fail("set overlay_opacity takes an opacity from 0 to 1, got " + quote_token(w[2]));
    if (name == "set" && w[1] == "step_budget_ms" && !(number(w[2]) > 0.0 && number(w[2]) <= 10000.0))
      fail("set step_budget_ms takes milliseconds above 0 and at most 10000, got " + quote_token(w[2]));
    if (name == "view" && w.size() == 2 && !is_anatomical_view(std::string(w[1])))
      fail("view takes AZ EL [ZOOM] or an anatomical view (" + std::string(anatomical_view_names()) + "), got " +
           quote_token(w[1]));
    if (name == "view" && w.size() > 2)
      for (std::size_t i = 1; i < w.size(); ++i) number(w[i]);
    if (name == "select" && !(w.size() == 2 && w[1] == "none"))
      for (std::size_t i = 1; i < w.size(); ++i) count(w[i], "a widget id");
    if (name == "gallery_generate")
      for (std::size_t i = 1; i < w.size(); ++i) count(w[i], i == 1 ? "the gallery's count" : "the gallery's shown TFs");
    if (name == "gallery_pick") {
      const auto index = parse_int64(w[1]);
      if (!index || *index < 0 || *index > 4096) fail("gallery_pick takes a TF's index, 0 to 4096, got " + quote_token(w[1]));
    }
    const bool turntable = name == "turntable" || name == "start_turntable";
    if (turntable) count(w[1], "the turntable's frames");
    if ((turntable && w.size() > 3) || ((name == "save_render" || name == "start_save_render") && w.size() > 2))
      if (!parse_script_size(w.back()))
        fail(name + " takes a size WIDTHxHEIGHT with both in 8..8192, got " + quote_token(w.back()));
    if (name == "set") {
      const auto setting = kSettings.find(std::string(w[1]));
      if (setting == kSettings.end()) fail("set: unknown setting " + quote_token(w[1]) + " (docs/gui.md lists them)");
      if (setting->first == "extra_lights") {
        if (!parse_script_lights(w[2]))
          fail("set extra_lights takes none or up to 3 lights x,y,z[,r,g,b] joined by ';', got " + quote_token(w[2]));
      } else if (setting->second.empty()) number(w[2]);
      else if (!setting->second.count(std::string(w[2]))) fail("set " + setting->first + " does not take " + quote_token(w[2]));
    }
    ScriptAction a;
    a.line = line_;
    for (const auto& word : w) a.words.emplace_back(word);
    next_frame().actions.push_back(std::move(a));
    if (name == "quit") script_.quits = true;
  }

  Script run(const std::string& text) {
    script_.source = source_;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
      ++line_;
      if (script_.quits) {
        const auto rest = trim(line.substr(0, line.find('#')));
        if (!rest.empty()) fail("nothing may follow quit");
        continue;
      }
      const std::string_view content = trim(std::string_view(line).substr(0, line.find('#')));
      if (content.empty()) continue;
      try {
        command(split_words(content));
      } catch (const std::bad_alloc&) {
        fail("not enough memory for the frames of the script up to here");
      }
    }
    return std::move(script_);
  }

 private:
  std::string source_;
  std::size_t line_ = 0;
  ScriptFrame state_;
  Script script_;
};

}  // namespace

int key_code(const std::string& name) {
  if (name.size() == 1 && name[0] >= 'a' && name[0] <= 'z') return GLFW_KEY_A + (name[0] - 'a');
  if (name.size() == 1 && name[0] >= '0' && name[0] <= '9') return GLFW_KEY_0 + (name[0] - '0');
  if (name.size() >= 2 && name.size() <= 3 && name[0] == 'f') {
    const auto n = parse_int64(std::string_view(name).substr(1));
    if (n && *n >= 1 && *n <= 12) return GLFW_KEY_F1 + static_cast<int>(*n - 1);
  }
  static const std::map<std::string, int> named = {
      {"delete", GLFW_KEY_DELETE}, {"backspace", GLFW_KEY_BACKSPACE}, {"escape", GLFW_KEY_ESCAPE},
      {"enter", GLFW_KEY_ENTER},   {"tab", GLFW_KEY_TAB},             {"space", GLFW_KEY_SPACE},
      {"left", GLFW_KEY_LEFT},     {"right", GLFW_KEY_RIGHT},         {"up", GLFW_KEY_UP},
      {"down", GLFW_KEY_DOWN},     {"home", GLFW_KEY_HOME},           {"end", GLFW_KEY_END},
      {"shift", GLFW_KEY_LEFT_SHIFT}, {"ctrl", GLFW_KEY_LEFT_CONTROL},   {"alt", GLFW_KEY_LEFT_ALT},
  };
  const auto it = named.find(name);
  return it == named.end() ? -1 : it->second;
}

std::optional<std::vector<RenderLight>> parse_script_lights(std::string_view text) {
  std::vector<RenderLight> lights;
  if (text == "none") return lights;
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t end = std::min(text.find(';', start), text.size());
    std::vector<double> v;
    for (std::size_t a = start; a <= end;) {
      const std::size_t b = std::min(text.find(',', a), end);
      const auto x = parse_double(text.substr(a, b - a));
      if (!x || !std::isfinite(*x)) return std::nullopt;
      v.push_back(*x);
      a = b + 1;
    }
    if (v.size() != 3 && v.size() != 6) return std::nullopt;
    RenderLight l;
    l.direction = {v[0], v[1], v[2]};
    if (std::hypot(v[0], v[1], v[2]) == 0.0) return std::nullopt;
    if (v.size() == 6) l.color = {v[3], v[4], v[5]};
    for (double c : l.color)
      if (c < 0.0 || c > 1.0) return std::nullopt;
    lights.push_back(l);
    start = end + 1;
  }
  if (lights.size() > kMaxRenderExtraLights) return std::nullopt;
  return lights;
}

std::optional<std::array<int, 2>> parse_script_size(std::string_view text) {
  const auto x = text.find('x');
  if (x == std::string_view::npos) return std::nullopt;
  const auto w = parse_int64(text.substr(0, x)), h = parse_int64(text.substr(x + 1));
  if (!w || !h || *w < 8 || *h < 8 || *w > 8192 || *h > 8192) return std::nullopt;
  return std::array<int, 2>{static_cast<int>(*w), static_cast<int>(*h)};
}

Script parse_script(const std::string& text, const std::string& source) { return Parser(source).run(text); }

Script load_script(const std::string& path) {
  const std::vector<std::byte> bytes = read_file_bytes(path);  // a folder or a FIFO is refused by name
  return parse_script(std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path);
}

}  // namespace tfwb::app::gui
