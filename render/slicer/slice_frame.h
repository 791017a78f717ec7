#pragma once
// What the compositors (render/slicer/compositor_*.h) draw a frame with: its plan, the target,
// the vertex buffer the slices go into, and its programs with the uniforms set.
#include <functional>

#include "render/frame_settings.h"
#include "render/gl/gl_api.h"
#include "render/gl/render_target.h"
#include "render/slicer/frame_plan.h"
#include "render/slicer/slab_passes.h"
#include "render/slicer/slice_geometry.h"

namespace tfwb {

struct FrameInfo;

struct SliceFrame {
  const GlApi& gl;
  const FrameSettings& settings;
  const FramePlan& plan;
  const RenderTarget& target;
  GLuint vertex_buffer = 0;
  const SlicePolygons* skipped = nullptr;  // skipping: the visible bricks' polygons per slice
  // Drawn in steps (render/slicer/frame_steps.h): the compositor suspends after each slice.
  bool in_steps = false;
  // The program for `pass` with its uniforms set (and the interior's corrected table bound).
  std::function<GLuint(ShaderPass)> program;
  // A program of the early-termination mask shader, its uniforms left to the caller.
  std::function<GLuint()> mask_program;

  // Uploads `xyz` (x y z per vertex) as the frame's vertices.
  void upload(const std::vector<float>& xyz) const;
  // The three passes' triangles: the pieces overlap by an eighth of a pixel, far more than the
  // rasterizer's rounding; with ring faces the rings are the box's faces
  // (render/slicer/slab_passes.h box_face_triangles).
  SlabPassTriangles slab_passes() const;
};

}  // namespace tfwb
