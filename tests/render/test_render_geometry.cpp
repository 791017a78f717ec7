// Camera model and view-aligned slice proxy geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/camera.h"
#include "render/frame_settings.h"
#include "render/slicer/slice_geometry.h"

namespace tfwb {
namespace {

double polygon_area(const std::vector<glm::dvec3>& p) {
  glm::dvec3 sum(0.0);
  for (std::size_t i = 1; i + 1 < p.size(); ++i) sum += glm::cross(p[i] - p[0], p[i + 1] - p[0]);
  return 0.5 * glm::length(sum);
}

TEST(SliceGeometry, AxisPlaneCutsAFaceSizedRectangle) {
  const glm::dvec3 extent(4.0, 6.0, 10.0);
  const auto p = box_plane_polygon(extent, {0, 0, 1}, 1.25);
  ASSERT_EQ(p.size(), 4u);
  EXPECT_NEAR(polygon_area(p), 24.0, 1e-12);
  for (const auto& v : p) EXPECT_NEAR(v.z, 1.25, 1e-12);
  EXPECT_TRUE(box_plane_polygon(extent, {0, 0, 1}, 5.01).empty());
}

TEST(SliceGeometry, DiagonalPlaneThroughTheCentreIsARegularHexagon) {
  const glm::dvec3 axis = glm::normalize(glm::dvec3(1, 1, 1));
  const auto p = box_plane_polygon(glm::dvec3(2.0), axis, 0.0);
  ASSERT_EQ(p.size(), 6u);
  // Side sqrt(2) for the cube [-1, 1]^3: area 3 sqrt(3) / 2 * 2.
  EXPECT_NEAR(polygon_area(p), 3.0 * std::sqrt(3.0), 1e-12);
  // Ordered around the polygon: consecutive edges turn the same way.
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    const auto& c = p[(i + 2) % p.size()];
    EXPECT_GT(glm::dot(glm::cross(b - a, c - b), axis), 0.0);
    EXPECT_NEAR(glm::length(b - a), std::sqrt(2.0), 1e-12);
  }
}

TEST(SliceGeometry, PlaneThroughACornerGivesNoDuplicateVertices) {
  const glm::dvec3 axis = glm::normalize(glm::dvec3(1, 1, 1));
  // d of corner (1, 1, -1) is 1 / sqrt(3).
  const auto p = box_plane_polygon(glm::dvec3(2.0), axis, 1.0 / std::sqrt(3.0));
  EXPECT_EQ(p.size(), 3u);
}

TEST(SliceGeometry, StackCoversTheDepthRangeBackToFront) {
  const glm::dvec3 extent(32.0, 32.0, 32.0);
  const SliceStack stack = view_aligned_slices(extent, {0, 0, 1}, 0.5);
  ASSERT_EQ(stack.depths.size(), 64u);
  EXPECT_DOUBLE_EQ(stack.depths.front(), -16.0 + 0.25);
  EXPECT_DOUBLE_EQ(stack.depths.back(), 16.0 - 0.25);
  for (std::size_t i = 1; i < stack.depths.size(); ++i) EXPECT_NEAR(stack.depths[i] - stack.depths[i - 1], 0.5, 1e-12);
  EXPECT_EQ(slice_triangles(stack).size(), 64u * 2u * 9u);
  EXPECT_THROW(view_aligned_slices(extent, {0, 0, 1}, 0.0), std::invalid_argument);
  EXPECT_THROW(view_aligned_slices(extent, {0, 0, 1}, 1e-4), std::invalid_argument);
}

TEST(SliceGeometry, SliceVolumeMatchesTheBoxForAnyAxis) {
  // Sum of polygon area x spacing converges to the box volume.
  const glm::dvec3 extent(20.0, 14.0, 9.0);
  const glm::dvec3 axis = glm::normalize(glm::dvec3(0.3, -0.8, 0.52));
  const SliceStack stack = view_aligned_slices(extent, axis, 0.05);
  double volume = 0.0;
  for (const auto& p : stack.polygons) volume += polygon_area(p) * stack.spacing_mm;
  EXPECT_NEAR(volume / (20.0 * 14.0 * 9.0), 1.0, 1e-3);
}

// For sampled pixels: every slice whose depth cell the pixel's ray crosses inside the box has a
// cover polygon containing the ray's point on that slice's plane (so a fragment exists there).
void expect_cover_polygons_cover_every_ray(const CameraSpec& spec) {
  const glm::dvec3 extent(24.0, 16.0, 20.0);
  const CameraFrame frame = make_camera_frame(spec, extent, glm::dvec3(1.0), 48, 48);
  const double spacing = 0.7;
  const SliceStack stack = covering_slices(extent, frame, spacing, 0.0);
  const glm::dvec3 axis = stack.axis;
  int checked = 0;
  for (int y = 0; y < 48; y += 3)
    for (int x = 0; x < 48; x += 3) {
      const Ray ray = frame.ray(x + 0.5, y + 0.5);
      double t_in = -1e300, t_out = 1e300;
      for (int a = 0; a < 3; ++a) {
        double lo = (-0.5 * extent[a] - ray.origin[a]) / ray.direction[a], hi = (0.5 * extent[a] - ray.origin[a]) / ray.direction[a];
        if (lo > hi) std::swap(lo, hi);
        t_in = std::max(t_in, lo), t_out = std::min(t_out, hi);
      }
      if (t_out <= t_in) continue;
      const double d_in = glm::dot(ray.origin + t_in * ray.direction, axis);
      const double d_out = glm::dot(ray.origin + t_out * ray.direction, axis);
      for (std::size_t k = 0; k < stack.depths.size(); ++k) {
        const double lo = k == 0 ? -1e300 : stack.depths[k] - 0.5 * spacing;
        const double hi = k + 1 == stack.depths.size() ? 1e300 : stack.depths[k] + 0.5 * spacing;
        if (std::min(hi, d_in) - std::max(lo, d_out) <= 1e-9) continue;  // ray misses this cell
        const double t = (stack.depths[k] - glm::dot(ray.origin, axis)) / glm::dot(ray.direction, axis);
        const glm::dvec3 p = ray.origin + t * ray.direction;
        const auto& poly = stack.polygons[k];
        ASSERT_GE(poly.size(), 3u);
        for (std::size_t i = 0; i < poly.size(); ++i) {
          const glm::dvec3 e = poly[(i + 1) % poly.size()] - poly[i];
          // Counter-clockwise around the axis: the point is on the inner side of every edge.
          EXPECT_GE(glm::dot(glm::cross(e, p - poly[i]), axis), -1e-9) << "pixel " << x << "," << y << " slice " << k;
        }
        ++checked;
      }
    }
  EXPECT_GT(checked, 1000);
}

TEST(SliceGeometry, CoverPolygonsCoverEveryRayOfTheirCellOrthographic) {
  expect_cover_polygons_cover_every_ray(CameraSpec{.azimuth_deg = 27.0, .elevation_deg = 38.0});
}

TEST(SliceGeometry, CoverPolygonsCoverEveryRayOfTheirCellPerspective) {
  expect_cover_polygons_cover_every_ray(
      CameraSpec{.azimuth_deg = -61.0, .elevation_deg = 12.0, .zoom = 1.2, .projection = Projection::Perspective, .fov_deg = 50.0});
}

TEST(Camera, AxisViewsLookAlongTheirAxisWithFixedImageAxes) {
  const glm::dvec3 extent(10.0, 10.0, 10.0);
  struct Expected {
    const char* name;
    glm::dvec3 forward, right, down;
  };
  for (const Expected& e : {Expected{"+x", {1, 0, 0}, {0, -1, 0}, {0, 0, -1}}, Expected{"-x", {-1, 0, 0}, {0, 1, 0}, {0, 0, -1}},
                            Expected{"+y", {0, 1, 0}, {1, 0, 0}, {0, 0, -1}}, Expected{"-y", {0, -1, 0}, {-1, 0, 0}, {0, 0, -1}},
                            Expected{"+z", {0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, Expected{"-z", {0, 0, -1}, {1, 0, 0}, {0, -1, 0}}}) {
    SCOPED_TRACE(e.name);
    const CameraFrame f = make_camera_frame(*axis_view(e.name), extent, glm::dvec3(1.0), 64, 64);
    EXPECT_LT(glm::length(f.forward - e.forward), 1e-12);
    EXPECT_LT(glm::length(f.right - e.right), 1e-12);
    EXPECT_LT(glm::length(-f.up - e.down), 1e-12);
    EXPECT_LT(glm::dot(f.eye, f.forward), 0.0) << "the eye is in front of the box";
  }
  EXPECT_FALSE(axis_view("x").has_value());
  EXPECT_FALSE(axis_view("+w").has_value());
  EXPECT_FALSE(axis_view("+x ").has_value());
}

// --view +z with the image as large as the face in voxels: pixel (i, j) is the ray through voxel
// centres (i, j, *), entering the box at z = 0 (voxel centres at (i + 1/2) spacing in box
// coordinates, the box centred at the origin), also for anisotropic spacing.
TEST(Camera, AxisViewPixelsAreRaysThroughVoxelCentres) {
  const glm::dvec3 spacing(0.7, 1.3, 2.0);
  const int nx = 12, ny = 9, nz = 5;
  const glm::dvec3 extent = glm::dvec3(nx, ny, nz) * spacing;
  const CameraFrame f = make_camera_frame(*axis_view("+z"), extent, spacing, nx, ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const Ray r = f.ray(i + 0.5, j + 0.5);
      const double t = (-0.5 * extent.z - r.origin.z) / r.direction.z;  // where it enters at z = 0
      const glm::dvec3 hit = r.origin + t * r.direction + 0.5 * extent;  // box coordinates
      EXPECT_NEAR(hit.x, (i + 0.5) * spacing.x, 1e-12);
      EXPECT_NEAR(hit.y, (j + 0.5) * spacing.y, 1e-12);
      EXPECT_NEAR(hit.z, 0.0, 1e-12);
      EXPECT_GT(t, 0.0);
    }
  // Any other size fits the face with square pixels, centred.
  const CameraFrame fitted = make_camera_frame(*axis_view("+z"), extent, spacing, 64, 64);
  EXPECT_NEAR(fitted.half_width, fitted.half_height, 1e-12);
  EXPECT_NEAR(fitted.half_height, 0.5 * std::max(extent.x, extent.y), 1e-12);
}

TEST(Camera, RaysMatchTheGlMatrices) {
  // The reference integrator's rays and the GL's projection agree: the point a pixel's ray
  // passes through projects back to that pixel's centre.
  for (const Projection proj : {Projection::Orthographic, Projection::Perspective}) {
    CameraSpec spec;
    spec.projection = proj;
    spec.zoom = 1.7;
    const CameraFrame f = make_camera_frame(spec, {30.0, 20.0, 10.0}, glm::dvec3(1.0), 80, 50);
    const glm::dmat4 m = f.projection_matrix() * f.view();
    for (const auto& [x, y] : {std::pair{0.5, 0.5}, {79.5, 10.5}, {40.0, 25.0}, {12.5, 49.5}}) {
      const Ray r = f.ray(x, y);
      const glm::dvec4 clip = m * glm::dvec4(r.origin + 37.0 * r.direction, 1.0);
      const double px = (clip.x / clip.w + 1.0) * 0.5 * 80.0, py = (1.0 - clip.y / clip.w) * 0.5 * 50.0;
      EXPECT_NEAR(px, x, 1e-9);
      EXPECT_NEAR(py, y, 1e-9);
    }
  }
}

TEST(Camera, ZoomOneFramesTheBoundingSphere) {
  const glm::dvec3 extent(10.0, 20.0, 30.0);
  const double radius = 0.5 * glm::length(extent);
  const CameraFrame ortho = make_camera_frame(CameraSpec{}, extent, glm::dvec3(1.0), 100, 50);
  EXPECT_NEAR(ortho.half_height, radius, 1e-12);
  EXPECT_NEAR(ortho.half_width, 2.0 * radius, 1e-12);
  CameraSpec spec;
  spec.projection = Projection::Perspective;
  spec.fov_deg = 40.0;
  const CameraFrame persp = make_camera_frame(spec, extent, glm::dvec3(1.0), 50, 100);
  // The eye sits where the sphere touches the 40 degree cone, outside the box.
  EXPECT_NEAR(glm::length(persp.eye), radius / std::sin(20.0 * std::numbers::pi / 180.0), 1e-9);
  EXPECT_GT(persp.near_mm, 0.0);
  EXPECT_THROW(make_camera_frame(CameraSpec{.zoom = 0.0}, extent, glm::dvec3(1.0), 10, 10), std::invalid_argument);
}

TEST(Camera, PanMovesTheBoxCentreByThePanInTheImage) {
  // Orthographic: the box centre projects pan_mm / (mm per pixel) pixels left and down of the
  // image centre; perspective: the camera translates, so the centre leaves the optical axis.
  const glm::dvec3 extent(10.0, 20.0, 30.0);
  CameraSpec spec;
  spec.pan_mm = {3.0, -2.0};
  const CameraFrame f = make_camera_frame(spec, extent, glm::dvec3(1.0), 100, 50);
  const glm::dvec4 clip = f.projection_matrix() * f.view() * glm::dvec4(0.0, 0.0, 0.0, 1.0);
  const double px = (clip.x / clip.w + 1.0) * 0.5 * 100.0, py = (1.0 - clip.y / clip.w) * 0.5 * 50.0;
  const double mm_per_pixel = 2.0 * f.half_width / 100.0;
  EXPECT_NEAR(px, 50.0 - 3.0 / mm_per_pixel, 1e-9);
  EXPECT_NEAR(py, 25.0 - 2.0 / mm_per_pixel, 1e-9);  // pan down: the box moves up (smaller y)
  // The pixel rays agree with the panned matrices, and the view direction does not change.
  const CameraFrame unpanned = make_camera_frame(CameraSpec{}, extent, glm::dvec3(1.0), 100, 50);
  EXPECT_NEAR(glm::length(f.forward - unpanned.forward), 0.0, 1e-12);
  const Ray r = f.ray(px, py);
  EXPECT_NEAR(glm::length(glm::cross(r.origin, r.direction)), 0.0, 1e-9) << "the centre pixel's ray meets the origin";
  spec.projection = Projection::Perspective;
  const CameraFrame p = make_camera_frame(spec, extent, glm::dvec3(1.0), 100, 50);
  EXPECT_NEAR(glm::length(p.eye - p.target), glm::length(make_camera_frame(CameraSpec{.projection = Projection::Perspective}, extent, glm::dvec3(1.0), 100, 50).eye), 1e-9);
  EXPECT_THROW(make_camera_frame(CameraSpec{.pan_mm = {NAN, 0.0}}, extent, glm::dvec3(1.0), 10, 10), std::invalid_argument);
}

TEST(FrameSettings, SliceSpacingFromRateOrCount) {
  FrameSettings s;
  s.slices_per_voxel = 4.0;
  EXPECT_DOUBLE_EQ(slice_spacing_mm(s, {64, 64, 32}, {1.0, 1.0, 0.5}), 0.125);
  s.camera = *axis_view("+z");
  s.slice_count = 10;
  EXPECT_NEAR(slice_spacing_mm(s, {64, 64, 32}, {1.0, 1.0, 0.5}), 3.2, 1e-9);
  s.slice_count = 0;
  s.slices_per_voxel = -1.0;
  EXPECT_THROW(slice_spacing_mm(s, {1, 1, 1}, {1, 1, 1}), std::invalid_argument);
  EXPECT_EQ(parse_mode("preint"), RenderMode::Preint);
  EXPECT_FALSE(parse_mode("dvr").has_value());
}

}  // namespace
}  // namespace tfwb
