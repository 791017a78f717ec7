#include "scene/render_lighting.h"

namespace tfwb {

static_assert(kMaxRenderExtraLights == kMaxExtraLights, "a document's extra lights are the frame's");

namespace {

LightingModel lighting_model(Lighting lighting) {
  switch (lighting) {
    case Lighting::None: return LightingModel::None;
    case Lighting::Shadows: return LightingModel::Shadows;
    case Lighting::Translucent: return LightingModel::Translucent;
  }
  return LightingModel::None;
}

}  // namespace

void apply_render_lighting(const RenderSettings& render, FrameSettings& settings) {
  const RenderSettings r = sanitized(render);
  settings.global_light.model = lighting_model(r.lighting);
  settings.local_shading.light_in_view = {r.light_direction[0], r.light_direction[1], r.light_direction[2]};
  settings.local_shading.extra_lights.clear();
  for (const RenderLight& l : r.extra_lights)
    settings.local_shading.extra_lights.push_back(
        {{l.direction[0], l.direction[1], l.direction[2]}, {l.color[0], l.color[1], l.color[2]}});
  settings.global_light.color = {r.light_color[0], r.light_color[1], r.light_color[2]};
  settings.global_light.blur_angle_deg = r.blur_angle_deg;
  settings.global_light.phase_g = r.phase_g;
}

}  // namespace tfwb
