#pragma once
// The per-sample optics both renderers evaluate (render/slicer/shaders/slice/ holds the GLSL twin):
// Blinn-Phong shading, the light direction and the phase function of translucent lighting. Extinction, opacity correction and the surface
// scalar come from classify/tf/optical_model.h.
#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/camera.h"
#include "render/environment_map.h"
#include "render/frame_settings.h"

namespace tfwb {

// A direction given in eye space (x right, y up, z toward the viewer) in world space, unit.
inline glm::dvec3 view_to_world(const CameraFrame& frame, const glm::dvec3& in_view) {
  const glm::dvec3 v = glm::normalize(in_view);
  return glm::normalize(frame.right * v.x + frame.up * v.y - frame.forward * v.z);
}

// The key light's direction (unit, toward the light) in world space for this camera.
inline glm::dvec3 light_direction(const CameraFrame& frame, const ShadingSettings& lighting) {
  return view_to_world(frame, lighting.light_in_view);
}

// What the unshadowed part of local shading reads besides the settings, once per frame: the
// extra lights' directions (unit, toward each, in the frame of the rays) and the rotation from
// that frame into world space, where the environment map lies (CameraSpec::box_axes).
struct UnshadowedLights {
  std::vector<glm::dvec3> directions;
  glm::dmat3 world_from_box{1.0};
};
inline UnshadowedLights unshadowed_lights(const CameraFrame& frame, const CameraSpec& camera,
                                          const ShadingSettings& lighting) {
  UnshadowedLights lights;
  for (const ShadingLight& l : lighting.extra_lights) lights.directions.push_back(view_to_world(frame, l.direction_in_view));
  lights.world_from_box = camera.box_axes;
  return lights;
}

// Blinn-Phong's half vector h = normalize(l + v), v = -ray direction. The light straight behind
// the volume has no half vector; its highlight is taken along l.
inline glm::dvec3 blinn_phong_half_vector(const glm::dvec3& light, const glm::dvec3& ray_direction) {
  const glm::dvec3 half = light - ray_direction;
  return glm::dot(half, half) > 1e-12 ? glm::normalize(half) : light;
}

// Two-sided Blinn-Phong factor f_s = ka + kd |n.l| + ks |n.h|^p with n = -grad f / |grad f|,
// h = normalize(l + v), v = -ray direction (seed ch. 8). A zero gradient faces the viewer.
inline double blinn_phong(const glm::dvec3& gradient, const glm::dvec3& ray_direction, const glm::dvec3& light,
                          const ShadingSettings& lighting) {
  const double len = glm::length(gradient);
  const glm::dvec3 n = len > 1e-20 ? -gradient / len : -ray_direction;
  const glm::dvec3 h = blinn_phong_half_vector(light, ray_direction);
  return lighting.ambient + lighting.diffuse * std::abs(glm::dot(n, light)) +
         lighting.specular * std::pow(std::abs(glm::dot(n, h)), lighting.shininess);
}

// The part of f_s that no shadow attenuates (render/frame_settings.h ShadingSettings): the
// extra lights' c_i (kd |n.l_i| + ks |n.h_i|^p) and the environment's reflectivity E(R), with
// R the ray direction reflected about the normal turned toward the viewer.
inline glm::dvec3 unshadowed_shading(const glm::dvec3& gradient, const glm::dvec3& ray_direction,
                                     const UnshadowedLights& lights, const ShadingSettings& lighting) {
  const double len = glm::length(gradient);
  const glm::dvec3 n = len > 1e-20 ? -gradient / len : -ray_direction;
  glm::dvec3 f(0.0);
  for (std::size_t i = 0; i < lights.directions.size(); ++i) {
    const glm::dvec3& l = lights.directions[i];
    const glm::dvec3 h = blinn_phong_half_vector(l, ray_direction);
    f += lighting.extra_lights[i].color *
         (lighting.diffuse * std::abs(glm::dot(n, l)) + lighting.specular * std::pow(std::abs(glm::dot(n, h)), lighting.shininess));
  }
  if (lighting.environment) {
    const glm::dvec3 facing = glm::dot(n, ray_direction) > 0.0 ? -n : n;
    const glm::dvec3 r = ray_direction - 2.0 * glm::dot(ray_direction, facing) * facing;
    f += lighting.reflectivity * lighting.environment->radiance(lights.world_from_box * r);
  }
  return f;
}

// Henyey-Greenstein phase function of the angle between the light's travel (-l) and the view
// (-ray direction), cos_angle = dot(l, ray direction), scaled to peak 1 so that a sample never
// receives more light than arrives there: P = ((1 - |g|)^2 / (1 + g^2 - 2 g cos))^(3/2).
// g = 0 gives 1 everywhere; g > 0 favours light scattered forward (the light behind the volume).
inline double henyey_greenstein_peak1(double cos_angle, double g) {
  const double a = (1.0 - std::abs(g)) * (1.0 - std::abs(g));
  return std::pow(a / std::max(1.0 + g * g - 2.0 * g * cos_angle, 1e-12), 1.5);
}

}  // namespace tfwb
