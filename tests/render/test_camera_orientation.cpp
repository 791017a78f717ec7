// The camera in world space: CameraSpec::box_axes carries the world's camera into the box's frame
// (rotated or mirrored), identity axes change nothing, and the anatomical views and the box
// orientation of a volume's metadata.
#include <gtest/gtest.h>

#include <stdexcept>

#include "render/anatomical_view.h"
#include "render/camera.h"

namespace tfwb {
namespace {

// Columns: world directions of index x, y, z.
const glm::dmat3 kTurned(glm::dvec3(0, 1, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, 1));
const glm::dmat3 kMirrored(glm::dvec3(-1, 0, 0), glm::dvec3(0, 1, 0), glm::dvec3(0, 0, 1));
const glm::dmat3 kOblique = glm::dmat3(glm::dvec3(0.6, 0.8, 0), glm::dvec3(0, 0, -1), glm::dvec3(-0.8, 0.6, 0));

// Pixel position of a point under a frame's view and projection.
glm::dvec2 pixel_of(const CameraFrame& f, const glm::dvec3& p) {
  const glm::dvec4 clip = f.projection_matrix() * f.view() * glm::dvec4(p, 1.0);
  return {(clip.x / clip.w + 1.0) * 0.5 * f.width, (1.0 - clip.y / clip.w) * 0.5 * f.height};
}

TEST(CameraOrientation, IdentityAxesGiveTheFrameOfBefore) {
  const CameraSpec spec{.azimuth_deg = 40.0, .elevation_deg = -25.0};
  CameraSpec same = spec;
  same.box_axes = glm::dmat3(1.0);
  const CameraFrame a = make_camera_frame(spec, {20, 16, 12}, {1, 1, 1}, 50, 40);
  const CameraFrame b = make_camera_frame(same, {20, 16, 12}, {1, 1, 1}, 50, 40);
  EXPECT_EQ(a.eye, b.eye);
  EXPECT_EQ(a.forward, b.forward);
  EXPECT_EQ(a.right, b.right);
  EXPECT_FALSE(b.mirrored);
  EXPECT_EQ(a.view(), b.view());
}

// A world point and the box point the axes put there appear at the same pixel, and each image
// pixel's ray in the box frame is the world ray carried into it.
TEST(CameraOrientation, TheBoxFrameSeesWhatTheWorldCameraSees) {
  const glm::dvec3 extent(20, 16, 12);
  for (const glm::dmat3& axes : {kTurned, kMirrored, kOblique, kOblique * kMirrored}) {
    for (const CameraSpec& view :
         {CameraSpec{.azimuth_deg = 30.0, .elevation_deg = 20.0},
          CameraSpec{.azimuth_deg = -100.0, .elevation_deg = 60.0, .projection = Projection::Perspective, .fov_deg = 40.0},
          *axis_view("-z")}) {
      CameraSpec boxed = view;
      boxed.box_axes = axes;
      const CameraFrame b = make_camera_frame(boxed, extent, {1, 1, 1}, 48, 40);
      EXPECT_EQ(b.mirrored, glm::determinant(axes) < 0.0);
      // Each pixel's ray passes the point that projects to it (view() and ray() agree).
      const glm::dvec3 box_point(3.0, -2.0, 4.0);
      const glm::dvec2 px = pixel_of(b, box_point);
      const Ray ray = b.ray(px.x, px.y);
      const glm::dvec3 to_point = box_point - ray.origin;
      EXPECT_LT(glm::length(to_point - glm::dot(to_point, ray.direction) * ray.direction), 1e-9);
      // The world camera's directions, carried by the axes, are the box frame's: right stays the
      // world's right, mirrored or not. An orbit's eye is the world eye carried (its bounding
      // sphere turns with the box); axis views fit the world's bounding box instead.
      const CameraFrame w = make_camera_frame(view, extent, {1, 1, 1}, 48, 40);
      EXPECT_LT(glm::length(axes * b.forward - w.forward), 1e-12);
      EXPECT_LT(glm::length(axes * b.up - w.up), 1e-12);
      EXPECT_LT(glm::length(axes * b.right - w.right), 1e-12);
      if (!view.axis) {
        EXPECT_LT(glm::length(axes * b.eye - w.eye), 1e-9);
      }
    }
  }
}

TEST(CameraOrientation, MirroredFramesKeepTheImageUnmirrored) {
  CameraSpec spec{.azimuth_deg = 0.0, .elevation_deg = 0.0};  // looking along -x, right is -y... in world
  spec.box_axes = kMirrored;
  const CameraFrame f = make_camera_frame(spec, {10, 10, 10}, {1, 1, 1}, 32, 32);
  // A box point at world +right appears right of the centre.
  const glm::dmat3 to_box = glm::transpose(kMirrored);
  const CameraFrame w = make_camera_frame(CameraSpec{.azimuth_deg = 0.0, .elevation_deg = 0.0}, {10, 10, 10}, {1, 1, 1}, 32, 32);
  const glm::dvec2 px = pixel_of(f, to_box * (3.0 * w.right));
  EXPECT_NEAR(px.x, 16.0 + 3.0 / (2.0 * w.half_width) * 32.0, 1e-9);
  EXPECT_NEAR(px.y, 16.0, 1e-9);
}

TEST(CameraOrientation, AxesThatAreNotOrthonormalAreRefused) {
  CameraSpec spec;
  spec.box_axes = glm::dmat3(glm::dvec3(1, 0, 0), glm::dvec3(0.2, 1, 0), glm::dvec3(0, 0, 1));
  EXPECT_THROW(make_camera_frame(spec, {10, 10, 10}, {1, 1, 1}, 8, 8), std::invalid_argument);
}

TEST(CameraOrientation, AnatomicalViewsFollowSlicersConventionsInRasAndLps) {
  struct Expected {
    const char* name;
    glm::dvec3 forward_ras, up_ras;
  };
  for (const Expected& e : {Expected{"anterior", {0, -1, 0}, {0, 0, 1}}, Expected{"posterior", {0, 1, 0}, {0, 0, 1}},
                            Expected{"left", {1, 0, 0}, {0, 0, 1}}, Expected{"right", {-1, 0, 0}, {0, 0, 1}},
                            Expected{"superior", {0, 0, -1}, {0, 1, 0}}, Expected{"inferior", {0, 0, 1}, {0, 1, 0}}}) {
    for (const std::string space : {"RAS", "LPS"}) {
      SCOPED_TRACE(std::string(e.name) + " in " + space);
      const auto spec = anatomical_view(e.name, space);
      ASSERT_TRUE(spec.has_value());
      const CameraFrame f = make_camera_frame(*spec, {10, 10, 10}, {1, 1, 1}, 16, 16);
      const glm::dvec3 flip = space == "LPS" ? glm::dvec3(-1, -1, 1) : glm::dvec3(1);  // RAS <-> LPS
      EXPECT_LT(glm::length(f.forward - flip * e.forward_ras), 1e-12);
      EXPECT_LT(glm::length(f.up - flip * e.up_ras), 1e-12);
    }
  }
  // The anterior view: the patient's right (RAS +x) on the image's left.
  const CameraFrame anterior = make_camera_frame(*anatomical_view("anterior", "RAS"), {10, 10, 10}, {1, 1, 1}, 16, 16);
  EXPECT_LT(glm::length(anterior.right - glm::dvec3(-1, 0, 0)), 1e-12);
  EXPECT_FALSE(anatomical_view("anterior", "").has_value());
  EXPECT_FALSE(anatomical_view("front", "RAS").has_value());
  EXPECT_TRUE(is_anatomical_view("inferior"));
  EXPECT_FALSE(is_anatomical_view("+x"));
}

TEST(CameraOrientation, BoxOrientationOfMetadata) {
  VolumeMetadata m;
  BoxOrientation o = box_orientation(m);
  EXPECT_EQ(o.axes, glm::dmat3(1.0));
  EXPECT_FALSE(o.mirrored);
  EXPECT_FALSE(o.rotated);
  EXPECT_EQ(orientation_summary(o, ""), "drawn as stored (index axes along the axes' world space (no anatomical space))");

  m.axes = {{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};
  o = box_orientation(m);
  EXPECT_TRUE(o.mirrored);
  EXPECT_FALSE(o.rotated);
  EXPECT_EQ(orientation_summary(o, "RAS"), "drawn mirrored (index x reversed) into RAS space");

  m.axes = {{{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}};  // a cyclic turn of the axes: det +1
  o = box_orientation(m);
  EXPECT_FALSE(o.mirrored);
  EXPECT_TRUE(o.rotated);

  // Sheared by 10 degrees: orthonormalised, x kept, and said so.
  const double c = std::cos(80.0 * 3.14159265358979323846 / 180.0), s = std::sin(80.0 * 3.14159265358979323846 / 180.0);
  m.axes = {{{1, 0, 0}, {c, s, 0}, {0, 0, 1}}};
  o = box_orientation(m);
  EXPECT_NEAR(o.shear_deg, 10.0, 1e-9);
  EXPECT_LT(glm::length(o.axes[0] - glm::dvec3(1, 0, 0)), 1e-15);
  EXPECT_LT(glm::length(o.axes[1] - glm::dvec3(0, 1, 0)), 1e-12);
  EXPECT_NE(orientation_summary(o, "LPS").find("10 degrees from orthogonal and drawn orthonormalised"), std::string::npos);

  m.axes = {{{1, 0, 0}, {1, 0, 0}, {0, 0, 1}}};
  EXPECT_TRUE(box_orientation(m).degenerate);
}

}  // namespace
}  // namespace tfwb
