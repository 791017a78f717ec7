// What the compositors draw a frame with (render/slicer/slice_frame.h).
#include "render/slicer/slice_frame.h"

namespace tfwb {

void SliceFrame::upload(const std::vector<float>& xyz) const {
  gl.NamedBufferData(vertex_buffer, static_cast<GLsizeiptr>(xyz.size() * sizeof(float)), xyz.data(), GL_STREAM_DRAW);
}

SlabPassTriangles SliceFrame::slab_passes() const {
  SlabPassTriangles passes = split_slab_passes(plan.extent_mm, plan.stack, *skipped, plan.pixel_size_mm / 8.0);
  if (plan.ring_faces) {
    passes.entry_ring = box_face_triangles(plan.extent_mm, plan.frame.forward, true);
    passes.exit_ring = box_face_triangles(plan.extent_mm, plan.frame.forward, false);
  }
  return passes;
}

}  // namespace tfwb
