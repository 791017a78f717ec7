// The uniforms every pass of a frame shares (render/slicer/frame_uniforms.h).
#include "render/slicer/frame_uniforms.h"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <numbers>

#include "render/optics.h"

namespace tfwb {

std::string frame_uniforms_glsl() {
  std::string text = "layout(std140, binding = " + std::to_string(kFrameUniformsBinding) + ") uniform FrameUniforms {\n";
  for (const UniformMember& m : kFrameUniformMembers) text += "  " + std::string(m.type) + " " + std::string(m.name) + ";\n";
  return text + "};\n";
}

namespace {

// The extra lights and the reflection map (render/optics.h unshadowed_shading).
void set_unshadowed_lights(FrameUniforms& u, const FramePlan& plan, const FrameSettings& settings) {
  const UnshadowedLights lights = unshadowed_lights(plan.frame, settings.camera, settings.local_shading);
  glm::vec4* directions[] = {&u.extra_light_dir_0, &u.extra_light_dir_1, &u.extra_light_dir_2};
  glm::vec4* colors[] = {&u.extra_light_color_0, &u.extra_light_color_1, &u.extra_light_color_2};
  for (std::size_t i = 0; i < lights.directions.size() && i < kMaxExtraLights; ++i) {
    *directions[i] = glm::vec4(glm::vec3(lights.directions[i]), 0.f);
    *colors[i] = glm::vec4(glm::vec3(settings.local_shading.extra_lights[i].color), 0.f);
  }
  u.world_from_box = glm::mat4(glm::mat3(lights.world_from_box));
  u.reflectivity = float(settings.local_shading.reflectivity);
}

}  // namespace

FrameUniforms make_frame_uniforms(const FramePlan& plan, const FrameSettings& settings, const LoadedScene& loaded) {
  FrameUniforms u;
  const glm::dvec3& extent = plan.extent_mm;
  const SliceStack& stack = plan.stack;
  u.box_extent_mm = glm::vec3(extent);
  u.inv_box_extent_mm = glm::vec3(float(1.0 / extent.x), float(1.0 / extent.y), float(1.0 / extent.z));
  u.scalar_scale = float(loaded.scalar_scale);
  u.y_scale = float(loaded.y_scale);
  u.slice_axis = glm::vec3(plan.axis);
  u.slice_spacing_mm = float(plan.slice_spacing_mm);
  u.min_slice_depth = stack.depths.empty() ? 0.f : float(stack.depths.front());
  u.max_slice_depth = stack.depths.empty() ? 0.f : float(stack.depths.back());
  u.slice_count = float(stack.depths.size());
  u.inv_tf_l0_mm = float(1.0 / loaded.tf_l0_mm);
  u.preint_size = float(loaded.preint_size);
  u.preint_gradient_bins = float(loaded.preint_gradient_bins);
  u.preint_length_mm = float(loaded.preint_length_mm);
  u.preint_node_spacing = loaded.preint_size > 1 ? float(1.0 / double(loaded.preint_size - 1)) : 0.f;
  u.corrected_tf_size = float(plan.corrected_tf_entries);
  u.iso_value = float(settings.iso_value);
  u.iso_color = glm::vec3(settings.iso_color);
  u.light_dir = glm::vec3(plan.shading_light);
  const ShadingSettings& l = settings.local_shading;
  u.lighting = glm::vec4(float(l.ambient), float(l.diffuse), float(l.specular), float(l.shininess));
  u.tf_size = loaded.tf_size;
  u.tf_shading_weight = loaded.tf_shading_weight;
  u.gradient_offset = glm::vec3(float(1.0 / double(loaded.dims[0])), float(1.0 / double(loaded.dims[1])),
                                float(1.0 / double(loaded.dims[2])));
  u.gradient_factor = glm::vec3(loaded.gradient_factor);
  const ClipSettings& clip = settings.clip;
  u.clip_lo = clip.crop ? glm::vec3(clip.crop_lo) : glm::vec3(-1e30f);
  u.clip_hi = clip.crop ? glm::vec3(clip.crop_hi) : glm::vec3(1e30f);
  u.clip_plane_normal = clip.plane ? glm::vec3(clip.plane_normal) : glm::vec3(0.f);
  u.clip_plane_offset = clip.plane ? float(clip.plane_offset) : 0.f;
  set_unshadowed_lights(u, plan, settings);
  if (!plan.lit) return u;
  const HalfAngleSlicing& h = *plan.half_angle;
  const GlobalLightSettings& ls = settings.global_light;
  u.light_world_to_clip = glm::mat4(h.light_frame.projection_matrix() * h.light_frame.view());
  u.light_pos_mm = glm::vec3(h.light_position_mm);
  u.light_color = glm::vec3(ls.color);
  const float texel = 1.f / static_cast<float>(h.light_frame.width);
  u.light_buffer_texel = glm::vec2(texel, texel);
  u.light_half_extent = float(h.light_frame.half_width);
  u.blur_tan_half = float(std::tan(0.5 * ls.blur_angle_deg * std::numbers::pi / 180.0));
  u.phase_g = float(ls.phase_g);
  return u;
}

void set_ray_uniforms(const GlApi& gl, GLuint prog, const FramePlan& plan, const CameraFrame& rays) {
  auto loc = [&](const char* name) { return gl.GetUniformLocation(prog, name); };
  const glm::mat4 world_to_clip = glm::mat4(rays.projection_matrix() * rays.view());
  gl.ProgramUniformMatrix4fv(prog, loc("world_to_clip"), 1, GL_FALSE, glm::value_ptr(world_to_clip));
  gl.ProgramUniform3f(prog, loc("eye_mm"), float(rays.eye.x), float(rays.eye.y), float(rays.eye.z));
  const glm::dvec3& f = rays.forward;
  gl.ProgramUniform3f(prog, loc("view_forward"), float(f.x), float(f.y), float(f.z));
  // The shader's inverse_direction() and step_length() for the orthographic rays, once per pass.
  auto inverse = [](double c) { return float(1.0 / (std::abs(c) > 1e-20 ? c : 1e-20)); };
  gl.ProgramUniform3f(prog, loc("view_forward_inv"), inverse(f.x), inverse(f.y), inverse(f.z));
  gl.ProgramUniform1f(prog, loc("view_step_length_mm"), float(plan.slice_spacing_mm / std::abs(glm::dot(f, plan.axis))));
  const glm::dvec3 half_vector = blinn_phong_half_vector(plan.shading_light, f);
  gl.ProgramUniform3f(prog, loc("view_half_vector"), float(half_vector.x), float(half_vector.y), float(half_vector.z));
}

}  // namespace tfwb
