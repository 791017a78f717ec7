#pragma once
// The uniforms every pass of a frame shares, in one std140 uniform block declared once
// (render/slicer/frame_uniforms_fields.h) for C++ (FrameUniforms) and GLSL
// (frame_uniforms_glsl(), prepended to the shaders), with the C++ offsets checked against
// std140's at compile time and against what GL reports in tests/render/test_frame_uniforms.cpp.
// What differs between the passes' rays (the eye's, or the light's in the light pass) is set
// per program (set_ray_uniforms).
#include <glm/glm.hpp>

#include <array>
#include <cstddef>
#include <string>
#include <string_view>

#include "render/frame_settings.h"
#include "render/gl/gl_api.h"
#include "render/slicer/frame_plan.h"

namespace tfwb {
namespace glsl {

using vec2 = glm::vec2;
using vec3 = glm::vec3;
using vec4 = glm::vec4;
using mat4 = glm::mat4;

struct alignas(16) FrameUniforms {
#define X(type, name) type name{};
#include "render/slicer/frame_uniforms_fields.h"
#undef X
};

}  // namespace glsl

using FrameUniforms = glsl::FrameUniforms;

// The uniform buffer binding the block is read from.
inline constexpr unsigned kFrameUniformsBinding = 0;

struct UniformMember {
  std::string_view type, name;
  std::size_t offset;  // in FrameUniforms
};
inline constexpr std::array kFrameUniformMembers{
#define X(type, name) UniformMember{#type, #name, offsetof(FrameUniforms, name)},
#include "render/slicer/frame_uniforms_fields.h"
#undef X
};

// std140's base alignment and size of a member of `type` (the types the block uses).
constexpr std::size_t std140_alignment(std::string_view type) { return type == "float" ? 4 : type == "vec2" ? 8 : 16; }
constexpr std::size_t std140_size(std::string_view type) {
  return type == "float" ? 4 : type == "vec2" ? 8 : type == "vec3" ? 12 : type == "vec4" ? 16 : 64;
}
// Whether every member's C++ offset is the one std140 gives it.
constexpr bool frame_uniforms_match_std140() {
  std::size_t end = 0;
  for (const UniformMember& m : kFrameUniformMembers) {
    const std::size_t a = std140_alignment(m.type);
    const std::size_t offset = (end + a - 1) / a * a;
    if (m.offset != offset) return false;
    end = offset + std140_size(m.type);
  }
  return end <= sizeof(FrameUniforms);
}
static_assert(frame_uniforms_match_std140(), "reorder frame_uniforms_fields.h: C++ packs it unlike std140");

// `layout(std140, binding = kFrameUniformsBinding) uniform FrameUniforms { ... };`
std::string frame_uniforms_glsl();

// The block's values for a frame of `plan`.
FrameUniforms make_frame_uniforms(const FramePlan& plan, const FrameSettings& settings, const LoadedScene& loaded);

// The uniforms of `program` that follow the rays of `rays`: world_to_clip, eye_mm,
// view_forward (and its reciprocal), view_step_length_mm and view_half_vector.
void set_ray_uniforms(const GlApi& gl, GLuint program, const FramePlan& plan, const CameraFrame& rays);

}  // namespace tfwb
