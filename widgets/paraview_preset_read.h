#pragma once
// One ParaView preset as read from its JSON object (checked member by member, with notes on what
// tfwb approximates or drops), and its colour and opacity functions sampled into polylines in
// data units. Used by paraview_preset.cpp only.
#include <cmath>
#include <string>
#include <vector>

#include "widgets/paraview_interpolation.h"
#include "widgets/paraview_polyline.h"
#include "widgets/strict_json.h"

namespace tfwb::paraview_detail {

struct PvPreset {
  std::string name;
  std::string space_name = "RGB";
  PvColorSpace space = PvColorSpace::Rgb;
  bool hsv_wrap = false;  // ParaView applies presets without HSVWrap as 0
  bool log_scale = false;
  std::vector<PvColorNode> colors;
  std::vector<PvOpacityNode> opacities;
  std::string creator;
};

PvPreset read_pv_preset(const JsonNode& n, std::vector<std::string>& notes);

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

// The colour function within kPvColorTolerance (steps exact), in data units.
Polyline color_polyline(const PvPreset& p);
// The opacity function within kPvOpacityTolerance, converted from ParaView's unit distance to
// tfwb's l0, in data units.
Polyline opacity_polyline(const PvPreset& p, double l0_mm, double unit_mm);

const char* space_label(PvColorSpace s);

}  // namespace tfwb::paraview_detail
