#include "render/slab_passes.h"

#include <algorithm>
#include <limits>

namespace tfwb {

std::vector<glm::dvec3> clip_polygon(const std::vector<glm::dvec3>& polygon, const glm::dvec3& normal, double offset) {
  std::vector<glm::dvec3> out;
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const glm::dvec3& a = polygon[i];
    const glm::dvec3& b = polygon[(i + 1) % n];
    const double da = glm::dot(normal, a) - offset, db = glm::dot(normal, b) - offset;
    if (da <= 0.0) out.push_back(a);
    if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0)) out.push_back(a + (da / (da - db)) * (b - a));
  }
  return out.size() >= 3 ? out : std::vector<glm::dvec3>{};
}

namespace {

// The convex polygon's edges as half-planes of its plane (seen along `axis`): the unit outward
// normal n and offset c of each edge, the polygon lying where dot(n, p) <= c. Zero-length edges
// are left out.
std::vector<std::pair<glm::dvec3, double>> outward_edges(const std::vector<glm::dvec3>& polygon, const glm::dvec3& axis) {
  std::vector<std::pair<glm::dvec3, double>> edges;
  if (polygon.empty()) return edges;
  glm::dvec3 centre(0.0);
  for (const auto& p : polygon) centre += p;
  centre /= static_cast<double>(polygon.size());
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const glm::dvec3 &a = polygon[i], &b = polygon[(i + 1) % polygon.size()];
    glm::dvec3 outward = glm::cross(b - a, axis);
    if (glm::dot(outward, centre - a) > 0.0) outward = -outward;
    const double length = glm::length(outward);
    if (length <= 0.0) continue;
    outward /= length;
    edges.emplace_back(outward, glm::dot(outward, a));
  }
  return edges;
}

}  // namespace

std::vector<glm::dvec3> slab_interior(const glm::dvec3& extent_mm, const SliceStack& stack, std::size_t k) {
  if (k == 0 || k + 1 >= stack.depths.size()) return {};
  const double d = stack.depths[k], h = 0.5 * stack.spacing_mm;
  std::vector<glm::dvec3> back = box_plane_polygon(extent_mm, stack.axis, d - h);
  std::vector<glm::dvec3> front = box_plane_polygon(extent_mm, stack.axis, d + h);
  if (back.empty() || front.empty()) return {};
  // Both cross-sections seen along the axis, in slice k's plane; `front` as half-planes.
  for (auto& p : back) p += h * stack.axis;
  for (auto& p : front) p -= h * stack.axis;
  std::vector<glm::dvec3> interior = std::move(back);
  for (const auto& [normal, offset] : outward_edges(front, stack.axis)) {
    interior = clip_polygon(interior, normal, offset);
    if (interior.empty()) break;
  }
  return interior;
}

SlabPassTriangles split_slab_passes(const glm::dvec3& extent_mm, const SliceStack& stack, const SlicePolygons& slices,
                                    double overlap_mm) {
  SlabPassTriangles out;
  for (std::size_t k = 0; k < slices.size(); ++k) {
    if (slices[k].empty()) continue;  // skipping left nothing of this slice
    const std::vector<glm::dvec3> interior = slab_interior(extent_mm, stack, k);
    // The interior's edges as outward half-planes: each polygon's part beyond edge i (and inside
    // edges 0 .. i-1) is one convex piece of the ring; what is left after all edges is the
    // interior's part. Both reach overlap_mm across the edge.
    const std::vector<std::pair<glm::dvec3, double>> edges = outward_edges(interior, stack.axis);
    for (const auto& polygon : slices[k]) {
      if (edges.empty()) {
        append_polygon_fan(polygon, out.ring);
        continue;
      }
      std::vector<glm::dvec3> rest = polygon;
      for (const auto& [normal, offset] : edges) {
        // Most polygons lie wholly on one side of an edge's band: no clipping then.
        double lo = std::numeric_limits<double>::infinity(), hi = -lo;
        for (const auto& p : rest) {
          const double d = glm::dot(normal, p) - offset;
          lo = std::min(lo, d);
          hi = std::max(hi, d);
        }
        if (hi <= -overlap_mm) continue;  // inside this edge: nothing of it in the ring here
        if (lo >= overlap_mm) {            // beyond it: all ring
          append_polygon_fan(rest, out.ring);
          rest.clear();
          break;
        }
        const std::vector<glm::dvec3> beyond = clip_polygon(rest, -normal, overlap_mm - offset);
        if (!beyond.empty()) append_polygon_fan(beyond, out.ring);
        rest = clip_polygon(rest, normal, offset + overlap_mm);
        if (rest.empty()) break;
      }
      if (!rest.empty()) append_polygon_fan(rest, out.interior);
    }
  }
  return out;
}

}  // namespace tfwb
