#include "scene/render_lighting.h"

namespace tfwb {
namespace {

LightingModel lighting_model(Lighting lighting) {
  switch (lighting) {
    case Lighting::none: return LightingModel::None;
    case Lighting::shadows: return LightingModel::Shadows;
    case Lighting::translucent: return LightingModel::Translucent;
  }
  return LightingModel::None;
}

}  // namespace

void apply_render_lighting(const RenderSettings& render, FrameSettings& settings) {
  const RenderSettings r = sanitized(render);
  settings.light.model = lighting_model(r.lighting);
  settings.lighting.light_in_view = {r.light_direction[0], r.light_direction[1], r.light_direction[2]};
  settings.light.color = {r.light_color[0], r.light_color[1], r.light_color[2]};
  settings.light.blur_angle_deg = r.blur_angle_deg;
  settings.light.phase_g = r.phase_g;
}

}  // namespace tfwb
