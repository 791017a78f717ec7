// Lit frames by half-angle slicing (render/slicer/compositor_half_angle.h).
#include "render/slicer/compositor_half_angle.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>

#include "render/slicer/texture_units.h"

namespace tfwb {
namespace {

// The light buffers start as the light: its colour (times the map), optical depth 0. A light
// map is drawn into them with the clip-space triangle at `init_first` (light_color and
// light_buffer_texel from the frame's uniforms).
void init_light_buffers(const SliceFrame& f, LightResources& lights, int init_first) {
  const GlApi& gl = f.gl;
  const GlobalLightSettings& ls = f.settings.global_light;
  const bool translucent = f.plan.translucent;
  if (ls.light_map) {
    const GLuint init = f.program(ShaderPass::LightInit);
    const glm::mat4 identity(1.f);
    gl.ProgramUniformMatrix4fv(init, gl.GetUniformLocation(init, "world_to_clip"), 1, GL_FALSE, glm::value_ptr(identity));
    gl.Disable(GL_BLEND);
    gl.UseProgram(init);
    for (const LightBuffer& b : lights.buffers) {
      b.bind();
      gl.DrawArrays(GL_TRIANGLES, init_first, 3);
    }
    return;
  }
  for (const LightBuffer& b : lights.buffers) {
    b.bind();
    // Translucent: the indirect light as optical depth, -ln of its intensity.
    auto channel = [&](double c) { return translucent ? float(-std::log(std::max(c, 1e-30))) : float(c); };
    gl.ClearColor(channel(ls.color.x), channel(ls.color.y), channel(ls.color.z), 0.f);
    gl.Clear(GL_COLOR_BUFFER_BIT);
  }
}

}  // namespace

FrameSteps composite_half_angle(const SliceFrame& f, LightResources& lights) {
  const GlApi& gl = f.gl;
  const FramePlan& plan = f.plan;
  const HalfAngleSlicing& h = *plan.half_angle;
  const SliceStack& stack = plan.stack;
  const SliceStack light_stack = covering_slices_along(plan.extent_mm, h.light_frame, plan.axis, plan.slice_spacing_mm,
                                                       pixel_size_mm(h.light_frame));
  SliceTriangles eye = slice_triangle_ranges(stack);
  const SliceTriangles light_slices = slice_triangle_ranges(light_stack);
  // One vertex buffer: the eye's slices, the light's slices, and a clip-space triangle that
  // covers the light buffer (for initialising it from a light map).
  const int light_base = static_cast<int>(eye.xyz.size() / 3);
  eye.xyz.insert(eye.xyz.end(), light_slices.xyz.begin(), light_slices.xyz.end());
  const int init_first = static_cast<int>(eye.xyz.size() / 3);
  for (float v : {-1.f, -1.f, 0.f, 3.f, -1.f, 0.f, -1.f, 3.f, 0.f}) eye.xyz.push_back(v);
  f.upload(eye.xyz);

  const GLuint light_map = lights.light_map_for(gl, f.settings.global_light);
  gl.BindTextureUnit(kLightMapUnit, light_map);
  init_light_buffers(f, lights, init_first);

  const GLuint program = f.program(ShaderPass::Eye);
  const GLuint light_program = f.program(ShaderPass::Light);
  const GLint slice_index_location = gl.GetUniformLocation(light_program, "slice_index");
  const GLint copy_only_location = gl.GetUniformLocation(light_program, "copy_only");
  gl.ProgramUniform1i(light_program, copy_only_location, 0);
  gl.BlendEquation(GL_FUNC_ADD);
  std::size_t current = 0;
  const std::size_t n = stack.depths.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = n - 1 - i;  // the light's front to back: largest depth first
    if (f.in_steps && i > 0) {
      co_yield SliceDrawn{};  // after a slice's eye and light passes
      gl.BindTextureUnit(kLightMapUnit, light_map);
      gl.BlendEquation(GL_FUNC_ADD);
    }
    f.target.bind();
    gl.Enable(GL_BLEND);
    if (h.eye_front_to_back)
      gl.BlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);  // under: C += (1 - A) C_i, A += (1 - A) alpha_i
    else
      gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // over, back to front
    gl.UseProgram(program);
    gl.BindTextureUnit(kLightBufferUnit, lights.buffers[current].texture());
    if (eye.count[k] > 0) gl.DrawArrays(GL_TRIANGLES, eye.first[k], eye.count[k]);
    if (i + 1 == n) break;  // no slice left to light
    gl.UseProgram(light_program);
    gl.ProgramUniform1i(light_program, slice_index_location, static_cast<GLint>(k));
    const int first = light_base + light_slices.first[k], count = light_slices.count[k];
    if (!plan.translucent) {
      // The slab's optical depth along each light ray adds to the buffer's; the colour stays.
      lights.buffers[0].bind();
      gl.BindTextureUnit(kLightBufferUnit, 0);
      gl.BlendFuncSeparate(GL_ZERO, GL_ONE, GL_ONE, GL_ONE);
      if (count > 0) gl.DrawArrays(GL_TRIANGLES, first, count);
    } else {
      // Ping-pong: read the current buffer, write the next. The next one still holds the state
      // before the previous slice, which changed only under that slice's polygon: copying the
      // current buffer there first, then drawing this slice, makes the next buffer whole.
      const std::size_t next = 1 - current;
      lights.buffers[next].bind();
      gl.Disable(GL_BLEND);
      gl.BindTextureUnit(kLightBufferUnit, lights.buffers[current].texture());
      if (i > 0 && light_slices.count[k + 1] > 0) {
        gl.ProgramUniform1i(light_program, copy_only_location, 1);
        gl.DrawArrays(GL_TRIANGLES, light_base + light_slices.first[k + 1], light_slices.count[k + 1]);
        gl.ProgramUniform1i(light_program, copy_only_location, 0);
      }
      if (count > 0) gl.DrawArrays(GL_TRIANGLES, first, count);
      current = next;
    }
  }
  gl.BindTextureUnit(kLightBufferUnit, 0);
  lights.last_buffer = current;
}

}  // namespace tfwb
