#include "render/slice_geometry.h"

#include <algorithm>
#include <array>
#include <cmath>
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

}  // namespace tfwb
