// Unlit frames back to front (render/slicer/compositor_back_to_front.h).
#include "render/slicer/compositor_back_to_front.h"

#include "render/slicer/slice_renderer.h"

namespace tfwb {

void composite_back_to_front(const SliceFrame& f) {
  const GlApi& gl = f.gl;
  const FramePlan& plan = f.plan;
  // The passes' triangles in the order drawn: the exit ring's, the interior's, the entry ring's.
  std::vector<float> triangles;
  int exit_vertices = 0, interior_vertices = 0;
  if (plan.slab_passes) {
    SlabPassTriangles passes = f.slab_passes();
    exit_vertices = static_cast<int>(passes.exit_ring.size() / 3);
    interior_vertices = static_cast<int>(passes.interior.size() / 3);
    triangles = std::move(passes.exit_ring);
    triangles.insert(triangles.end(), passes.interior.begin(), passes.interior.end());
    triangles.insert(triangles.end(), passes.entry_ring.begin(), passes.entry_ring.end());
  } else {
    triangles = f.skipped ? slice_triangle_ranges(*f.skipped).xyz : slice_triangles(plan.stack);
  }
  const int vertices = static_cast<int>(triangles.size() / 3);
  f.upload(triangles);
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
  if (!plan.slab_passes) {
    gl.UseProgram(f.program(ShaderPass::Eye));
    gl.DrawArrays(GL_TRIANGLES, 0, vertices);
    return;
  }
  const auto pass = [&](ShaderPass which, int first, int count) {
    gl.UseProgram(f.program(which));
    // The faces draw each pixel's entry or exit slab once, at no slice's depth.
    const bool faces = plan.ring_faces && which != ShaderPass::SlabInterior;
    if (faces) gl.Disable(GL_DEPTH_TEST);
    if (count > 0) gl.DrawArrays(GL_TRIANGLES, first, count);
    if (faces) gl.Enable(GL_DEPTH_TEST);
  };
  const int entry_first = exit_vertices + interior_vertices;
  pass(ShaderPass::SlabExit, 0, exit_vertices);
  pass(ShaderPass::SlabInterior, exit_vertices, interior_vertices);
  pass(ShaderPass::SlabEntry, entry_first, vertices - entry_first);
}

}  // namespace tfwb
