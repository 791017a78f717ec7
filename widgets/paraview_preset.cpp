#include "widgets/paraview_preset.h"

#include <algorithm>
#include <cmath>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/tf/optical_model.h"
#include "widgets/paraview_interpolation.h"
#include "widgets/rasterize.h"
#include "widgets/strict_json.h"

namespace tfwb {
namespace {

using json = nlohmann::json;
using ojson = nlohmann::ordered_json;

// A piecewise-linear function as (position, value) samples, positions non-decreasing; scalar
// functions keep their number in v[0].
struct Sample {
  double x = 0.0;
  Rgb v{0.0, 0.0, 0.0};
};
using Polyline = std::vector<Sample>;

Rgb lerp(const Rgb& a, const Rgb& b, double t) {
  return {a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])};
}
double max_difference(const Rgb& a, const Rgb& b) {
  return std::max({std::abs(a[0] - b[0]), std::abs(a[1] - b[1]), std::abs(a[2] - b[2])});
}
Rgb grey(double v) { return {v, v, v}; }

// Appends samples of f on (a, b] so that the polyline through them stays within `tolerance` of f:
// bisects while f deviates from the chord by more than half the tolerance at any of 16 probes
// (the other half is margin for between the probes), down to 2^-16 of the segment.
template <class F>
void append_refined(const F& f, double a, const Rgb& fa, double b, const Rgb& fb, double tolerance, Polyline& out,
                    int depth = 16) {
  constexpr int kProbes = 16;
  double worst = 0.0;
  for (int k = 1; k < kProbes && worst <= 0.5 * tolerance; ++k) {
    const double t = double(k) / kProbes;
    worst = std::max(worst, max_difference(f(a + t * (b - a)), lerp(fa, fb, t)));
  }
  if (worst <= 0.5 * tolerance || depth == 0) {
    out.push_back({b, fb});
    return;
  }
  const double m = 0.5 * (a + b);
  const Rgb fm = f(m);
  append_refined(f, a, fa, m, fm, tolerance, out, depth - 1);
  append_refined(f, m, fm, b, fb, tolerance, out, depth - 1);
}

// Value of a polyline at x; beyond its ends constant; at a step (equal positions) the later wins,
// like tfwb's channels.
Rgb value_at(const Polyline& p, double x) {
  const auto it = std::upper_bound(p.begin(), p.end(), x, [](double v, const Sample& s) { return v < s.x; });
  if (it == p.begin()) return p.front().v;
  if (it == p.end()) return p.back().v;
  const Sample &a = *(it - 1), &b = *it;
  return b.x > a.x ? lerp(a.v, b.v, (x - a.x) / (b.x - a.x)) : b.v;
}

// The polyline (positions in data units) as control points over the window: s = (x - lo) / (hi -
// lo), cut at s = 0 and 1 where it reaches beyond them.
std::vector<ControlPoint> to_control_points(const Polyline& data, const ValueWindow& w, bool scalar) {
  Polyline p;
  for (const Sample& d : data) p.push_back({(d.x - w.lo) / (w.hi - w.lo), d.v});
  Polyline cut;
  if (p.back().x <= 0.0) {
    cut.push_back({0.0, p.back().v});
  } else if (p.front().x >= 1.0) {
    cut.push_back({1.0, p.front().v});
  } else {
    if (p.front().x < 0.0) cut.push_back({0.0, value_at(p, 0.0)});
    for (const Sample& s : p)
      if (s.x >= 0.0 && s.x <= 1.0) cut.push_back(s);
    if (p.back().x > 1.0) cut.push_back({1.0, value_at(p, 1.0)});
  }
  std::vector<ControlPoint> points;
  double previous = 0.0;
  for (const Sample& s : cut) {
    ControlPoint c;
    c.s = std::max(previous, std::clamp(s.x, 0.0, 1.0));
    previous = c.s;
    for (int k = 0; k < 3; ++k) c.value[k] = std::clamp(s.v[scalar ? 0 : k], 0.0, 1.0);
    points.push_back(c);
  }
  return points;
}

// Drops samples while the polyline without them stays within `tolerance` of every dropped one.
Polyline simplified(const Polyline& p, double tolerance) {
  if (p.size() <= 2) return p;
  Polyline out{p.front()};
  std::size_t anchor = 0;
  auto fits = [&](std::size_t a, std::size_t b) {
    for (std::size_t k = a + 1; k < b; ++k) {
      const double t = p[b].x > p[a].x ? (p[k].x - p[a].x) / (p[b].x - p[a].x) : 1.0;
      if (max_difference(lerp(p[a].v, p[b].v, t), p[k].v) > tolerance) return false;
    }
    return true;
  };
  while (anchor + 1 < p.size()) {
    std::size_t end = anchor + 1;
    while (end + 1 < p.size() && fits(anchor, end + 1)) ++end;
    out.push_back(p[end]);
    anchor = end;
  }
  return out;
}

std::string format_number(double v) { return json(v).dump(); }

// ---- import ----------------------------------------------------------------------------------
struct PvPreset {
  std::string name;
  std::string space_name = "RGB";
  PvColorSpace space = PvColorSpace::rgb;
  bool hsv_wrap = false;  // ParaView applies presets without HSVWrap as 0
  bool log_scale = false;
  std::vector<PvColorNode> colors;
  std::vector<PvOpacityNode> opacities;
  std::string creator;
};

bool flag(const JsonNode& n) {  // ParaView writes flags as 0/1 integers or booleans
  if (n.value().is_boolean()) return n.boolean();
  return n.integer(0, 1) == 1;
}

std::vector<double> numbers_in_quadruples(const JsonNode& n, const char* what) {
  n.expect_array();
  if (n.size() == 0 || n.size() % 4 != 0)
    n.fail(std::string(what) + " must hold (x, ...) quadruples: " + std::to_string(n.size()) +
           " numbers is not a positive multiple of 4");
  std::vector<double> v;
  for (std::size_t i = 0; i < n.size(); ++i) v.push_back(n.at(i).number());
  return v;
}

std::string one_line(std::string s, std::size_t max_bytes) {
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  if (s.size() > max_bytes) {
    std::size_t cut = max_bytes;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;  // keep UTF-8 whole
    s.resize(cut);
  }
  return s;
}

PvPreset read_pv_preset(const JsonNode& n, std::vector<std::string>& notes) {
  if (!n.value().is_object()) n.fail("a ParaView preset is a JSON object, got " + json_type_phrase(n.value()));
  PvPreset p;
  if (n.has("Name")) p.name = n["Name"].string();
  if (n.has("IndexedColors"))
    n["IndexedColors"].fail("'" + p.name + "' is a categorical (indexed) colour map: its colours belong to "
                            "individual annotated values, which a continuous tfwb transfer function cannot hold");
  if (!n.has("RGBPoints") && !n.has("Points"))
    n.fail("'" + p.name + "' has neither RGBPoints (colour) nor Points (opacity)");
  for (const auto& [key, value] : n.value().items()) {
    (void)value;
    static const char* const handled[] = {"Name", "ColorSpace", "RGBPoints", "Points", "HSVWrap", "UseLogScale",
                                          "NanColor", "NanOpacity", "Creator", "License", "DefaultMap",
                                          "Comment", "Source", "Annotations"};
    if (std::none_of(std::begin(handled), std::end(handled), [&](const char* h) { return key == h; }))
      notes.push_back("ignored the ParaView member '" + key + "' (tfwb has no equivalent)");
  }
  if (n.has("Creator") && n["Creator"].value().is_string()) p.creator = n["Creator"].string();
  if (n.has("ColorSpace")) {
    const JsonNode cs = n["ColorSpace"];
    const std::string s = cs.string();
    std::string lower = s;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    p.space_name = s;
    if (lower == "rgb") p.space = PvColorSpace::rgb;
    else if (lower == "hsv") p.space = PvColorSpace::hsv;
    else if (lower == "lab") p.space = PvColorSpace::lab;
    else if (lower == "diverging") p.space = PvColorSpace::diverging;
    else if (lower == "step") p.space = PvColorSpace::step;
    else if (lower == "lab/ciede2000") {
      p.space = PvColorSpace::lab;
      notes.push_back("ColorSpace Lab/CIEDE2000 is approximated by plain CIELAB interpolation (ParaView's path "
                      "through Lab by equal CIEDE2000 steps differs from it by a few percent in the middle of "
                      "strongly coloured segments)");
    } else {
      cs.fail("unknown ColorSpace \"" + s + "\" (ParaView's are RGB, HSV, Lab, Diverging, Lab/CIEDE2000, Step)");
    }
  }
  if (n.has("HSVWrap")) p.hsv_wrap = flag(n["HSVWrap"]);
  if (n.has("UseLogScale")) p.log_scale = flag(n["UseLogScale"]);
  if (n.has("NanColor")) {
    const JsonNode c = n["NanColor"];
    c.expect_array();
    if (c.size() != 3 && c.size() != 4) c.fail("NanColor must hold 3 (or 4) numbers");
    for (std::size_t i = 0; i < c.size(); ++i) c.at(i).number(0.0, 1.0);
    notes.push_back("NanColor is not carried over: tfwb classifies no NaN voxels");
  }
  if (n.has("NanOpacity")) n["NanOpacity"].number(0.0, 1.0);
  if (n.has("Annotations")) notes.push_back("Annotations are not carried over (they label values for a legend)");
  if (n.has("RGBPoints")) {
    const JsonNode pts = n["RGBPoints"];
    const std::vector<double> v = numbers_in_quadruples(pts, "RGBPoints");
    for (std::size_t i = 0; i < v.size(); i += 4) {
      for (std::size_t k = 1; k < 4; ++k) pts.at(i + k).number(0.0, 1.0);
      p.colors.push_back({v[i], {v[i + 1], v[i + 2], v[i + 3]}});
    }
  }
  if (n.has("Points")) {
    const JsonNode pts = n["Points"];
    const std::vector<double> v = numbers_in_quadruples(pts, "Points");
    for (std::size_t i = 0; i < v.size(); i += 4) {
      for (std::size_t k = 1; k < 4; ++k) pts.at(i + k).number(0.0, 1.0);
      p.opacities.push_back({v[i], v[i + 1], v[i + 2], v[i + 3]});
    }
  }
  // ParaView sorts the nodes by x; equal positions are a step.
  const auto unsorted = [](const auto& nodes) {
    return !std::is_sorted(nodes.begin(), nodes.end(), [](const auto& a, const auto& b) { return a.x < b.x; });
  };
  if (unsorted(p.colors) || unsorted(p.opacities)) notes.push_back("the nodes were not sorted by x; sorted them as ParaView does");
  std::stable_sort(p.colors.begin(), p.colors.end(), [](const auto& a, const auto& b) { return a.x < b.x; });
  std::stable_sort(p.opacities.begin(), p.opacities.end(), [](const auto& a, const auto& b) { return a.x < b.x; });
  if (p.log_scale) {
    const bool positive = std::all_of(p.colors.begin(), p.colors.end(), [](const auto& c) { return c.x > 0.0; }) &&
                          std::all_of(p.opacities.begin(), p.opacities.end(), [](const auto& o) { return o.x > 0.0; });
    if (!positive) {
      notes.push_back("UseLogScale is set but some x is not positive: interpolating linearly, as ParaView does");
      p.log_scale = false;
    }
  }
  return p;
}

// Positions u in [0, 1] over the function's own range (in log10 x with log_scale; ParaView's
// normalization before it rescales a preset to the data range), then placed onto [lo, hi].
template <class Node>
std::vector<Node> rescaled(std::vector<Node> nodes, bool log_scale, const ValueWindow& w) {
  if (nodes.empty()) return nodes;
  if (nodes.size() == 1) {  // ParaView makes a single node two, at both ends
    nodes.push_back(nodes.front());
    nodes.front().x = w.lo, nodes.back().x = w.hi;
    return nodes;
  }
  auto pos = [&](double x) { return log_scale ? std::log10(x) : x; };
  const double a = pos(nodes.front().x), b = pos(nodes.back().x);
  for (Node& node : nodes) {
    const double u = b > a ? (pos(node.x) - a) / (b - a) : 0.0;
    node.x = u >= 1.0 ? w.hi : w.lo + u * (w.hi - w.lo);
  }
  return nodes;
}

Polyline color_polyline(const PvPreset& p) {
  Polyline out{{p.colors.front().x, p.colors.front().rgb}};
  for (std::size_t k = 0; k + 1 < p.colors.size(); ++k) {
    const PvColorNode &a = p.colors[k], &b = p.colors[k + 1];
    if (!(b.x > a.x) || (p.space == PvColorSpace::rgb && !p.log_scale)) {
      out.push_back({b.x, b.rgb});  // a step, or already linear
    } else if (p.space == PvColorSpace::step) {
      out.push_back({a.x, b.rgb});  // the right node's colour over the whole segment
      out.push_back({b.x, b.rgb});
    } else {
      auto f = [&](double x) {
        return pv_color_between(a.rgb, b.rgb, pv_segment_position(x, a.x, b.x, p.log_scale), p.space, p.hsv_wrap);
      };
      append_refined(f, a.x, a.rgb, b.x, b.rgb, kPvColorTolerance, out);
    }
  }
  return out;
}

Polyline opacity_polyline(const PvPreset& p, double l0_mm, double unit_mm) {
  // alpha_tfwb = 1 - (1 - alpha_pv)^(l0 / unit): the opacity of l0 from the opacity of one unit.
  const bool same_length = l0_mm == unit_mm;
  auto to_tfwb = [&](double a) { return same_length ? a : corrected_alpha(a, unit_mm, l0_mm); };
  Polyline out{{p.opacities.front().x, grey(to_tfwb(p.opacities.front().alpha))}};
  for (std::size_t k = 0; k + 1 < p.opacities.size(); ++k) {
    const PvOpacityNode &a = p.opacities[k], &b = p.opacities[k + 1];
    const Rgb fb = grey(to_tfwb(b.alpha));
    if (!(b.x > a.x)) {
      out.push_back({b.x, fb});
    } else if (a.sharpness > 0.99) {  // a step at the midpoint
      const double m = std::clamp(a.midpoint, 1e-5, 1.0 - 1e-5);
      const double xm = p.log_scale ? std::pow(10.0, std::log10(a.x) + m * (std::log10(b.x) - std::log10(a.x)))
                                    : a.x + m * (b.x - a.x);
      out.push_back({xm, grey(to_tfwb(a.alpha))});
      out.push_back({xm, fb});
      out.push_back({b.x, fb});
    } else if (a.sharpness < 0.01 && a.midpoint == 0.5 && same_length && !p.log_scale) {
      out.push_back({b.x, fb});  // already linear
    } else {
      auto f = [&](double x) { return grey(to_tfwb(pv_opacity_between(a, b, pv_segment_position(x, a.x, b.x, p.log_scale)))); };
      append_refined(f, a.x, grey(to_tfwb(a.alpha)), b.x, fb, kPvOpacityTolerance, out);
    }
  }
  return out;
}

const char* space_label(PvColorSpace s) {
  switch (s) {
    case PvColorSpace::rgb: return "RGB";
    case PvColorSpace::hsv: return "HSV";
    case PvColorSpace::lab: return "Lab";
    case PvColorSpace::diverging: return "Diverging";
    case PvColorSpace::step: return "Step";
  }
  return "RGB";
}

// ---- export ----------------------------------------------------------------------------------
Polyline polyline_of(const std::vector<ControlPoint>& points, Channel c) {
  Polyline p;
  for (const ControlPoint& cp : points) p.push_back({cp.s, cp.value});
  if (p.empty()) {
    const Rgb d = channel_default(c);
    p = {{0.0, d}, {1.0, d}};
  }
  // Both functions must span exactly [0, 1]: ParaView rescales each to the data range on its own.
  if (p.front().x > 0.0) p.insert(p.begin(), {0.0, p.front().v});
  if (p.back().x < 1.0) p.push_back({1.0, p.back().v});
  return p;
}

}  // namespace

bool looks_like_paraview_preset(const json& root) {
  auto one = [](const json& o) {
    return o.is_object() && (o.contains("RGBPoints") || o.contains("Points") || o.contains("IndexedColors"));
  };
  if (root.is_array()) return !root.empty() && std::all_of(root.begin(), root.end(), one);
  return one(root);
}

ParaViewImport import_paraview_preset(const std::string& text, const std::string& source,
                                      const ParaViewImportOptions& options) {
  if (!(options.l0_mm > 0.0) || !std::isfinite(options.l0_mm) || !(options.unit_distance_mm > 0.0) ||
      !std::isfinite(options.unit_distance_mm))
    throw Error(source, "", "the reference length l0 and ParaView's unit distance must be positive");
  if (options.window && !(options.window->hi > options.window->lo && std::isfinite(options.window->lo) &&
                          std::isfinite(options.window->hi)))
    throw Error(source, "", "the value window must be finite with hi > lo");
  if (options.rescale && !options.window) throw Error(source, "", "rescaling a ParaView preset needs a value window");

  const json root = parse_strict_json(text, source);
  const JsonNode top(root, "", source);
  std::vector<JsonNode> entries;
  if (root.is_array()) {
    if (root.empty()) top.fail("the file holds an empty list of presets");
    for (std::size_t i = 0; i < root.size(); ++i) entries.push_back(top.at(i));
  } else if (root.is_object()) {
    entries.push_back(top);
  } else {
    top.fail("a ParaView preset file is a JSON array of presets or one preset object, got " + json_type_phrase(root));
  }
  ParaViewImport result;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const json& e = entries[i].value();
    result.available.push_back(e.is_object() && e.contains("Name") && e["Name"].is_string()
                                   ? e["Name"].get<std::string>()
                                   : "(preset " + std::to_string(i + 1) + ")");
  }
  if (!options.name.empty()) {
    const auto it = std::find(result.available.begin(), result.available.end(), options.name);
    if (it == result.available.end()) {
      std::string list;
      for (std::size_t i = 0; i < result.available.size() && i < 20; ++i)
        list += (i ? ", '" : "'") + result.available[i] + "'";
      if (result.available.size() > 20) list += ", ...";
      throw Error(source, "", "no preset named '" + options.name + "' in this file; it holds " + list);
    }
    result.index = static_cast<std::size_t>(it - result.available.begin());
  }
  PvPreset pv = read_pv_preset(entries[result.index], result.notes);
  const std::string display_name = pv.name.empty() ? result.available[result.index] : pv.name;

  // The window: the user's, else the preset's range over both functions.
  double x_lo = HUGE_VAL, x_hi = -HUGE_VAL;
  for (const auto& c : pv.colors) x_lo = std::min(x_lo, c.x), x_hi = std::max(x_hi, c.x);
  for (const auto& o : pv.opacities) x_lo = std::min(x_lo, o.x), x_hi = std::max(x_hi, o.x);
  ValueWindow window{x_lo, x_hi};
  if (options.window) {
    window = *options.window;
  } else if (!(x_hi > x_lo) || !std::isfinite(x_hi - x_lo)) {
    throw Error(source, entries[result.index].position(),
                "the preset spans the single value " + format_number(x_lo) + "; give a value window for it");
  }
  if (options.rescale) {
    pv.colors = rescaled(pv.colors, pv.log_scale, window);
    pv.opacities = rescaled(pv.opacities, pv.log_scale, window);
    pv.log_scale = false;
  }

  TfDocument doc;
  doc.window = window;
  // The largest difference between tfwb's channels and ParaView's functions, measured densely
  // over the window (off the nodes themselves, where a step's side is a convention), for the notes.
  const auto measured = [&](auto&& difference) {
    constexpr int kSamples = 20011;
    double worst = 0.0;
    for (int i = 1; i < kSamples; ++i) {
      const double s = double(i) / kSamples;
      worst = std::max(worst, difference(s, window.lo + s * (window.hi - window.lo)));
    }
    return " (measured max deviation " + format_number(std::round(worst * 1e6) / 1e6) + ")";
  };
  if (!pv.colors.empty()) {
    const Polyline color = color_polyline(pv);
    doc.channels.color = to_control_points(color, window, false);
    if (pv.space != PvColorSpace::rgb || pv.log_scale)
      result.notes.push_back(std::string(space_label(pv.space)) + (pv.log_scale ? " (log-scale)" : "") +
                             " colour interpolation sampled into " + std::to_string(doc.channels.color.size()) +
                             " RGB points within " + format_number(kPvColorTolerance) + " per channel" +
                             measured([&](double s, double x) {
                               return max_difference(evaluate(doc.channels.color, Channel::color, s),
                                                     pv_color_at(pv.colors, x, pv.space, pv.hsv_wrap, pv.log_scale));
                             }));
  }
  if (!pv.opacities.empty()) {
    const Polyline opacity = opacity_polyline(pv, options.l0_mm, options.unit_distance_mm);
    doc.channels.opacity = to_control_points(opacity, window, true);
    const bool shaped = std::any_of(pv.opacities.begin(), pv.opacities.end() - 1,
                                    [](const PvOpacityNode& o) { return o.midpoint != 0.5 || o.sharpness != 0.0; });
    const bool converted = options.l0_mm != options.unit_distance_mm;
    if (shaped || converted || pv.log_scale) {
      std::string what = shaped ? "opacity midpoint/sharpness curves" : "opacity";
      if (converted)
        what += " converted from ParaView's unit distance " + format_number(options.unit_distance_mm) +
                " mm to tfwb's l0 = " + format_number(options.l0_mm) + " mm (alpha = 1 - (1 - alpha_pv)^" +
                format_number(options.l0_mm / options.unit_distance_mm) + ")";
      result.notes.push_back(what + " sampled into " + std::to_string(doc.channels.opacity.size()) + " points within " +
                             format_number(kPvOpacityTolerance) + measured([&](double s, double x) {
                               const double pv_alpha = pv_opacity_at(pv.opacities, x, pv.log_scale);
                               const double want = converted ? corrected_alpha(pv_alpha, options.unit_distance_mm, options.l0_mm)
                                                             : pv_alpha;
                               return std::abs(evaluate(doc.channels.opacity, Channel::opacity, s)[0] - want);
                             }));
    }
  } else {
    result.notes.push_back("the preset has no opacity Points: tfwb's opacity channel is left empty (transparent)");
  }
  if (pv.colors.empty()) result.notes.push_back("the preset has no RGBPoints: the colour channel is left empty (white)");
  if (const std::string p = document_problem(doc); !p.empty())
    throw Error(source, entries[result.index].position(), "the imported transfer function is invalid: " + p);

  result.preset.name = one_line(display_name.empty() ? "ParaView preset" : display_name, 200);
  std::string description = "Imported from the ParaView preset '" + display_name + "' (" + pv.space_name + " colour space";
  if (!pv.creator.empty()) description += ", by " + pv.creator;
  description += ")";
  result.preset.description = one_line(description, 1000);
  result.preset.document = std::move(doc);
  return result;
}

ParaViewImport load_paraview_preset(const std::filesystem::path& path, const ParaViewImportOptions& options) {
  const std::vector<std::byte> bytes = read_file_bytes(path);
  return import_paraview_preset(std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path.string(),
                                options);
}

ParaViewExport export_paraview_preset(const Preset& preset, const ParaViewExportOptions& options) {
  if (const PresetProblem problem = preset_problem(preset)) throw Error("", problem.path, problem.message);
  if (!(options.l0_mm > 0.0) || !std::isfinite(options.l0_mm) || !(options.unit_distance_mm > 0.0) ||
      !std::isfinite(options.unit_distance_mm))
    throw Error("", "", "the reference length l0 and ParaView's unit distance must be positive");
  const TfDocument& doc = preset.document;
  ParaViewExport result;
  ValueWindow window{0.0, 1.0};
  if (doc.window) {
    window = *doc.window;
  } else if (options.window) {
    window = *options.window;
  } else {
    result.notes.push_back("the preset has no value window: positions are s in [0, 1] (ParaView rescales a preset "
                           "to the data range when it applies it)");
  }

  // The 1D part: the colour and opacity channels, or the rasterized 1D table when 1D widgets
  // or faux shading take part in it (tfwb's table is linear between its entries).
  const bool has_1d_widgets = std::any_of(doc.widgets.begin(), doc.widgets.end(), [](const Widget& w) { return is_1d(w.shape); });
  Polyline color, opacity;
  if (has_1d_widgets || doc.faux_shading) {
    const TfTable1D table = rasterize_1d(doc, doc.resolution.entries_1d);
    for (std::size_t i = 0; i < table.size(); ++i) {
      const double s = double(i) / double(table.size() - 1);
      const TfSample& e = table.entries[i];
      color.push_back({s, {e.color[0], e.color[1], e.color[2]}});
      opacity.push_back({s, grey(e.alpha)});
    }
    color = simplified(color, 1.0 / 1024.0);
    opacity = simplified(opacity, 0.5 * kPvOpacityTolerance);
    result.notes.push_back(std::string("the 1D table (") + (has_1d_widgets ? "1D widgets" : "") +
                           (has_1d_widgets && doc.faux_shading ? " and " : "") + (doc.faux_shading ? "faux shading" : "") +
                           " included) was sampled into " + std::to_string(color.size()) + " colour and " +
                           std::to_string(opacity.size()) + " opacity points");
  } else {
    color = polyline_of(doc.channels.color, Channel::color);
    opacity = polyline_of(doc.channels.opacity, Channel::opacity);
  }
  // ParaView's alpha is per unit distance: alpha_pv = 1 - (1 - alpha_tfwb)^(unit / l0); the curve
  // between two tfwb points is no longer straight, so it is refined like an import.
  const bool same_length = options.l0_mm == options.unit_distance_mm;
  auto to_pv = [&](double a) { return same_length ? a : corrected_alpha(a, options.l0_mm, options.unit_distance_mm); };
  Polyline pv_opacity{{opacity.front().x, grey(to_pv(opacity.front().v[0]))}};
  for (std::size_t k = 0; k + 1 < opacity.size(); ++k) {
    const Sample &a = opacity[k], &b = opacity[k + 1];
    const Rgb fb = grey(to_pv(b.v[0]));
    if (same_length || !(b.x > a.x)) {
      pv_opacity.push_back({b.x, fb});
    } else {
      auto f = [&](double s) { return grey(to_pv(a.v[0] + (s - a.x) / (b.x - a.x) * (b.v[0] - a.v[0]))); };
      append_refined(f, a.x, grey(to_pv(a.v[0])), b.x, fb, kPvOpacityTolerance, pv_opacity);
    }
  }
  if (!same_length)
    result.notes.push_back("opacity converted from tfwb's l0 = " + format_number(options.l0_mm) +
                           " mm to ParaView's unit distance " + format_number(options.unit_distance_mm) + " mm");

  auto data_x = [&](double s) { return s >= 1.0 ? window.hi : window.lo + s * (window.hi - window.lo); };
  ojson rgb_points = ojson::array(), points = ojson::array();
  for (const Sample& c : color) {
    rgb_points.push_back(data_x(c.x));
    for (int k = 0; k < 3; ++k) rgb_points.push_back(std::clamp(c.v[k], 0.0, 1.0));
  }
  for (const Sample& o : pv_opacity) {
    points.push_back(data_x(o.x));
    points.push_back(std::clamp(o.v[0], 0.0, 1.0));
    points.push_back(0.5);
    points.push_back(0.0);
  }

  // What ParaView cannot hold.
  std::vector<std::string> lost;
  const auto n2d = std::count_if(doc.widgets.begin(), doc.widgets.end(), [](const Widget& w) { return !is_1d(w.shape); });
  if (n2d > 0) lost.push_back(std::to_string(n2d) + " 2D widget" + (n2d > 1 ? "s" : ""));
  if (!doc.paint.empty()) lost.push_back("the paint layer");
  if (!doc.channels.indirect.empty()) lost.push_back("the indirect (transport colour) channel");
  if (!doc.channels.shading.empty()) lost.push_back("the shading-weight channel");
  if (has_1d_widgets) lost.push_back("the 1D widgets' indirect and shading weights");
  lost.push_back("the render settings (mode, sampling, shading, lighting)");
  std::string lost_text;
  for (std::size_t i = 0; i < lost.size(); ++i) lost_text += (i ? (i + 1 == lost.size() ? " and " : ", ") : "") + lost[i];
  result.notes.push_back("not carried over to ParaView: " + lost_text);

  ojson entry = ojson::object();
  entry["Name"] = preset.name;
  entry["Creator"] = "tfwb";
  entry["Comment"] = one_line(preset.description + (preset.description.empty() ? "" : " ") +
                                  "(exported by tfwb; not carried over: " + lost_text + ")",
                              2000);
  entry["ColorSpace"] = "RGB";
  entry["RGBPoints"] = rgb_points;
  entry["Points"] = points;
  ojson file = ojson::array();
  file.push_back(entry);
  result.text = format_json(file);
  return result;
}

}  // namespace tfwb
