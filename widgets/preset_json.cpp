#include "widgets/preset_json.h"

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <set>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "widgets/base64.h"
#include "widgets/preset_shape_json.h"
#include "widgets/strict_json.h"

namespace tfwb {
namespace {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

constexpr const char* kPaintEncoding = "base64-float32le";
constexpr std::size_t kFloatsPerCell = 8;
constexpr std::size_t kMaxNameBytes = 200;
constexpr std::size_t kMaxDescriptionBytes = 1000;

// ---- float32 little endian ----------------------------------------------------------------
void put_float_le(std::vector<std::uint8_t>& out, float f) {
  const auto u = std::bit_cast<std::uint32_t>(f);
  for (int k = 0; k < 4; ++k) out.push_back(std::uint8_t(u >> (8 * k)));
}
float get_float_le(const std::uint8_t* p) {
  const std::uint32_t u = std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) |
                          (std::uint32_t(p[3]) << 24);
  return std::bit_cast<float>(u);
}

std::array<float, kFloatsPerCell> cell_floats(const PaintCell& c) {
  return {c.color[0], c.color[1], c.color[2], c.alpha, c.indirect[0], c.indirect[1], c.indirect[2], c.shading};
}
constexpr const char* kCellFloatNames[kFloatsPerCell] = {"color r", "color g",    "color b",    "alpha",
                                                          "indirect r", "indirect g", "indirect b", "shading"};

// ---- names of enumerations ------------------------------------------------------------------
RenderMode mode_from(const std::string& s) { return parse_mode(s).value_or(RenderMode::Preint); }
Lighting lighting_from(const std::string& s) {
  if (s == "shadows") return Lighting::Shadows;
  if (s == "translucent") return Lighting::Translucent;
  return Lighting::None;
}

std::string format_number(double v) { return json(v).dump(); }

// ---- the checks that need no JSON text --------------------------------------------------------
bool has_control_character(const std::string& s) {
  for (unsigned char c : s)
    if (c < 0x20 || c == 0x7f) return true;
  return false;
}

PresetProblem range_problem(const std::string& path, const char* what, double v, double lo, double hi) {
  if (!std::isfinite(v)) return {path, std::string(what) + " is not a finite number"};
  if (v < lo || v > hi)
    return {path, std::string(what) + " = " + format_number(v) + " is outside [" + format_number(lo) + ", " +
                      format_number(hi) + "]"};
  return {};
}

// widget_problem() names the parameter in quotes ('g_lo', 'color[1]'): its place in the file.
std::string widget_field_path(const std::string& widget_path, const std::string& message) {
  const auto a = message.find('\'');
  const auto b = a == std::string::npos ? a : message.find('\'', a + 1);
  if (b == std::string::npos) return widget_path;
  const std::string name = message.substr(a + 1, b - a - 1);
  for (const char* vec : {"color", "indirect"}) {
    const std::string prefix = std::string(vec) + "[";
    if (name.rfind(prefix, 0) == 0 && name.size() == prefix.size() + 2)
      return widget_path + "/style/" + vec + "/" + name.substr(prefix.size(), 1);
  }
  if (name == "opacity" || name == "shading") return widget_path + "/style/" + name;
  return widget_path + "/shape/" + name;
}

PresetProblem render_problem(const RenderSettings& r) {
  if (auto p = range_problem("/render/slices_per_voxel", "slices_per_voxel", r.slices_per_voxel, 0.01, 64.0)) return p;
  const double len = std::hypot(r.light_direction[0], r.light_direction[1], r.light_direction[2]);
  for (int k = 0; k < 3; ++k)
    if (!std::isfinite(r.light_direction[k]))
      return {"/render/light_direction/" + std::to_string(k), "light_direction is not a finite number"};
  if (!(std::abs(len - 1.0) <= 1e-9))
    return {"/render/light_direction", "light_direction must be a unit vector (its length is " + format_number(len) + ")"};
  for (int k = 0; k < 3; ++k)
    if (auto p = range_problem("/render/light_color/" + std::to_string(k), "light_color", r.light_color[k], 0.0, 1.0)) return p;
  if (r.extra_lights.size() > kMaxRenderExtraLights)
    return {"/render/extra_lights", "extra_lights holds " + std::to_string(r.extra_lights.size()) + " lights, at most " +
                                        std::to_string(kMaxRenderExtraLights)};
  for (std::size_t i = 0; i < r.extra_lights.size(); ++i) {
    const std::string at = "/render/extra_lights/" + std::to_string(i);
    const RenderLight& l = r.extra_lights[i];
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(l.direction[k])) return {at + "/direction/" + std::to_string(k), "direction is not a finite number"};
    const double n = std::hypot(l.direction[0], l.direction[1], l.direction[2]);
    if (!(std::abs(n - 1.0) <= 1e-9)) return {at + "/direction", "direction must be a unit vector (its length is " + format_number(n) + ")"};
    for (int k = 0; k < 3; ++k)
      if (auto p = range_problem(at + "/color/" + std::to_string(k), "color", l.color[k], 0.0, 1.0)) return p;
  }
  if (auto p = range_problem("/render/blur_angle_deg", "blur_angle_deg", r.blur_angle_deg, 0.0, 90.0)) return p;
  if (auto p = range_problem("/render/phase_g", "phase_g", r.phase_g, -0.99, 0.99)) return p;
  for (int k = 0; k < 4; ++k)
    if (auto p = range_problem("/render/background/" + std::to_string(k), "background", r.background[k], 0.0, 1.0)) return p;
  if (auto p = range_problem("/render/iso_value", "iso_value", r.iso_value, 0.0, 1.0)) return p;
  return {};
}

PresetProblem channels_problem(const TfChannels1D& channels) {
  for (Channel c : kAllChannels) {
    const std::vector<ControlPoint>& points = channels.points(c);
    const std::string base = std::string("/channels/") + channel_name(c);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const ControlPoint& p = points[i];
      const std::string at = base + "/" + std::to_string(i);
      if (auto q = range_problem(at + "/0", "control point position s", p.s, 0.0, 1.0)) return q;
      const int values = is_scalar(c) ? 1 : 3;
      for (int k = 0; k < values; ++k)
        if (auto q = range_problem(at + "/" + std::to_string(k + 1), "control point value", p.value[k], 0.0, 1.0)) return q;
      if (is_scalar(c) && (p.value[1] != p.value[0] || p.value[2] != p.value[0]))
        return {at + "/1", std::string("a ") + channel_name(c) + " point keeps one number (value = {v, v, v})"};
      if (i > 0 && p.s < points[i - 1].s)
        return {at + "/0", "control points must be sorted by position: s = " + format_number(p.s) +
                               " comes after s = " + format_number(points[i - 1].s)};
    }
    if (std::string p = channel_problem(points, c); !p.empty()) return {base, p};  // backstop
  }
  return {};
}

PresetProblem widgets_problem(const std::vector<Widget>& widgets) {
  std::set<WidgetId> ids;
  for (std::size_t i = 0; i < widgets.size(); ++i) {
    const Widget& w = widgets[i];
    const std::string at = "/widgets/" + std::to_string(i);
    if (w.id == 0) return {at + "/id", "widget id 0 is reserved; ids start at 1"};
    if (!ids.insert(w.id).second) return {at + "/id", "widget id " + std::to_string(w.id) + " is used twice"};
    if (std::string p = widget_problem(w); !p.empty()) return {widget_field_path(at, p), p};
    if (w.name.size() > kMaxWidgetNameBytes || has_control_character(w.name))
      return {at + "/name", "a widget's name must be one line of at most " + std::to_string(kMaxWidgetNameBytes) + " bytes"};
  }
  return {};
}

PresetProblem paint_problem(const PaintLayer& paint) {
  if (paint.width == 0 && paint.height == 0 && paint.cells.empty()) return {};
  for (auto [name, n] : {std::pair{"width", paint.width}, std::pair{"height", paint.height}})
    if (n < kMinTableSize || n > kMaxTableSize)
      return {std::string("/paint/") + name, std::string("paint layer ") + name + " " + std::to_string(n) +
                                                  " is outside [2, 4096]"};
  if (paint.cells.size() != paint.width * paint.height)
    return {"/paint/cells", "the paint layer holds " + std::to_string(paint.cells.size()) + " cells, not width x height = " +
                                std::to_string(paint.width * paint.height)};
  for (std::size_t k = 0; k < paint.cells.size(); ++k) {
    const auto f = cell_floats(paint.cells[k]);
    for (std::size_t c = 0; c < kFloatsPerCell; ++c)
      if (!(f[c] >= 0.f && f[c] <= 1.f))
        return {"/paint/cells", "paint cell (" + std::to_string(k % paint.width) + ", " + std::to_string(k / paint.width) +
                                    ") " + kCellFloatNames[c] +
                                    (std::isfinite(f[c]) ? " = " + format_number(f[c]) + " is outside [0, 1]"
                                                         : " is not a finite number")};
  }
  return {};
}

// ---- writing -------------------------------------------------------------------------------
ojson rgb_json(const Rgb& c) { return ojson::array({c[0], c[1], c[2]}); }

ojson to_json(const Preset& preset) {
  const TfDocument& d = preset.document;
  ojson root = ojson::object();
  root["format"] = kPresetFormat;
  root["version"] = kPresetVersion;
  root["name"] = preset.name;
  root["description"] = preset.description;
  root["window"] = d.window ? ojson{{"lo", d.window->lo}, {"hi", d.window->hi}} : ojson(nullptr);
  root["resolution"] = ojson{{"entries_1d", d.resolution.entries_1d},
                             {"value_bins", d.resolution.value_bins},
                             {"gradient_bins", d.resolution.gradient_bins}};
  root["faux_shading"] = d.faux_shading;
  const RenderSettings& r = d.render;
  ojson render = ojson::object();
  render["mode"] = mode_name(r.mode);
  render["slices_per_voxel"] = r.slices_per_voxel;
  render["shading"] = r.shading;
  render["surface_scalar"] = r.surface_scalar;
  render["light_direction"] = ojson::array({r.light_direction[0], r.light_direction[1], r.light_direction[2]});
  render["light_color"] = ojson::array({r.light_color[0], r.light_color[1], r.light_color[2]});
  ojson extra = ojson::array();
  for (const RenderLight& l : r.extra_lights)
    extra.push_back(ojson{{"direction", ojson::array({l.direction[0], l.direction[1], l.direction[2]})},
                          {"color", ojson::array({l.color[0], l.color[1], l.color[2]})}});
  render["extra_lights"] = extra;
  render["lighting"] = lighting_name(r.lighting);
  render["blur_angle_deg"] = r.blur_angle_deg;
  render["phase_g"] = r.phase_g;
  render["background"] = ojson::array({r.background[0], r.background[1], r.background[2], r.background[3]});
  render["iso_value"] = r.iso_value;
  render["filter"] = filter_name(r.filter);
  root["render"] = render;
  ojson channels = ojson::object();
  for (Channel c : kAllChannels) {
    ojson points = ojson::array();
    for (const ControlPoint& p : d.channels.points(c))
      points.push_back(is_scalar(c) ? ojson::array({p.s, p.value[0]}) : ojson::array({p.s, p.value[0], p.value[1], p.value[2]}));
    channels[channel_name(c)] = points;
  }
  root["channels"] = channels;
  ojson widgets = ojson::array();
  for (const Widget& w : d.widgets) {
    const ojson shape = shape_to_json(w.shape);
    ojson style = ojson::object();
    style["color"] = rgb_json(w.style.color);
    style["opacity"] = w.style.opacity;
    style["indirect"] = rgb_json(w.style.indirect);
    style["shading"] = w.style.shading;
    style["use_color_map"] = w.style.use_color_map;
    ojson widget = ojson::object();
    widget["id"] = w.id;
    widget["shape"] = shape;
    widget["style"] = style;
    if (!w.name.empty()) widget["name"] = w.name;
    widgets.push_back(widget);
  }
  root["widgets"] = widgets;
  // Written only for a volume axis: presets over g keep the bytes they always had.
  if (!d.y_axis.is_gradient())
    root["y_axis"] = ojson{{"volume", d.y_axis.volume}, {"range", ojson::array({d.y_axis.range.lo, d.y_axis.range.hi})}};
  if (d.paint.empty()) {
    root["paint"] = nullptr;
  } else {
    ojson paint = ojson::object();
    paint["width"] = d.paint.width;
    paint["height"] = d.paint.height;
    paint["encoding"] = kPaintEncoding;
    paint["cells"] = encode_paint_cells(d.paint);
    root["paint"] = paint;
  }
  return root;
}

// ---- reading -------------------------------------------------------------------------------
// "gradient_magnitude", or {"volume": FILE NAME, "range": [lo, hi]} (checked by preset_problem).
TfYAxis read_y_axis(const JsonNode& n) {
  if (n.value().is_string()) {
    n.choice({"gradient_magnitude"});
    return {};
  }
  n.expect_object({"volume", "range"});
  TfYAxis axis;
  axis.volume = n["volume"].string();
  if (axis.volume.empty()) n["volume"].fail("the y volume's name must not be empty (leave out y_axis for g)");
  const JsonNode range = n["range"];
  range.expect_array(2);
  axis.range = {range.at(0).number(), range.at(1).number()};
  return axis;
}

Rgb read_rgb(const JsonNode& n) {
  n.expect_array(3);
  return {n.at(0).number(), n.at(1).number(), n.at(2).number()};
}

std::vector<ControlPoint> read_channel(const JsonNode& n, Channel c) {
  n.expect_array();
  std::vector<ControlPoint> points;
  points.reserve(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const JsonNode p = n.at(i);
    if (is_scalar(c)) {
      p.expect_array(2);
      const double v = p.at(1).number();
      points.push_back({p.at(0).number(), {v, v, v}});
    } else {
      p.expect_array(4);
      points.push_back({p.at(0).number(), {p.at(1).number(), p.at(2).number(), p.at(3).number()}});
    }
  }
  return points;
}

Widget read_widget(const JsonNode& n) {
  n.expect_object({"id", "shape", "style"}, {"name"});
  Widget w;
  if (n.has("name")) w.name = n["name"].string();
  w.id = static_cast<WidgetId>(n["id"].integer(1, 0xffffffffu));
  w.shape = shape_from_json(n["shape"]);
  const JsonNode style = n["style"];
  style.expect_object({"color", "opacity", "indirect", "shading", "use_color_map"});
  w.style.color = read_rgb(style["color"]);
  w.style.opacity = style["opacity"].number();
  w.style.indirect = read_rgb(style["indirect"]);
  w.style.shading = style["shading"].number();
  w.style.use_color_map = style["use_color_map"].boolean();
  return w;
}

PaintLayer read_paint(const JsonNode& n) {
  PaintLayer layer;
  if (n.is_null()) return layer;
  n.expect_object({"width", "height", "encoding", "cells"});
  layer.width = n["width"].integer(kMinTableSize, kMaxTableSize);
  layer.height = n["height"].integer(kMinTableSize, kMaxTableSize);
  n["encoding"].choice({kPaintEncoding});
  const JsonNode cells = n["cells"];
  const std::vector<std::uint8_t> bytes = base64_decode(cells.string(), cells);
  const std::size_t expected = layer.width * layer.height * kFloatsPerCell * 4;
  if (bytes.size() != expected)
    cells.fail("the paint cells decode to " + std::to_string(bytes.size()) + " bytes, but a " +
               std::to_string(layer.width) + " x " + std::to_string(layer.height) + " layer needs " +
               std::to_string(expected) + " (8 float32 per cell)");
  layer.cells.resize(layer.width * layer.height);
  const std::uint8_t* p = bytes.data();
  for (PaintCell& c : layer.cells) {
    float f[kFloatsPerCell];
    for (float& x : f) x = get_float_le(p), p += 4;
    c.color = {f[0], f[1], f[2]};
    c.alpha = f[3];
    c.indirect = {f[4], f[5], f[6]};
    c.shading = f[7];
  }
  return layer;
}

// A non-zero direction, made unit (as sanitized(): a unit vector stays bit-exact).
std::array<double, 3> read_direction(const JsonNode& node, const char* name) {
  std::array<double, 3> d = read_rgb(node);
  const double len = std::hypot(d[0], d[1], d[2]);
  if (!(len > 0.0) || !std::isfinite(len)) node.fail(std::string(name) + " must be a non-zero vector of finite length");
  if (std::abs(len - 1.0) > 1e-12)
    for (double& v : d) v /= len;
  return d;
}

RenderSettings read_render(const JsonNode& n) {
  // surface_scalar, filter and extra_lights came later: a preset without them is one made with
  // the surface scalar on, trilinear reconstruction and the key light alone.
  n.expect_object({"mode", "slices_per_voxel", "shading", "light_direction", "light_color", "lighting",
                   "blur_angle_deg", "phase_g", "background", "iso_value"},
                  {"surface_scalar", "filter", "extra_lights"});
  RenderSettings r;
  r.mode = mode_from(n["mode"].choice(kRenderModeNames));
  r.slices_per_voxel = n["slices_per_voxel"].number();
  r.shading = n["shading"].boolean();
  if (n.has("surface_scalar")) r.surface_scalar = n["surface_scalar"].boolean();
  r.light_direction = read_direction(n["light_direction"], "light_direction");
  r.light_color = read_rgb(n["light_color"]);
  if (n.has("extra_lights")) {
    const JsonNode lights = n["extra_lights"];
    lights.expect_array();
    const std::size_t count = lights.size();
    if (count > kMaxRenderExtraLights)
      lights.fail("extra_lights holds " + std::to_string(count) + " lights, at most " + std::to_string(kMaxRenderExtraLights));
    for (std::size_t i = 0; i < count; ++i) {
      const JsonNode l = lights.at(i);
      l.expect_object({"direction", "color"});
      r.extra_lights.push_back({read_direction(l["direction"], "direction"), read_rgb(l["color"])});
    }
  }
  r.lighting = lighting_from(n["lighting"].choice({"none", "shadows", "translucent"}));
  r.blur_angle_deg = n["blur_angle_deg"].number();
  r.phase_g = n["phase_g"].number();
  const JsonNode bg = n["background"];
  bg.expect_array(4);
  r.background = {bg.at(0).number(), bg.at(1).number(), bg.at(2).number(), bg.at(3).number()};
  r.iso_value = n["iso_value"].number();
  if (n.has("filter")) r.filter = parse_filter(n["filter"].choice(kReconstructionFilterNames)).value_or(r.filter);
  return r;
}

Preset read_preset(const JsonNode& root) {
  if (!root.value().is_object()) root.fail("a tfwb preset is a JSON object, got " + json_type_phrase(root.value()));
  if (!root.has("format")) root.expect_object({"format"});  // "the required field 'format' is missing"
  const JsonNode format = root["format"];
  if (format.string() != kPresetFormat)
    format.fail("\"" + format.string() + "\" is not a tfwb preset (expected \"format\": \"tfwb-preset\")");
  if (!root.has("version")) root.expect_object({"format", "version"});
  const std::uint64_t version = root["version"].integer(0, ~std::uint64_t(0));
  if (version != kPresetVersion)
    root["version"].fail("preset version " + std::to_string(version) + " is not supported (this tfwb reads version " +
                         std::to_string(kPresetVersion) + ")");
  root.expect_object({"format", "version", "name", "description", "window", "resolution", "faux_shading", "render",
                      "channels", "widgets", "paint"},
                     {"y_axis"});
  Preset preset;
  TfDocument& d = preset.document;
  preset.name = root["name"].string();
  preset.description = root["description"].string();
  if (const JsonNode w = root["window"]; !w.is_null()) {
    w.expect_object({"lo", "hi"});
    d.window = ValueWindow{w["lo"].number(), w["hi"].number()};
  }
  const JsonNode res = root["resolution"];
  res.expect_object({"entries_1d", "value_bins", "gradient_bins"});
  d.resolution.entries_1d = res["entries_1d"].integer(kMinTableSize, kMaxTableSize);
  d.resolution.value_bins = res["value_bins"].integer(kMinTableSize, kMaxTableSize);
  d.resolution.gradient_bins = res["gradient_bins"].integer(kMinTableSize, kMaxTableSize);
  d.faux_shading = root["faux_shading"].boolean();
  d.render = read_render(root["render"]);
  const JsonNode channels = root["channels"];
  channels.expect_object({"color", "opacity", "indirect", "shading"});
  for (Channel c : kAllChannels) d.channels.points(c) = read_channel(channels[channel_name(c)], c);
  const JsonNode widgets = root["widgets"];
  widgets.expect_array();
  for (std::size_t i = 0; i < widgets.size(); ++i) d.widgets.push_back(read_widget(widgets.at(i)));
  d.paint = read_paint(root["paint"]);
  if (root.has("y_axis")) d.y_axis = read_y_axis(root["y_axis"]);
  return preset;
}

}  // namespace

std::string encode_paint_cells(const PaintLayer& layer) {
  std::vector<std::uint8_t> bytes;
  bytes.reserve(layer.cells.size() * kFloatsPerCell * 4);
  for (const PaintCell& c : layer.cells)
    for (float f : cell_floats(c)) put_float_le(bytes, f);
  return base64_encode(bytes);
}

PresetProblem preset_problem(const Preset& preset) {
  if (preset.name.empty()) return {"/name", "the preset needs a name"};
  if (preset.name.size() > kMaxNameBytes || has_control_character(preset.name))
    return {"/name", "the name must be one line of at most " + std::to_string(kMaxNameBytes) + " bytes"};
  if (preset.description.size() > kMaxDescriptionBytes || has_control_character(preset.description))
    return {"/description", "the description must be one line of at most " + std::to_string(kMaxDescriptionBytes) + " bytes"};
  const TfDocument& d = preset.document;
  if (d.window) {
    if (auto p = range_problem("/window/lo", "window lo", d.window->lo, -HUGE_VAL, HUGE_VAL)) return p;
    if (auto p = range_problem("/window/hi", "window hi", d.window->hi, -HUGE_VAL, HUGE_VAL)) return p;
    if (!(d.window->hi > d.window->lo)) return {"/window/hi", "the window needs hi > lo"};
    if (!std::isfinite(d.window->hi - d.window->lo)) return {"/window/hi", "the window's width hi - lo overflows"};
  }
  if (!d.y_axis.is_gradient()) {
    if (has_control_character(d.y_axis.volume)) return {"/y_axis/volume", "the y volume's name must be one line"};
    if (!(std::isfinite(d.y_axis.range.lo) && std::isfinite(d.y_axis.range.hi) && d.y_axis.range.hi > d.y_axis.range.lo))
      return {"/y_axis/range", "the y range needs finite lo < hi"};
  }
  const TableResolution& r = d.resolution;
  for (auto [name, n] : {std::pair{"entries_1d", r.entries_1d}, std::pair{"value_bins", r.value_bins},
                         std::pair{"gradient_bins", r.gradient_bins}})
    if (n < kMinTableSize || n > kMaxTableSize)
      return {std::string("/resolution/") + name, std::string(name) + " " + std::to_string(n) + " is outside [2, 4096]"};
  if (auto p = render_problem(d.render)) return p;
  if (auto p = channels_problem(d.channels)) return p;
  if (auto p = widgets_problem(d.widgets)) return p;
  if (auto p = paint_problem(d.paint)) return p;
  TfDocument saved = d;  // backstop: the document model's own consistency check
  saved.selection.clear();
  if (std::string p = document_problem(saved); !p.empty()) return {"", p};
  return {};
}

std::string preset_to_json(const Preset& preset, const std::string& source) {
  Preset p = preset;
  p.document.selection.clear();
  auto& dir = p.document.render.light_direction;
  const double len = std::hypot(dir[0], dir[1], dir[2]);
  if (std::isfinite(len) && len > 0.0 && std::abs(len - 1.0) > 1e-12)
    for (double& v : dir) v /= len;
  if (const PresetProblem problem = preset_problem(p))
    throw Error(source, problem.path, "cannot save this preset: " + problem.message);
  return format_json(to_json(p));
}

Preset preset_from_json(const std::string& text, const std::string& source) {
  const json root = parse_strict_json(text, source);
  Preset preset = read_preset(JsonNode(root, "", source));
  if (const PresetProblem problem = preset_problem(preset)) throw Error(source, problem.path, problem.message);
  return preset;
}

bool looks_like_tfwb_preset(const json& root) { return root.is_object() && root.contains("format"); }

Preset load_preset(const std::filesystem::path& path) {
  const std::vector<std::byte> bytes = read_file_bytes(path);
  return preset_from_json(std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path.string());
}

void save_preset(const std::filesystem::path& path, const Preset& preset) {
  write_file_atomic(path, preset_to_json(preset, path.string()));
}

}  // namespace tfwb
