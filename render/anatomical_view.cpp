// Box orientation from metadata and the anatomical views (render/anatomical_view.h).
#include "render/anatomical_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace tfwb {
namespace {

struct Direction {
  int axis = 0;
  int sign = 1;
};

// The world direction of patient direction `letter` (L R A P S I) in LPS or RAS.
Direction patient_direction(char letter, bool lps) {
  switch (letter) {
    case 'L': return {0, lps ? 1 : -1};
    case 'R': return {0, lps ? -1 : 1};
    case 'P': return {1, lps ? 1 : -1};
    case 'A': return {1, lps ? -1 : 1};
    case 'S': return {2, 1};
    default: return {2, -1};  // 'I'
  }
}

struct NamedView {
  const char* name;
  char side;  // the camera sits on this side of the patient, looking toward the centre
  char up;    // the image's up
};
constexpr NamedView kViews[] = {{"anterior", 'A', 'S'}, {"posterior", 'P', 'S'}, {"left", 'L', 'S'},
                                {"right", 'R', 'S'},    {"superior", 'S', 'A'},  {"inferior", 'I', 'A'}};

}  // namespace

BoxOrientation box_orientation(const VolumeMetadata& metadata) {
  glm::dmat3 a(1.0);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) a[c][r] = metadata.axes[c][r];
  BoxOrientation o;
  const double det = glm::determinant(a);
  if (!(std::abs(det) > 1e-6) || !std::isfinite(det)) {
    o.degenerate = true;
    return o;
  }
  double worst_cos = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      worst_cos = std::max(worst_cos, std::abs(glm::dot(a[i], a[j])) / (glm::length(a[i]) * glm::length(a[j])));
  const bool exact = worst_cos == 0.0 && glm::length(a[0]) == 1.0 && glm::length(a[1]) == 1.0 && glm::length(a[2]) == 1.0;
  if (!exact) {
    o.shear_deg = 90.0 - std::acos(std::min(worst_cos, 1.0)) * 180.0 / std::numbers::pi;
    if (o.shear_deg < 1e-3) o.shear_deg = 0.0;  // rounding of the file's numbers
    const glm::dvec3 x = glm::normalize(a[0]);
    const glm::dvec3 y = glm::normalize(a[1] - glm::dot(a[1], x) * x);
    a = glm::dmat3(x, y, glm::cross(x, y) * (det < 0.0 ? -1.0 : 1.0));
  }
  o.axes = a;
  o.mirrored = det < 0.0;
  glm::dmat3 unmirrored = a;
  if (o.mirrored) unmirrored[0] = -unmirrored[0];
  double off_identity = 0.0;
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) off_identity = std::max(off_identity, std::abs(unmirrored[c][r] - (c == r ? 1.0 : 0.0)));
  o.rotated = off_identity > 1e-9;  // rounding of the file's numbers aside
  return o;
}

std::string orientation_summary(const BoxOrientation& o, const std::string& space) {
  std::ostringstream s;
  const std::string world = space.empty() ? "the axes' world space (no anatomical space)" : space + " space";
  if (o.degenerate) return "drawn as stored: the file's axes span no volume";
  if (!o.mirrored && !o.rotated) s << "drawn as stored (index axes along " << world << ")";
  else if (o.mirrored && !o.rotated) s << "drawn mirrored (index x reversed) into " << world;
  else s << "drawn " << (o.mirrored ? "rotated and mirrored" : "rotated") << " into " << world;
  if (o.shear_deg > 0.0)
    s << "; the axes are " << o.shear_deg << " degrees from orthogonal and drawn orthonormalised (x kept, then y)";
  return s.str();
}

const char* anatomical_view_names() { return "anterior posterior left right superior inferior"; }

bool is_anatomical_view(const std::string& name) {
  return std::any_of(std::begin(kViews), std::end(kViews), [&](const NamedView& v) { return name == v.name; });
}

std::optional<CameraSpec> anatomical_view(const std::string& name, const std::string& space) {
  if (space != "LPS" && space != "RAS") return std::nullopt;
  const bool lps = space == "LPS";
  for (const NamedView& v : kViews) {
    if (name != v.name) continue;
    const Direction side = patient_direction(v.side, lps), up = patient_direction(v.up, lps);
    CameraSpec spec;
    // Forward looks from the side toward the centre; x and y views have up along z, z views along y.
    spec.axis = AxisView{.axis = side.axis, .sign = -side.sign, .up_sign = up.sign};
    return spec;
  }
  return std::nullopt;
}

}  // namespace tfwb
