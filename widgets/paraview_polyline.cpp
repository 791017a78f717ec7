// Evaluating, simplifying and placing onto control points the piecewise-linear functions of
// paraview_polyline.h.
#include "widgets/paraview_polyline.h"

namespace tfwb::paraview_detail {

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

}  // namespace tfwb::paraview_detail
