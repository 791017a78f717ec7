// Unlit frames front to back with early ray termination (render/slicer/compositor_front_to_back.h).
#include "render/slicer/compositor_front_to_back.h"

#include <glm/gtc/type_ptr.hpp>

#include "render/slicer/slice_renderer.h"
#include "render/slicer/texture_units.h"

namespace tfwb {
namespace {

// One draw: `count` vertices from `first` with `program`, the slabs of one slice (or of a ring
// pass): `samples` along each ray it reaches.
struct Draw {
  unsigned program = 0;
  int first = 0, count = 0;
  int samples = 1;
  bool writes_depth = true;  // false: the box's faces (render/slicer/slab_passes.h box_face_triangles)
};

// The polygon covering every ray through the box, in the plane of the front-most slice: where
// early ray termination's mask is drawn.
std::vector<glm::dvec3> whole_box_cover(const FramePlan& plan) {
  const SliceStack& stack = plan.stack;
  if (stack.depths.empty()) return {};
  const glm::dvec3& extent = plan.extent_mm;
  const glm::dvec2 range = box_depth_range(extent, stack.axis);
  return box_cell_cover_polygon({-0.5 * extent, 0.5 * extent}, plan.frame, stack.axis, stack.depths.back(), range.x,
                                range.y, plan.pixel_size_mm);
}

// Appends the mask's triangles to `xyz`: over `mask` (world space), or a clip-space triangle over
// the viewport when it is empty.
void append_mask(std::vector<float>& xyz, const std::vector<glm::dvec3>& mask) {
  if (mask.empty()) {
    for (float v : {-1.f, -1.f, 0.f, 3.f, -1.f, 0.f, -1.f, 3.f, 0.f}) xyz.push_back(v);
    return;
  }
  for (std::size_t i = 1; i + 1 < mask.size(); ++i)
    for (const glm::dvec3* p : {&mask[0], &mask[i], &mask[i + 1]})
      for (int c = 0; c < 3; ++c) xyz.push_back(static_cast<float>((*p)[c]));
}

// The slices front to back under the "under" operator (C += (1 - A) C_i, A += (1 - A) alpha_i),
// each slice at its own depth with GL_GREATER (depth cleared to 0; slice.vert gives nearer slices
// smaller depths), and whenever the draws since the last check hold check_every_samples samples,
// a mask pass into the depth buffer alone sets saturated pixels to depth 1, where no later slice
// passes. `xyz` holds the draws' vertices; `mask` is the polygon the mask is drawn over (empty:
// the whole viewport). Sets `checks` to the number of mask passes. Drawn in steps, each draw is
// a step.
FrameSteps draw_front_to_back(const SliceFrame& f, std::vector<float> xyz, std::vector<Draw> draws,
                              std::vector<glm::dvec3> mask, int& checks) {
  const GlApi& gl = f.gl;
  const EarlyRayTermination& termination = f.settings.early_termination;
  // One vertex buffer: the draws', then the mask's triangles.
  const int mask_first = static_cast<int>(xyz.size() / 3);
  append_mask(xyz, mask);
  const int mask_count = static_cast<int>(xyz.size() / 3) - mask_first;
  f.upload(xyz);

  const GLuint mask_program = f.mask_program();
  const glm::mat4 mask_to_clip = mask.empty() ? glm::mat4(1.f) : glm::mat4(f.plan.frame.projection_matrix() * f.plan.frame.view());
  gl.ProgramUniformMatrix4fv(mask_program, gl.GetUniformLocation(mask_program, "world_to_clip"), 1, GL_FALSE,
                             glm::value_ptr(mask_to_clip));
  gl.ProgramUniform1f(mask_program, gl.GetUniformLocation(mask_program, "saturated_opacity"),
                      static_cast<float>(termination.opacity));

  f.target.bind();
  gl.ClearDepth(0.0);
  gl.Clear(GL_DEPTH_BUFFER_BIT);
  gl.ClearDepth(1.0);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthMask(GL_TRUE);
  checks = 0;
  int samples_since_check = 0;
  // Consecutive draws of one program and adjacent vertices go out as one.
  Draw pending;
  const auto flush = [&] {
    if (pending.count == 0) return;
    f.target.bind();
    gl.DepthFunc(GL_GREATER);
    gl.DepthMask(pending.writes_depth ? GL_TRUE : GL_FALSE);
    gl.Enable(GL_BLEND);
    gl.BlendEquation(GL_FUNC_ADD);
    gl.BlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);
    gl.UseProgram(pending.program);
    gl.DrawArrays(GL_TRIANGLES, pending.first, pending.count);
    gl.DepthMask(GL_TRUE);
    pending.count = 0;
  };
  for (std::size_t i = 0; i < draws.size(); ++i) {
    const Draw& d = draws[i];
    if (pending.count > 0 && (d.program != pending.program || d.first != pending.first + pending.count)) flush();
    if (d.count > 0) {
      if (pending.count == 0) pending = d;
      else pending.count += d.count;
    }
    samples_since_check += d.samples;
    if (samples_since_check >= termination.check_every_samples && i + 1 < draws.size()) {
      flush();
      samples_since_check = 0;
      // The mask: the colour so far is sampled, the depth alone is written.
      f.target.bind_depth_only();
      gl.Disable(GL_BLEND);
      gl.DepthFunc(GL_ALWAYS);
      gl.BindTextureUnit(kCompositedUnit, f.target.texture_name());
      gl.UseProgram(mask_program);
      gl.DrawArrays(GL_TRIANGLES, mask_first, mask_count);
      gl.BindTextureUnit(kCompositedUnit, 0);
      ++checks;
    }
    if (f.in_steps) {
      flush();
      co_yield SliceDrawn{};
      f.target.bind();
      gl.Enable(GL_DEPTH_TEST);
      gl.DepthMask(GL_TRUE);
    }
  }
  flush();
  gl.DepthFunc(GL_LESS);
}

}  // namespace

FrameSteps composite_front_to_back(const SliceFrame& f, FrameInfo& info) {
  const FramePlan& plan = f.plan;
  // The slices nearest first, or the three passes in reverse (the entry ring, the interiors
  // nearest first, the exit ring).
  std::vector<float> xyz;
  std::vector<Draw> draws;
  const auto add = [&](GLuint p, const std::vector<float>& from, std::size_t first_vertex, std::size_t end_vertex) {
    draws.push_back({p, static_cast<int>(xyz.size() / 3), static_cast<int>(end_vertex - first_vertex), plan.samples_per_slab});
    xyz.insert(xyz.end(), from.begin() + 3 * first_vertex, from.begin() + 3 * end_vertex);
  };
  if (plan.slab_passes) {
    SlabPassTriangles passes = f.slab_passes();
    add(f.program(ShaderPass::SlabEntry), passes.entry_ring, 0, passes.entry_ring.size() / 3);
    if (plan.ring_faces) draws.back().writes_depth = false;
    const GLuint interior = f.program(ShaderPass::SlabInterior);
    for (std::size_t k = passes.interior_first.size() - 1; k-- > 0;)
      add(interior, passes.interior, passes.interior_first[k], passes.interior_first[k + 1]);
    add(f.program(ShaderPass::SlabExit), passes.exit_ring, 0, passes.exit_ring.size() / 3);
    if (plan.ring_faces) draws.back().writes_depth = false;
  } else {
    const GLuint program = f.program(ShaderPass::Eye);
    const SliceTriangles slices = f.skipped ? slice_triangle_ranges(*f.skipped) : slice_triangle_ranges(plan.stack);
    for (std::size_t i = slices.first.size(); i-- > 0;) add(program, slices.xyz, slices.first[i], slices.first[i] + slices.count[i]);
  }
  const bool eye_cuts_box = plan.stack.last_is_frustum_section;
  return draw_front_to_back(f, std::move(xyz), std::move(draws), eye_cuts_box ? std::vector<glm::dvec3>{} : whole_box_cover(plan),
                            info.termination_checks);
}

}  // namespace tfwb
