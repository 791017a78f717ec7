// The uniforms every pass of a frame shares (render/slicer/frame_uniforms.h).
#include "render/slicer/frame_uniforms.h"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <numbers>

#include "render/optics.h"

namespace tfwb {

void set_frame_uniforms(const GlApi& gl, GLuint prog, const FramePlan& plan, const FrameSettings& settings,
                        const LoadedScene& loaded, const CameraFrame& rays) {
  auto loc = [&](const char* name) { return gl.GetUniformLocation(prog, name); };
  const glm::dvec3& extent = plan.extent_mm;
  const glm::dvec3& axis = plan.axis;
  const double spacing = plan.slice_spacing_mm;
  const SliceStack& stack = plan.stack;
  const glm::dvec3& light = plan.shading_light;
  const glm::mat4 world_to_clip = glm::mat4(rays.projection_matrix() * rays.view());
  gl.ProgramUniformMatrix4fv(prog, loc("world_to_clip"), 1, GL_FALSE, glm::value_ptr(world_to_clip));
  gl.ProgramUniform3f(prog, loc("box_extent_mm"), float(extent.x), float(extent.y), float(extent.z));
  gl.ProgramUniform3f(prog, loc("inv_box_extent_mm"), float(1.0 / extent.x), float(1.0 / extent.y), float(1.0 / extent.z));
  gl.ProgramUniform3f(prog, loc("eye_mm"), float(rays.eye.x), float(rays.eye.y), float(rays.eye.z));
  const glm::dvec3& f = rays.forward;
  gl.ProgramUniform3f(prog, loc("view_forward"), float(f.x), float(f.y), float(f.z));
  // The shader's inverse_direction() and step_length() for the orthographic rays, once per pass.
  auto inverse = [](double c) { return float(1.0 / (std::abs(c) > 1e-20 ? c : 1e-20)); };
  gl.ProgramUniform3f(prog, loc("view_forward_inv"), inverse(f.x), inverse(f.y), inverse(f.z));
  gl.ProgramUniform1f(prog, loc("view_step_length_mm"), float(spacing / std::abs(glm::dot(f, axis))));
  const glm::dvec3 half_vector = blinn_phong_half_vector(light, f);
  gl.ProgramUniform3f(prog, loc("view_half_vector"), float(half_vector.x), float(half_vector.y), float(half_vector.z));
  gl.ProgramUniform1f(prog, loc("scalar_scale"), float(loaded.scalar_scale));
  gl.ProgramUniform3f(prog, loc("slice_axis"), float(axis.x), float(axis.y), float(axis.z));
  gl.ProgramUniform1f(prog, loc("slice_spacing_mm"), float(spacing));
  gl.ProgramUniform1f(prog, loc("min_slice_depth"), stack.depths.empty() ? 0.f : float(stack.depths.front()));
  gl.ProgramUniform1f(prog, loc("max_slice_depth"), stack.depths.empty() ? 0.f : float(stack.depths.back()));
  gl.ProgramUniform1f(prog, loc("slice_count"), float(stack.depths.size()));
  gl.ProgramUniform1f(prog, loc("inv_tf_l0_mm"), float(1.0 / loaded.tf_l0_mm));
  gl.ProgramUniform1f(prog, loc("preint_size"), float(loaded.preint_size));
  gl.ProgramUniform1f(prog, loc("preint_gradient_bins"), float(loaded.preint_gradient_bins));
  gl.ProgramUniform1f(prog, loc("preint_length_mm"), float(loaded.preint_length_mm));
  gl.ProgramUniform1f(prog, loc("preint_node_spacing"), loaded.preint_size > 1 ? float(1.0 / double(loaded.preint_size - 1)) : 0.f);
  gl.ProgramUniform1f(prog, loc("iso_value"), float(settings.iso_value));
  gl.ProgramUniform3f(prog, loc("iso_color"), float(settings.iso_color.x), float(settings.iso_color.y), float(settings.iso_color.z));
  gl.ProgramUniform3f(prog, loc("light_dir"), float(light.x), float(light.y), float(light.z));
  const BlinnPhong& l = settings.lighting;
  gl.ProgramUniform4f(prog, loc("lighting"), float(l.ambient), float(l.diffuse), float(l.specular), float(l.shininess));
  gl.ProgramUniform2f(prog, loc("tf_size"), loaded.tf_size.x, loaded.tf_size.y);
  gl.ProgramUniform1f(prog, loc("tf_shading_weight"), loaded.tf_shading_weight);
  if (!plan.lit) return;
  const HalfAngleSlicing& h = *plan.half_angle;
  const LightingSettings& ls = settings.light;
  const glm::mat4 light_world_to_clip = glm::mat4(h.light_frame.projection_matrix() * h.light_frame.view());
  gl.ProgramUniformMatrix4fv(prog, loc("light_world_to_clip"), 1, GL_FALSE, glm::value_ptr(light_world_to_clip));
  gl.ProgramUniform3f(prog, loc("light_pos_mm"), float(h.light_position_mm.x), float(h.light_position_mm.y),
                      float(h.light_position_mm.z));
  gl.ProgramUniform3f(prog, loc("light_color"), float(ls.color.x), float(ls.color.y), float(ls.color.z));
  const float texel = 1.f / static_cast<float>(h.light_frame.width);
  gl.ProgramUniform2f(prog, loc("light_buffer_texel"), texel, texel);
  gl.ProgramUniform1f(prog, loc("light_half_extent"), float(h.light_frame.half_width));
  gl.ProgramUniform1f(prog, loc("blur_tan_half"), float(std::tan(0.5 * ls.blur_angle_deg * std::numbers::pi / 180.0)));
  gl.ProgramUniform1f(prog, loc("phase_g"), float(ls.phase_g));
}

}  // namespace tfwb
