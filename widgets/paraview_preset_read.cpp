// Reading a ParaView preset object member by member, and sampling its colour and opacity
// functions into polylines (paraview_preset_read.h).
#include "widgets/paraview_preset_read.h"

#include <algorithm>
#include <cctype>
#include <iterator>

#include "classify/tf/optical_model.h"
#include "widgets/paraview_preset.h"

namespace tfwb::paraview_detail {
namespace {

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

}  // namespace

PvPreset read_pv_preset(const JsonNode& n, std::vector<std::string>& notes) {
  if (!n.value().is_object()) n.fail("a ParaView preset is a JSON object, got " + json_type_phrase(n.value()));
  PvPreset p;
  if (n.has("Name")) p.name = n["Name"].string();
  if (n.has("IndexedColors"))
    n["IndexedColors"].fail("'" + p.name + "' is a categorical (indexed) colour map: its colours belong to "
                            "individual annotated values, which a continuous tfwb transfer function cannot hold");
  if (!n.has("RGBPoints") && !n.has("Points"))
    n.fail("'" + p.name + "' has neither RGBPoints (colour) nor Points (opacity)");
  for (const auto& item : n.value().items()) {
    const std::string& key = item.key();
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
    if (lower == "rgb") p.space = PvColorSpace::Rgb;
    else if (lower == "hsv") p.space = PvColorSpace::Hsv;
    else if (lower == "lab") p.space = PvColorSpace::Lab;
    else if (lower == "diverging") p.space = PvColorSpace::Diverging;
    else if (lower == "step") p.space = PvColorSpace::Step;
    else if (lower == "lab/ciede2000") {
      p.space = PvColorSpace::Lab;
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

Polyline color_polyline(const PvPreset& p) {
  Polyline out{{p.colors.front().x, p.colors.front().rgb}};
  for (std::size_t k = 0; k + 1 < p.colors.size(); ++k) {
    const PvColorNode &a = p.colors[k], &b = p.colors[k + 1];
    if (!(b.x > a.x) || (p.space == PvColorSpace::Rgb && !p.log_scale)) {
      out.push_back({b.x, b.rgb});  // a step, or already linear
    } else if (p.space == PvColorSpace::Step) {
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
    case PvColorSpace::Rgb: return "RGB";
    case PvColorSpace::Hsv: return "HSV";
    case PvColorSpace::Lab: return "Lab";
    case PvColorSpace::Diverging: return "Diverging";
    case PvColorSpace::Step: return "Step";
  }
  return "RGB";
}

}  // namespace tfwb::paraview_detail
