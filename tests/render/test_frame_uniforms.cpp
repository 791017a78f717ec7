// The FrameUniforms block and the texture units, declared once in C++: the offsets GL reports
// for the block's members in the compiled slice programs are the C++ struct's, the block is no
// larger than the struct, and every active sampler is bound to the unit the C++ table gives it.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "render/gl/gl_api.h"
#include "render/slicer/frame_plan.h"
#include "render/slicer/frame_uniforms.h"
#include "render/slicer/program_cache.h"
#include "render/slicer/texture_units.h"
#include "support/gl_test_fixture.h"

namespace tfwb {
namespace {

class FrameUniformsTest : public test::GlContextTest {};

// Programs of several variants: every mode, 1D and 2D TFs (over g and over a y axis), shading,
// lit eye and light passes,
// the light map's init, the slab passes, the cubic filters and early termination's mask.
std::vector<GLuint> programs(ProgramCache& cache) {
  std::vector<GLuint> p;
  ShaderVariant v;
  for (RenderMode mode : {RenderMode::Post, RenderMode::Preint, RenderMode::Preclass, RenderMode::Mip, RenderMode::Iso}) {
    v.mode = mode;
    v.needs_gradient = mode == RenderMode::Iso;
    p.push_back(cache.get(shader_defines(v, ShaderPass::Eye), fragment_shader(ShaderPass::Eye)).id());
  }
  v = {};
  v.tf_2d = v.shading = v.surface_scalar = v.needs_gradient = v.slice_depth_order = true;
  v.samples_per_slab = 4;
  p.push_back(cache.get(shader_defines(v, ShaderPass::SlabEntry), fragment_shader(ShaderPass::SlabEntry)).id());
  v.tf_2d = false;
  v.interior_read = CorrectedTfRead::Nearest;
  p.push_back(cache.get(shader_defines(v, ShaderPass::SlabInterior), fragment_shader(ShaderPass::SlabInterior)).id());
  v = {};
  v.mode = RenderMode::Preint;
  v.eye_lit = v.translucent = v.point_light = v.light_perspective = true;
  v.preint_integrals = true;
  p.push_back(cache.get(shader_defines(v, ShaderPass::Eye), fragment_shader(ShaderPass::Eye)).id());
  p.push_back(cache.get(shader_defines(v, ShaderPass::Light), fragment_shader(ShaderPass::Light)).id());
  p.push_back(cache.get(shader_defines(v, ShaderPass::LightInit), fragment_shader(ShaderPass::LightInit)).id());
  v.preint_integrals = v.point_light = v.light_perspective = false;  // lit preint from tables, 1D and 2D TFs
  p.push_back(cache.get(shader_defines(v, ShaderPass::Eye), fragment_shader(ShaderPass::Eye)).id());
  v.tf_2d = v.needs_gradient = true;
  p.push_back(cache.get(shader_defines(v, ShaderPass::Eye), fragment_shader(ShaderPass::Eye)).id());
  v.eye_lit = v.translucent = false;
  p.push_back(cache.get(shader_defines(v, ShaderPass::Eye), fragment_shader(ShaderPass::Eye)).id());
  v.y_axis = v.eye_lit = v.translucent = true;  // a multivariate 2D TF's y, lit: the eye and light passes
  p.push_back(cache.get(shader_defines(v, ShaderPass::Eye), fragment_shader(ShaderPass::Eye)).id());
  p.push_back(cache.get(shader_defines(v, ShaderPass::Light), fragment_shader(ShaderPass::Light)).id());
  v = {};  // the cubic filters, shaded post (the B-spline's coefficients, Catmull-Rom's voxel reads)
  v.shading = v.needs_gradient = true;
  for (ReconstructionFilter filter : {ReconstructionFilter::BSpline, ReconstructionFilter::CatmullRom}) {
    v.filter = filter;
    p.push_back(cache.get(shader_defines(v, ShaderPass::Eye), fragment_shader(ShaderPass::Eye)).id());
  }
  v = {};  // three extra lights and a reflection map: shaded preint lit by shadows, and iso
  v.mode = RenderMode::Preint;
  v.shading = v.needs_gradient = v.eye_lit = true;
  v.extra_lights = 3;
  v.environment = true;
  p.push_back(cache.get(shader_defines(v, ShaderPass::Eye), fragment_shader(ShaderPass::Eye)).id());
  v.mode = RenderMode::Iso;
  v.shading = v.eye_lit = false;
  p.push_back(cache.get(shader_defines(v, ShaderPass::Eye), fragment_shader(ShaderPass::Eye)).id());
  p.push_back(cache.get({}, "saturated_mask.frag.glsl").id());
  return p;
}

TEST_F(FrameUniformsTest, GlReportsTheCppOffsetsOfTheBlock) {
  const GlApi& gl = context().gl();
  ProgramCache cache(gl);
  int checked = 0;
  for (GLuint program : programs(cache)) {
    const GLuint block = gl.GetProgramResourceIndex(program, GL_UNIFORM_BLOCK, "FrameUniforms");
    if (block == GL_INVALID_INDEX) continue;  // a program that reads none of it (the mask)
    const GLenum size_property = GL_BUFFER_DATA_SIZE, binding_property = GL_BUFFER_BINDING;
    GLint size = 0, binding = -1;
    gl.GetProgramResourceiv(program, GL_UNIFORM_BLOCK, block, 1, &size_property, 1, nullptr, &size);
    gl.GetProgramResourceiv(program, GL_UNIFORM_BLOCK, block, 1, &binding_property, 1, nullptr, &binding);
    EXPECT_LE(static_cast<std::size_t>(size), sizeof(FrameUniforms));
    EXPECT_EQ(binding, static_cast<GLint>(kFrameUniformsBinding));
    for (const UniformMember& m : kFrameUniformMembers) {
      const std::string name(m.name);
      const GLuint index = gl.GetProgramResourceIndex(program, GL_UNIFORM, name.c_str());
      ASSERT_NE(index, GL_INVALID_INDEX) << name << ": std140 keeps every member of the block active";
      const GLenum offset_property = GL_OFFSET;
      GLint offset = -1;
      gl.GetProgramResourceiv(program, GL_UNIFORM, index, 1, &offset_property, 1, nullptr, &offset);
      EXPECT_EQ(offset, static_cast<GLint>(m.offset)) << name;
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

TEST_F(FrameUniformsTest, EverySamplerIsBoundToItsUnit) {
  const GlApi& gl = context().gl();
  ProgramCache cache(gl);
  std::vector<bool> seen(kTextureUnits.size(), false);
  for (GLuint program : programs(cache))
    for (const TextureUnitEntry& e : kTextureUnits) {
      const GLint location = gl.GetUniformLocation(program, std::string(e.sampler).c_str());
      if (location < 0) continue;  // not read by this variant
      GLint unit = -1;
      gl.GetUniformiv(program, location, &unit);
      EXPECT_EQ(unit, static_cast<GLint>(e.unit)) << e.sampler;
      seen[e.unit] = true;
    }
  for (const TextureUnitEntry& e : kTextureUnits) EXPECT_TRUE(seen[e.unit]) << e.sampler << " is read by no variant tested";
}

TEST(FrameUniformsGlsl, DeclaresEveryMemberInOrder) {
  const std::string text = frame_uniforms_glsl();
  std::size_t at = text.find("uniform FrameUniforms {");
  ASSERT_NE(at, std::string::npos);
  for (const UniformMember& m : kFrameUniformMembers) {
    std::string member(" ");
    member.append(m.type).append(" ").append(m.name).append(";");
    const std::size_t next = text.find(member, at);
    ASSERT_NE(next, std::string::npos) << m.name;
    at = next;
  }
  EXPECT_TRUE(frame_uniforms_match_std140());
}

}  // namespace
}  // namespace tfwb
