// Unlit frames back to front (render/slicer/compositor_back_to_front.h).
#include "render/slicer/compositor_back_to_front.h"

#include "render/slicer/slice_renderer.h"

namespace tfwb {
namespace {

// Where each slice's triangles start in slice_triangles(stack), and one entry more.
std::vector<int> slice_firsts(const SliceStack& stack) {
  std::vector<int> first{0};
  for (const auto& polygon : stack.polygons)
    first.push_back(first.back() + 3 * static_cast<int>(polygon.size() >= 3 ? polygon.size() - 2 : 0));
  return first;
}

}  // namespace

FrameSteps composite_back_to_front(const SliceFrame& f) {
  const GlApi& gl = f.gl;
  const FramePlan& plan = f.plan;
  // The passes' triangles in the order drawn: the exit ring's, the interior's, the entry ring's.
  std::vector<float> triangles;
  int exit_vertices = 0, interior_vertices = 0;
  std::vector<int> firsts;  // drawn in steps: where each slice's vertices start, and one more
  if (plan.slab_passes) {
    SlabPassTriangles passes = f.slab_passes();
    exit_vertices = static_cast<int>(passes.exit_ring.size() / 3);
    interior_vertices = static_cast<int>(passes.interior.size() / 3);
    triangles = std::move(passes.exit_ring);
    triangles.insert(triangles.end(), passes.interior.begin(), passes.interior.end());
    triangles.insert(triangles.end(), passes.entry_ring.begin(), passes.entry_ring.end());
    firsts = std::move(passes.interior_first);
  } else if (f.skipped) {
    SliceTriangles slices = slice_triangle_ranges(*f.skipped);
    triangles = std::move(slices.xyz);
    firsts = std::move(slices.first);
    firsts.push_back(static_cast<int>(triangles.size() / 3));
  } else {
    triangles = slice_triangles(plan.stack);
    if (f.in_steps) firsts = slice_firsts(plan.stack);
  }
  const int vertices = static_cast<int>(triangles.size() / 3);
  f.upload(triangles);
  const auto set_state = [&] {
    f.target.bind();
    if (f.skipped) {
      // The polygons of one slice overlap; each slice has its own depth value (slice.vert), nearer
      // for later slices, so a pixel takes each slice's slab once (in the three passes: in the
      // first pass that reaches it).
      gl.Enable(GL_DEPTH_TEST);
      gl.DepthFunc(GL_LESS);
      gl.DepthMask(GL_TRUE);
    }
    gl.Enable(GL_BLEND);
    if (plan.mode == RenderMode::Mip) {
      gl.BlendEquation(GL_MAX);
      gl.BlendFunc(GL_ONE, GL_ONE);
    } else {
      gl.BlendEquation(GL_FUNC_ADD);
      gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied back to front, seed eq. 2.11
    }
  };
  set_state();
  const auto program = [&](ShaderPass which) {
    gl.UseProgram(f.program(which));
    // The faces draw each pixel's entry or exit slab once, at no slice's depth.
    const bool faces = plan.ring_faces && (which == ShaderPass::SlabExit || which == ShaderPass::SlabEntry);
    if (faces) gl.Disable(GL_DEPTH_TEST);
    return faces;
  };
  const auto pass = [&](ShaderPass which, int first, int count) {
    const bool faces = program(which);
    if (count > 0) gl.DrawArrays(GL_TRIANGLES, first, count);
    if (faces) gl.Enable(GL_DEPTH_TEST);
  };
  if (!f.in_steps) {
    if (!plan.slab_passes) {
      pass(ShaderPass::Eye, 0, vertices);
      co_return;
    }
    pass(ShaderPass::SlabExit, 0, exit_vertices);
    pass(ShaderPass::SlabInterior, exit_vertices, interior_vertices);
  } else {
    // Slice by slice: the vertices [firsts[k], firsts[k + 1]) after the exit ring's.
    if (plan.slab_passes) {
      pass(ShaderPass::SlabExit, 0, exit_vertices);
      co_yield SliceDrawn{};
      set_state();
    }
    const ShaderPass slices = plan.slab_passes ? ShaderPass::SlabInterior : ShaderPass::Eye;
    program(slices);
    for (std::size_t k = 0; k + 1 < firsts.size(); ++k) {
      if (firsts[k + 1] > firsts[k]) gl.DrawArrays(GL_TRIANGLES, exit_vertices + firsts[k], firsts[k + 1] - firsts[k]);
      co_yield SliceDrawn{};
      set_state();
      program(slices);
    }
    if (!plan.slab_passes) co_return;
  }
  const int entry_first = exit_vertices + interior_vertices;
  pass(ShaderPass::SlabEntry, entry_first, vertices - entry_first);
}

}  // namespace tfwb
