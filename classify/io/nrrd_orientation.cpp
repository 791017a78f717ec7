// NRRD's "space" and "space directions" as a volume's orientation metadata, and back.
#include "classify/io/nrrd_orientation.h"

#include <cmath>

namespace tfwb {

std::string_view nrrd_space_of(std::string_view volume_space) {
  return volume_space == "RAS" ? "right-anterior-superior" : "left-posterior-superior";
}

namespace {

struct SpaceFrame {
  std::string_view volume_space;  // "LPS", "RAS" or ""
  bool negate_y = false;          // LAS -> LPS
  bool known = false;             // a space whose first three components are x, y, z
};

SpaceFrame frame_of(const NrrdHeader& header) {
  const std::string& s = header.space;
  if (s.rfind("left-posterior-superior", 0) == 0) return {"LPS", false, true};
  if (s.rfind("right-anterior-superior", 0) == 0) return {"RAS", false, true};
  if (s.rfind("left-anterior-superior", 0) == 0) return {"LPS", true, true};
  if (s.rfind("scanner-xyz", 0) == 0 || s.rfind("3D-", 0) == 0) return {"", false, true};
  return {"", false, header.space.empty() && header.space_dimension == 3};
}

Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

// Makes v a unit vector; false when it has no length.
bool normalise(Vec3d& v) {
  const double length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(length > 0.0) || !std::isfinite(length)) return false;
  for (double& c : v) c /= length;
  return true;
}

}  // namespace

void read_nrrd_orientation(const NrrdHeader& header, const std::array<int, 3>& axis_of, Volume& volume) {
  const SpaceFrame frame = frame_of(header);
  if (!frame.known) return;
  VolumeMetadata& metadata = volume.mutable_metadata();
  metadata.space = std::string(frame.volume_space);
  if (frame.negate_y) {
    Vec3d origin = volume.origin_mm();
    origin[1] = -origin[1];
    volume.set_origin_mm(origin);
  }
  std::array<Vec3d, 3> axes = metadata.axes;
  int missing = -1;
  for (std::size_t i = 0; i < 3; ++i) {
    if (axis_of[i] < 0) {
      missing = static_cast<int>(i);
      continue;
    }
    const auto& direction = header.axes[static_cast<std::size_t>(axis_of[i])].space_direction;
    if (!direction || direction->size() < 3) return;  // no directions: the index axes stay
    Vec3d d{(*direction)[0], (*direction)[1], (*direction)[2]};
    if (frame.negate_y) d[1] = -d[1];
    if (!normalise(d)) return;
    axes[i] = d;
  }
  if (missing >= 0) {  // a single slice: the normal of its plane
    const std::size_t m = static_cast<std::size_t>(missing);
    Vec3d normal = cross(axes[(m + 1) % 3], axes[(m + 2) % 3]);
    if (!normalise(normal)) return;
    axes[m] = normal;
  }
  metadata.axes = axes;
}

}  // namespace tfwb
