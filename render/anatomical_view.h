#pragma once
// How a volume's box sits in its world space (the box axes of its orientation metadata, made
// orthonormal where the file's are not), and the anatomical views in that space with 3D
// Slicer's conventions (docs/orientation.md): anterior looks at the patient's face with
// superior up and the patient's right on the image's left; posterior, left and right likewise
// with superior up; superior looks down from above and inferior up from below, anterior up.
#include <glm/glm.hpp>

#include <optional>
#include <string>

#include "classify/volume.h"
#include "render/camera.h"

namespace tfwb {

struct BoxOrientation {
  glm::dmat3 axes{1.0};   // CameraSpec::box_axes: columns are the world directions of index x, y, z
  bool mirrored = false;  // determinant -1: drawn as the mirror image of the index grid
  bool rotated = false;   // the axes, mirror aside, are not world space's own
  // The file's axes were this many degrees from right angles at most (0 when orthogonal to
  // rounding): `axes` is then their Gram-Schmidt orthonormalisation (x kept, then y).
  double shear_deg = 0.0;
  bool degenerate = false;  // the file's axes span no volume: identity axes are drawn
};

// From metadata.axes (space aside: unknown spaces are drawn in the axes' frame too).
BoxOrientation box_orientation(const VolumeMetadata& metadata);

// One sentence for tfwb info and notes: "drawn as stored (identity axes)", "drawn rotated and
// mirrored into RAS space", with the orthonormalisation when there was one.
std::string orientation_summary(const BoxOrientation& orientation, const std::string& space);

// "anterior posterior left right superior inferior".
const char* anatomical_view_names();
bool is_anatomical_view(const std::string& name);

// The axis view in world space for `name` in `space` ("LPS" or "RAS"): orthographic, zoom 1.
// Empty for a name that is not anatomical or a space that is neither.
std::optional<CameraSpec> anatomical_view(const std::string& name, const std::string& space);

}  // namespace tfwb
