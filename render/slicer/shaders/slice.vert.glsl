// View-aligned slice polygons, given in world space (mm, box centred at the origin).
layout(location = 0) in vec3 position_mm;
uniform mat4 world_to_clip;
out vec3 world_mm;

#ifdef SLICE_DEPTH_ORDER
// Empty-space skipping draws several, overlapping polygons per slice. Every polygon of slice k
// gets one depth value, nearer for later (nearer) slices: with GL_LESS a pixel takes slice k's
// slab once, however many of its polygons cover it. All of a slice's vertices lie in its plane.
// (slice_axis, slice_spacing_mm, min_slice_depth, slice_count: the FrameUniforms block.)
#endif

void main() {
  world_mm = position_mm;
  gl_Position = world_to_clip * vec4(position_mm, 1.0);
#if defined(RING_FACES)
  // The box's faces (render/slicer/slab_passes.h): behind every slice's depth value, in front of the
  // saturated pixels' 1 of early ray termination, written by none.
  gl_Position.z = (1.0 - 2e-6) * gl_Position.w;
#elif defined(SLICE_DEPTH_ORDER)
  float k = floor((dot(position_mm, slice_axis) - min_slice_depth) / slice_spacing_mm + 0.5);
  gl_Position.z = (1.0 - 2.0 * (k + 1.0) / (slice_count + 1.0)) * gl_Position.w;
#endif
}
