#include "widgets/render_settings.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tfwb {

const char* lighting_name(Lighting lighting) {
  switch (lighting) {
    case Lighting::None: return "none";
    case Lighting::Shadows: return "shadows";
    case Lighting::Translucent: return "translucent";
  }
  return "none";
}

RenderSettings sanitized(const RenderSettings& in) {
  RenderSettings r = in;
  auto finite = [](double v, const char* name) {
    if (!std::isfinite(v)) throw std::invalid_argument(std::string("render setting '") + name + "' is not finite");
  };
  finite(r.slices_per_voxel, "slices_per_voxel");
  finite(r.blur_angle_deg, "blur_angle_deg");
  finite(r.phase_g, "phase_g");
  finite(r.iso_value, "iso_value");
  for (double v : r.light_direction) finite(v, "light_direction");
  for (double v : r.light_color) finite(v, "light_color");
  for (double v : r.background) finite(v, "background");
  const double len = std::hypot(r.light_direction[0], r.light_direction[1], r.light_direction[2]);
  if (!(len > 0.0)) throw std::invalid_argument("render setting 'light_direction' is the zero vector");
  if (std::abs(len - 1.0) > 1e-12)  // already unit: left bit-exact, so sanitizing is idempotent
    for (double& v : r.light_direction) v /= len;
  r.slices_per_voxel = std::clamp(r.slices_per_voxel, 0.01, 64.0);
  for (double& v : r.light_color) v = std::clamp(v, 0.0, 1.0);
  for (double& v : r.background) v = std::clamp(v, 0.0, 1.0);
  r.blur_angle_deg = std::clamp(r.blur_angle_deg, 0.0, 90.0);
  r.phase_g = std::clamp(r.phase_g, -0.99, 0.99);
  r.iso_value = std::clamp(r.iso_value, 0.0, 1.0);
  return r;
}

}  // namespace tfwb
