#include "render/slicer/slab_passes.h"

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

// Moves the parts of the convex polygon `rest` outside the convex polygon `keep` (its edges as
// outward half-planes) into `outside` as convex pieces, and leaves in `rest` its part inside
// `keep`; both reach overlap_mm across keep's edges. An empty `keep` takes nothing.
void split_off_outside(std::vector<glm::dvec3>& rest, const std::vector<std::pair<glm::dvec3, double>>& keep,
                       double overlap_mm, std::vector<float>& outside) {
  for (const auto& [normal, offset] : keep) {
    // Most polygons lie wholly on one side of an edge's band: no clipping then.
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& p : rest) {
      const double d = glm::dot(normal, p) - offset;
      lo = std::min(lo, d);
      hi = std::max(hi, d);
    }
    if (hi <= -overlap_mm) continue;  // inside this edge: nothing of it outside here
    if (lo >= overlap_mm) {            // beyond it: all outside
      append_polygon_fan(rest, outside);
      rest.clear();
      return;
    }
    const std::vector<glm::dvec3> beyond = clip_polygon(rest, -normal, overlap_mm - offset);
    if (!beyond.empty()) append_polygon_fan(beyond, outside);
    rest = clip_polygon(rest, normal, offset + overlap_mm);
    if (rest.empty()) return;
  }
}

}  // namespace

std::vector<glm::dvec3> cell_cross_section(const glm::dvec3& extent_mm, const SliceStack& stack, std::size_t k,
                                           double offset_mm) {
  std::vector<glm::dvec3> section = box_plane_polygon(extent_mm, stack.axis, stack.depths[k] + offset_mm);
  for (auto& p : section) p -= offset_mm * stack.axis;
  return section;
}

std::vector<glm::dvec3> slab_interior(const glm::dvec3& extent_mm, const SliceStack& stack, std::size_t k) {
  if (k == 0 || k + 1 >= stack.depths.size()) return {};
  const double h = 0.5 * stack.spacing_mm;
  std::vector<glm::dvec3> interior = cell_cross_section(extent_mm, stack, k, -h);
  const std::vector<glm::dvec3> front = cell_cross_section(extent_mm, stack, k, h);
  if (interior.empty() || front.empty()) return {};
  for (const auto& [normal, offset] : outward_edges(front, stack.axis)) {
    interior = clip_polygon(interior, normal, offset);
    if (interior.empty()) break;
  }
  return interior;
}

std::vector<float> box_face_triangles(const glm::dvec3& extent_mm, const glm::dvec3& forward, bool toward_eye) {
  std::vector<float> xyz;
  const glm::dvec3 h = 0.5 * extent_mm;
  for (int axis = 0; axis < 3; ++axis)
    for (const double side : {-1.0, 1.0}) {
      // The face at side * h[axis]: its outward normal is side along `axis`.
      const double facing = side * forward[axis];
      if (toward_eye ? !(facing < 0.0) : !(facing > 0.0)) continue;  // seen edge-on or from the other side
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      std::vector<glm::dvec3> quad(4);
      for (int c = 0; c < 4; ++c) {
        quad[c][axis] = side * h[axis];
        quad[c][u] = (c == 1 || c == 2) ? h[u] : -h[u];
        quad[c][v] = (c >= 2) ? h[v] : -h[v];
      }
      append_polygon_fan(quad, xyz);
    }
  return xyz;
}

SlabPassTriangles split_slab_passes(const glm::dvec3& extent_mm, const SliceStack& stack, const SlicePolygons& slices,
                                    double overlap_mm) {
  SlabPassTriangles out;
  const std::size_t n = slices.size();
  const double h = 0.5 * stack.spacing_mm;
  for (std::size_t k = 0; k < n; ++k) {
    out.interior_first.push_back(static_cast<int>(out.interior.size() / 3));
    if (slices[k].empty()) continue;  // skipping left nothing of this slice
    // The back-most cell reaches to the box's back face: every ray in it leaves the box there.
    // The front-most reaches to the front face: every ray in it that stays enters there.
    const std::vector<std::pair<glm::dvec3, double>> back =
        k == 0 ? std::vector<std::pair<glm::dvec3, double>>{} : outward_edges(cell_cross_section(extent_mm, stack, k, -h), stack.axis);
    const std::vector<std::pair<glm::dvec3, double>> front =
        k + 1 >= n ? std::vector<std::pair<glm::dvec3, double>>{} : outward_edges(cell_cross_section(extent_mm, stack, k, h), stack.axis);
    for (const auto& polygon : slices[k]) {
      if (back.empty()) {  // P(d_k - h) empty (or the back-most cell): all exit
        append_polygon_fan(polygon, out.exit_ring);
        continue;
      }
      std::vector<glm::dvec3> rest = polygon;
      split_off_outside(rest, back, overlap_mm, out.exit_ring);
      if (rest.empty()) continue;
      if (front.empty()) {  // P(d_k + h) empty (or the front-most cell): the rest enters here
        append_polygon_fan(rest, out.entry_ring);
        continue;
      }
      split_off_outside(rest, front, overlap_mm, out.entry_ring);
      if (!rest.empty()) append_polygon_fan(rest, out.interior);
    }
  }
  out.interior_first.push_back(static_cast<int>(out.interior.size() / 3));
  return out;
}

}  // namespace tfwb
