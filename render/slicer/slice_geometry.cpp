#include "render/slicer/slice_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tfwb {
namespace {

std::array<glm::dvec3, 8> box_corners(const glm::dvec3& extent) {
  const glm::dvec3 h = 0.5 * extent;
  std::array<glm::dvec3, 8> c;
  for (int i = 0; i < 8; ++i) c[i] = {(i & 1) ? h.x : -h.x, (i & 2) ? h.y : -h.y, (i & 4) ? h.z : -h.z};
  return c;
}

// The 12 edges of the box as corner index pairs (corners differ in one bit).
constexpr std::array<std::array<int, 2>, 12> kEdges{{{0, 1}, {2, 3}, {4, 5}, {6, 7}, {0, 2}, {1, 3},
                                                      {4, 6}, {5, 7}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}};

}  // namespace

glm::dvec2 box_depth_range(const glm::dvec3& extent_mm, const glm::dvec3& axis) {
  // The box is centred at the origin, so the range is symmetric.
  const double r = 0.5 * (std::abs(axis.x) * extent_mm.x + std::abs(axis.y) * extent_mm.y + std::abs(axis.z) * extent_mm.z);
  return {-r, r};
}

std::vector<glm::dvec3> box_plane_polygon(const glm::dvec3& extent_mm, const glm::dvec3& axis, double depth) {
  const auto corners = box_corners(extent_mm);
  std::vector<glm::dvec3> points;
  const double eps = 1e-12 * glm::length(extent_mm);
  for (const auto& [a, b] : kEdges) {
    const double da = glm::dot(corners[a], axis) - depth, db = glm::dot(corners[b], axis) - depth;
    if ((da > 0 && db > 0) || (da < 0 && db < 0)) continue;
    glm::dvec3 p;
    if (da == db) continue;  // edge lies in the plane: its end points come from the other edges
    p = corners[a] + (da / (da - db)) * (corners[b] - corners[a]);
    const bool duplicate =
        std::any_of(points.begin(), points.end(), [&](const glm::dvec3& q) { return glm::length(q - p) <= eps; });
    if (!duplicate) points.push_back(p);
  }
  if (points.size() < 3) return {};
  // Order the points by angle around their centroid, in a basis of the plane.
  glm::dvec3 centre(0.0);
  for (const auto& p : points) centre += p;
  centre /= static_cast<double>(points.size());
  const glm::dvec3 helper = std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(axis, helper));
  const glm::dvec3 v = glm::cross(axis, u);
  std::sort(points.begin(), points.end(), [&](const glm::dvec3& p, const glm::dvec3& q) {
    return std::atan2(glm::dot(p - centre, v), glm::dot(p - centre, u)) <
           std::atan2(glm::dot(q - centre, v), glm::dot(q - centre, u));
  });
  return points;
}

SliceStack view_aligned_slices(const glm::dvec3& extent_mm, const glm::dvec3& axis, double spacing_mm) {
  if (!(spacing_mm > 0.0) || !std::isfinite(spacing_mm)) throw std::invalid_argument("slice spacing must be positive");
  const glm::dvec2 range = box_depth_range(extent_mm, axis);
  const double count = (range.y - range.x) / spacing_mm;
  if (count > 100000.0) throw std::invalid_argument("more than 100000 slices; use a larger slice spacing");
  SliceStack stack;
  stack.axis = axis;
  stack.spacing_mm = spacing_mm;
  for (int k = 0;; ++k) {
    const double d = range.x + (k + 0.5) * spacing_mm;
    if (d >= range.y) break;
    auto polygon = box_plane_polygon(extent_mm, axis, d);
    if (polygon.empty()) continue;
    stack.depths.push_back(d);
    stack.polygons.push_back(std::move(polygon));
  }
  // A box no deeper along the axis than half the spacing holds no d_min + spacing/2: one slice
  // at its middle, whose cell is the whole depth range, so every ray through the box gets its
  // slab (the shader clips it to the ray's box interval: its length is what the ray crosses).
  if (stack.depths.empty() && range.y > range.x) {
    auto polygon = box_plane_polygon(extent_mm, axis, 0.5 * (range.x + range.y));
    if (!polygon.empty()) {
      stack.depths.push_back(0.5 * (range.x + range.y));
      stack.polygons.push_back(std::move(polygon));
    }
  }
  return stack;
}

namespace {

// Convex hull of 2D points (Andrew's monotone chain), counter-clockwise, no repeated points.
std::vector<glm::dvec2> convex_hull(std::vector<glm::dvec2> p) {
  std::sort(p.begin(), p.end(), [](const glm::dvec2& a, const glm::dvec2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (p.size() < 3) return p;
  auto cross = [](const glm::dvec2& o, const glm::dvec2& a, const glm::dvec2& b) {
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
  };
  std::vector<glm::dvec2> hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);
  return hull;
}

}  // namespace

namespace {

// The corners of an axis-aligned box, corner i having bit 0/1/2 set for the high x/y/z face.
std::array<glm::dvec3, 8> box_corners(const Box& box) {
  std::array<glm::dvec3, 8> c;
  for (int i = 0; i < 8; ++i)
    c[i] = {(i & 1) ? box.hi.x : box.lo.x, (i & 2) ? box.hi.y : box.lo.y, (i & 4) ? box.hi.z : box.lo.z};
  return c;
}

// The points where the plane dot(p, axis) = depth cuts the box's edges (unordered, maybe repeated).
void append_plane_cut(const std::array<glm::dvec3, 8>& corners, const std::array<double, 8>& corner_depths, double depth,
                      std::vector<glm::dvec3>& points) {
  for (const auto& [a, b] : kEdges) {
    const double da = corner_depths[a] - depth, db = corner_depths[b] - depth;
    if ((da > 0 && db > 0) || (da < 0 && db < 0) || da == db) continue;
    points.push_back(corners[a] + (da / (da - db)) * (corners[b] - corners[a]));
  }
}

// The depth cell [lo, hi] of slice k: half a spacing to either side, the extreme slices' cells
// reaching to the box's depth range.
glm::dvec2 cell_bounds(const SliceStack& stack, std::size_t k, const glm::dvec2& range) {
  const double d = stack.depths[k], half = 0.5 * stack.spacing_mm;
  return {k == 0 ? range.x : std::max(range.x, d - half), k + 1 == stack.depths.size() ? range.y : std::min(range.y, d + half)};
}

}  // namespace

std::vector<glm::dvec3> box_cell_cover_polygon(const Box& box, const CameraFrame& frame, const glm::dvec3& axis,
                                               double depth, double cell_lo, double cell_hi, double margin_mm) {
  const auto corners = box_corners(box);
  std::array<double, 8> corner_depths{};
  double box_lo = std::numeric_limits<double>::infinity(), box_hi = -box_lo;
  for (int i = 0; i < 8; ++i) {
    corner_depths[i] = glm::dot(corners[i], axis);
    box_lo = std::min(box_lo, corner_depths[i]);
    box_hi = std::max(box_hi, corner_depths[i]);
  }
  const double lo = std::max(cell_lo, box_lo), hi = std::min(cell_hi, box_hi);
  if (lo > hi) return {};
  // The cell's part of the box is a convex polyhedron: its vertices lie on the cuts at the
  // cell's faces or are box corners inside the cell.
  std::vector<glm::dvec3> points;
  points.reserve(32);
  for (double cut : {lo, hi, std::clamp(depth, lo, hi)}) append_plane_cut(corners, corner_depths, cut, points);
  for (int i = 0; i < 8; ++i)
    if (corner_depths[i] >= lo && corner_depths[i] <= hi) points.push_back(corners[i]);
  if (points.empty()) return {};
  // Project every point along its ray onto the plane at `depth`.
  const double eye_depth = glm::dot(frame.eye, axis);
  const glm::dvec3 helper = std::abs(axis.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  const glm::dvec3 u = glm::normalize(glm::cross(axis, helper));
  const glm::dvec3 v = glm::cross(axis, u);
  const glm::dvec3 origin = depth * axis;
  std::vector<glm::dvec2> flat;
  flat.reserve(points.size());
  const double forward_along_axis = glm::dot(frame.forward, axis);
  for (const auto& p : points) {
    const double dp = glm::dot(p, axis);
    const glm::dvec3 q = frame.projection == Projection::Orthographic
                             ? p + frame.forward * ((depth - dp) / forward_along_axis)
                             : frame.eye + (p - frame.eye) * ((depth - eye_depth) / (dp - eye_depth));
    flat.emplace_back(glm::dot(q - origin, u), glm::dot(q - origin, v));
  }
  const std::vector<glm::dvec2> hull = convex_hull(flat);
  if (hull.size() < 3) return {};
  // Grow the hull by margin_mm: move each vertex out along its corner's bisector far enough
  // that every edge moves by at least the margin.
  std::vector<glm::dvec3> out;
  const std::size_t n = hull.size();
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec2 a = hull[(i + n - 1) % n], b = hull[i], c = hull[(i + 1) % n];
    const glm::dvec2 e0 = glm::normalize(b - a), e1 = glm::normalize(c - b);
    const glm::dvec2 n0(e0.y, -e0.x), n1(e1.y, -e1.x);  // outward for a counter-clockwise hull
    const glm::dvec2 bisector = glm::normalize(n0 + n1);
    const double cos_half = std::max(glm::dot(bisector, n0), 0.05);
    const glm::dvec2 q = b + bisector * (margin_mm / cos_half);
    out.push_back(origin + q.x * u + q.y * v);
  }
  return out;
}

std::vector<glm::dvec3> slab_cover_polygon(const glm::dvec3& extent_mm, const CameraFrame& frame,
                                           const SliceStack& stack, std::size_t k, double margin_mm) {
  const glm::dvec2 cell = cell_bounds(stack, k, box_depth_range(extent_mm, stack.axis));
  return box_cell_cover_polygon({-0.5 * extent_mm, 0.5 * extent_mm}, frame, stack.axis, stack.depths[k], cell.x, cell.y,
                                margin_mm);
}

namespace {

// The view frustum's cross-section with the plane at `depth` (d = dot(p, axis)), grown by
// margin_mm: it covers every pixel's ray. For an eye inside the box.
std::vector<glm::dvec3> frustum_section(const CameraFrame& frame, const glm::dvec3& axis, double depth, double margin_mm) {
  const double distance = glm::dot(frame.eye, axis) - depth;  // from the eye along forward
  const glm::dvec3 centre = frame.eye + frame.forward * distance;
  const double hw = frame.half_width * distance + margin_mm, hh = frame.half_height * distance + margin_mm;
  return {centre - frame.right * hw - frame.up * hh, centre + frame.right * hw - frame.up * hh,
          centre + frame.right * hw + frame.up * hh, centre - frame.right * hw + frame.up * hh};
}

}  // namespace

SliceStack covering_slices(const glm::dvec3& extent_mm, const CameraFrame& frame, double spacing_mm, double margin_mm) {
  return covering_slices_along(extent_mm, frame, -frame.forward, spacing_mm, margin_mm);
}

SliceStack covering_slices_along(const glm::dvec3& extent_mm, const CameraFrame& frame, const glm::dvec3& axis,
                                 double spacing_mm, double margin_mm) {
  SliceStack stack = view_aligned_slices(extent_mm, axis, spacing_mm);
  // Under perspective the eye may be inside the box: slices at or behind the near plane are
  // dropped, and the front-most one left covers the whole view (the shader starts its slab at
  // the eye, so the rays' first stretch inside the box is not lost). Only for slices
  // perpendicular to the view; the renderer refuses half-angle slicing with the eye inside.
  bool eye_cuts_box = false;
  if (frame.projection == Projection::Perspective && glm::dot(axis, -frame.forward) > 1.0 - 1e-12) {
    const double near_depth = glm::dot(frame.eye, stack.axis) - frame.near_mm;
    eye_cuts_box = near_depth < box_depth_range(extent_mm, stack.axis).y;
    std::size_t kept = 0;
    while (kept < stack.depths.size() && stack.depths[kept] < near_depth) ++kept;
    stack.depths.resize(kept);
    stack.polygons.resize(kept);
  }
  stack.last_is_frustum_section = eye_cuts_box && !stack.depths.empty();
  for (std::size_t k = 0; k < stack.depths.size(); ++k)
    stack.polygons[k] = eye_cuts_box && k + 1 == stack.depths.size()
                            ? frustum_section(frame, stack.axis, stack.depths[k], margin_mm)
                            : slab_cover_polygon(extent_mm, frame, stack, k, margin_mm);
  return stack;
}

std::vector<float> slice_triangles(const SliceStack& stack) {
  std::vector<float> out;
  for (const auto& polygon : stack.polygons)
    for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
      for (const glm::dvec3* p : {&polygon[0], &polygon[i], &polygon[i + 1]})
        for (int c = 0; c < 3; ++c) out.push_back(static_cast<float>((*p)[c]));
  return out;
}

void append_polygon_fan(const std::vector<glm::dvec3>& polygon, std::vector<float>& xyz) {
  double size = 0.0;
  for (const auto& p : polygon) size = std::max(size, glm::length(p - polygon[0]));
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i) {
    const double area2 = glm::length(glm::cross(polygon[i] - polygon[0], polygon[i + 1] - polygon[0]));
    if (area2 <= 1e-9 * size * size) continue;
    for (const glm::dvec3* p : {&polygon[0], &polygon[i], &polygon[i + 1]})
      for (int c = 0; c < 3; ++c) xyz.push_back(static_cast<float>((*p)[c]));
  }
}

SlicePolygons per_slice_polygons(const SliceStack& stack) {
  SlicePolygons slices;
  for (const auto& polygon : stack.polygons) slices.push_back({polygon});
  return slices;
}

SliceTriangles slice_triangle_ranges(const SlicePolygons& slices) {
  SliceTriangles out;
  for (const auto& polygons : slices) {
    out.first.push_back(static_cast<int>(out.xyz.size() / 3));
    for (const auto& polygon : polygons) append_polygon_fan(polygon, out.xyz);
    out.count.push_back(static_cast<int>(out.xyz.size() / 3) - out.first.back());
  }
  return out;
}

SliceTriangles slice_triangle_ranges(const SliceStack& stack) { return slice_triangle_ranges(per_slice_polygons(stack)); }

SliceTriangles box_slice_triangles(const glm::dvec3& extent_mm, const CameraFrame& frame, const SliceStack& stack,
                                   const std::vector<Box>& boxes, double margin_mm) {
  return slice_triangle_ranges(box_slice_polygons(extent_mm, frame, stack, boxes, margin_mm));
}

SlicePolygons box_slice_polygons(const glm::dvec3& extent_mm, const CameraFrame& frame, const SliceStack& stack,
                                 const std::vector<Box>& boxes, double margin_mm) {
  const std::size_t n = stack.depths.size();
  const glm::dvec2 range = box_depth_range(extent_mm, stack.axis);
  // Per slice, the polygons of the boxes whose depth range meets its cell.
  SlicePolygons per_slice(n);
  for (const Box& box : boxes) {
    const glm::dvec3 centre = 0.5 * (box.lo + box.hi), half = 0.5 * (box.hi - box.lo);
    const double c = glm::dot(centre, stack.axis);
    const double r = std::abs(stack.axis.x) * half.x + std::abs(stack.axis.y) * half.y + std::abs(stack.axis.z) * half.z;
    // The slices whose cells can meet [c - r, c + r]: depths within half a spacing of it, and
    // at least the nearest one (the extreme cells reach the range's ends; an empty part is
    // dropped by the cover polygon).
    if (n == 0) break;
    const double half_spacing = 0.5 * stack.spacing_mm;
    const auto begin = stack.depths.begin(), end = stack.depths.end();
    const std::size_t first = std::min<std::size_t>(std::lower_bound(begin, end, c - r - half_spacing) - begin, n - 1);
    const std::size_t last =
        std::max<std::size_t>(std::upper_bound(begin, end, c + r + half_spacing) - begin, first + 1);
    for (std::size_t k = first; k < last; ++k) {
      const glm::dvec2 cell = cell_bounds(stack, k, range);
      auto polygon = box_cell_cover_polygon(box, frame, stack.axis, stack.depths[k], cell.x, cell.y, margin_mm);
      if (!polygon.empty()) per_slice[k].push_back(std::move(polygon));
    }
  }
  return per_slice;
}

}  // namespace tfwb
