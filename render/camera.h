#pragma once
// The camera every image of tfwb shares, GL renderer and CPU reference alike: it orbits the
// volume's box centre, looks at it, and frames the box's bounding sphere. World space is the
// volume's physical space in mm with the box centred at the origin: its axes are the volume's
// space (LPS, RAS: docs/orientation.md), along which the box's index axes point as
// CameraSpec::box_axes says. The spec is given in world space; the frame comes out in the box's
// own frame (index axes x, y, z, centred), where both renderers draw.
//
// Orbit: the direction to the eye is (cos E cos A, cos E sin A, sin E) for azimuth A and
// elevation E; the image's up is world +z (world +y when looking along z). Zoom 1 fits the
// bounding sphere into the smaller image side; zoom Z magnifies Z times. Pan moves the camera
// (eye and look-at point together) by pan_mm along the image's right and up axes, so the box
// moves the other way.
//
// Axis views (ParaView's "+X".."-Z"): the view direction is the axis, the image axes are fixed
// (table below), and zoom 1 fits the box's face with square pixels. When the image has as many
// pixels as the face has voxels, pixel (i, j) is the ray through the voxel centres of the face's
// row i, column j (non-square pixels if the face's two spacings differ): with `+z` and a size of
// x dims by y dims, pixel (i, j) is the ray through voxel centres (i, j, *), entering at z = 0.
//   view  looks along  image right  image down
//   +x    +x           -y           -z
//   -x    -x           +y           -z
//   +y    +y           +x           -z
//   -y    -y           -x           -z
//   +z    +z           +x           +y
//   -z    -z           +x           -y
// (AxisView::up_sign turns an axis view's image up around, for the anatomical views.)
#include <glm/glm.hpp>

#include <optional>
#include <string>

namespace tfwb {

enum class Projection { Orthographic, Perspective };

// An axis view: looking along +axis (sign > 0) or -axis.
struct AxisView {
  int axis = 2;  // 0 x, 1 y, 2 z
  int sign = 1;  // +1 or -1
  // 0: image up as the table says; +1 or -1: image up along + or - the table's up axis (z for
  // x and y views, y for z views).
  int up_sign = 0;
  bool operator==(const AxisView&) const = default;
};

struct CameraSpec {
  double azimuth_deg = 30.0;
  double elevation_deg = 20.0;
  double zoom = 1.0;
  Projection projection = Projection::Orthographic;
  double fov_deg = 30.0;  // perspective: full opening angle across the smaller image side
  // Perspective: the eye this far from the box centre, inside the box when small enough (a
  // fly-through); 0 puts it where the bounding sphere touches the view cone.
  double eye_distance_mm = 0.0;
  std::optional<AxisView> axis = std::nullopt;  // when set, azimuth and elevation are not used
  glm::dvec2 pan_mm{0.0, 0.0};  // offset of the look-at point from the box centre, image right/up
  // Columns: the world directions of the box's index axes x, y, z (orthonormal; determinant -1
  // when they are a mirror image of world space). Identity: world space is the box's frame.
  glm::dmat3 box_axes{1.0};
  bool operator==(const CameraSpec&) const = default;
};

// "+x" "-x" "+y" "-y" "+z" "-z": the axis view looking along that direction (orthographic,
// zoom 1). Empty for anything else.
std::optional<CameraSpec> axis_view(const std::string& name);

struct Ray {
  glm::dvec3 origin;
  glm::dvec3 direction;  // unit
};

// The camera placed for a box of `box_extent_mm` and an image of width x height pixels.
struct CameraFrame {
  Projection projection = Projection::Orthographic;
  glm::dvec3 eye{0.0};
  glm::dvec3 target{0.0};  // the look-at point: the box centre moved by the pan
  glm::dvec3 forward{0.0, 0.0, -1.0};  // unit, from the eye into the scene
  glm::dvec3 right{1.0, 0.0, 0.0};
  glm::dvec3 up{0.0, 1.0, 0.0};
  // Half the image plane: in mm (orthographic) or as tangents of the half angles (perspective).
  double half_width = 1.0;
  double half_height = 1.0;
  double near_mm = 0.1;
  double far_mm = 10.0;
  int width = 1;
  int height = 1;
  // The box's axes are a mirror of world space: `right` is then forward x up, not up x forward,
  // so the image shows the world as it is (view() keeps right as the eye's +x).
  bool mirrored = false;

  glm::dmat4 view() const;        // world -> eye (OpenGL convention, looking down -z)
  glm::dmat4 projection_matrix() const;  // eye -> clip
  // The ray through image position (x, y) in pixels: pixel (i, j) has its centre at
  // (i + 0.5, j + 0.5), row 0 at the top (as RgbaImage stores it).
  Ray ray(double x, double y) const;
};

// The frame for a box of `box_extent_mm` made of voxels of `voxel_spacing_mm` (axis views need
// it to put pixels on voxel centres). Throws std::invalid_argument for a zoom that is not
// positive, a field of view outside (0, 170) degrees, an eye distance that is negative or not
// finite, a size that is not positive, or box axes that are not orthonormal. The frame is the
// world's camera carried into the box's frame by box_axes^T: eye, target and directions are in
// box coordinates, and the image is the world's (axis views fit the box's bounding box in world
// space).
CameraFrame make_camera_frame(const CameraSpec& spec, const glm::dvec3& box_extent_mm, const glm::dvec3& voxel_spacing_mm,
                              int width, int height);

}  // namespace tfwb
