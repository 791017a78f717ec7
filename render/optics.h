#pragma once
// The per-sample optics both renderers evaluate (render/shaders/slice.frag holds the GLSL twin):
// Blinn-Phong shading and the light direction. Extinction, opacity correction and the surface
// scalar come from classify/optical_model.h.
#include <glm/glm.hpp>

#include <cmath>

#include "render/camera.h"
#include "render/frame_settings.h"

namespace tfwb {

// The light direction (unit, toward the light) in world space for this camera.
inline glm::dvec3 light_direction(const CameraFrame& frame, const BlinnPhong& lighting) {
  const glm::dvec3 v = glm::normalize(lighting.light_in_view);
  return glm::normalize(frame.right * v.x + frame.up * v.y - frame.forward * v.z);
}

// Two-sided Blinn-Phong factor f_s = ka + kd |n.l| + ks |n.h|^p with n = -grad f / |grad f|,
// h = normalize(l + v), v = -ray direction (seed ch. 8). A zero gradient faces the viewer.
inline double blinn_phong(const glm::dvec3& gradient, const glm::dvec3& ray_direction, const glm::dvec3& light,
                          const BlinnPhong& lighting) {
  const double len = glm::length(gradient);
  const glm::dvec3 n = len > 1e-20 ? -gradient / len : -ray_direction;
  const glm::dvec3 h = glm::normalize(light - ray_direction);
  return lighting.ambient + lighting.diffuse * std::abs(glm::dot(n, light)) +
         lighting.specular * std::pow(std::abs(glm::dot(n, h)), lighting.shininess);
}

}  // namespace tfwb
