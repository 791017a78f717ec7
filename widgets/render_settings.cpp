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
  // Already unit: left bit-exact, so sanitizing is idempotent.
  const auto normalize = [](std::array<double, 3>& d, const char* name) {
    const double len = std::hypot(d[0], d[1], d[2]);
    if (!(len > 0.0)) throw std::invalid_argument(std::string("render setting '") + name + "' is the zero vector");
    if (std::abs(len - 1.0) > 1e-12)
      for (double& v : d) v /= len;
  };
  normalize(r.light_direction, "light_direction");
  if (r.extra_lights.size() > kMaxRenderExtraLights)
    throw std::invalid_argument("render setting 'extra_lights' holds " + std::to_string(r.extra_lights.size()) +
                                " lights, at most " + std::to_string(kMaxRenderExtraLights));
  for (RenderLight& l : r.extra_lights) {
    for (double v : l.direction) finite(v, "extra_lights direction");
    for (double v : l.color) finite(v, "extra_lights color");
    normalize(l.direction, "extra_lights direction");
    for (double& v : l.color) v = std::clamp(v, 0.0, 1.0);
  }
  r.slices_per_voxel = std::clamp(r.slices_per_voxel, 0.01, 64.0);
  for (double& v : r.light_color) v = std::clamp(v, 0.0, 1.0);
  for (double& v : r.background) v = std::clamp(v, 0.0, 1.0);
  r.blur_angle_deg = std::clamp(r.blur_angle_deg, 0.0, 90.0);
  r.phase_g = std::clamp(r.phase_g, -0.99, 0.99);
  r.iso_value = std::clamp(r.iso_value, 0.0, 1.0);
  return r;
}

}  // namespace tfwb
