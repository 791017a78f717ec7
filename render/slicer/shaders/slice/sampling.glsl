// Sampling the volume and following the rays: texture coordinates, s, table nodes, the
// pass's ray direction and step, the box interval and a slab's part of it.
vec3 texcoord(vec3 p_mm) { return p_mm * inv_box_extent_mm + 0.5; }

// s at texture coordinate t. A 16-bit volume holds k / 65535 for s = k / levels (scene_data.h).
// FILTER_BSPLINE, FILTER_CATMULL_ROM: the cubic of filters.glsl instead of the texture's own
// trilinear reconstruction.
#if defined(FILTER_BSPLINE) || defined(FILTER_CATMULL_ROM)
float scalar_at(vec3 t) { return filtered_scalar(t); }
#else
float scalar_at(vec3 t) { return texture(scalar_volume, t).r * scalar_scale; }
#endif

// (grad f / g_max, g) at texture coordinate t, wherever a gradient is read. SHADER_GRADIENTS:
// central differences of the trilinear scalar field at +-1 voxel along each axis (the scalar
// texture clamps to its edge voxels), in data units per mm over g_max (gradient_factor), the
// vector shortened to length 1 where longer and g = min(length, 1), as the gradient texture
// holds them per voxel. Inside the volume this is the trilinear interpolation of the voxels'
// central differences (trilinear interpolation commutes with whole-voxel shifts); else the
// gradient texture (render/slicer/scene_data.h GradientVolume). A cubic filter: its own
// derivative (s per voxel; gradient_factor turns a difference over two voxels into grad f / g_max).
#if defined(FILTER_BSPLINE) || defined(FILTER_CATMULL_ROM)
vec4 gradient_at(vec3 t) {
  vec3 d = filtered_derivative(t) * (2.0 * gradient_factor / scalar_scale);
  float len = length(d);
  return vec4(d / max(len, 1.0), min(len, 1.0));
}
#elif defined(SHADER_GRADIENTS)
vec4 gradient_at(vec3 t) {
  vec3 ox = vec3(gradient_offset.x, 0.0, 0.0), oy = vec3(0.0, gradient_offset.y, 0.0), oz = vec3(0.0, 0.0, gradient_offset.z);
  vec3 d = vec3(texture(scalar_volume, t + ox).r - texture(scalar_volume, t - ox).r,
                texture(scalar_volume, t + oy).r - texture(scalar_volume, t - oy).r,
                texture(scalar_volume, t + oz).r - texture(scalar_volume, t - oz).r) * gradient_factor;
  float len = length(d);
  return vec4(d / max(len, 1.0), min(len, 1.0));
}
#else
vec4 gradient_at(vec3 t) { return texture(gradient_volume, t); }
#endif

// The 2D TF's second coordinate at texture coordinate t (with `grad` read there): Y_AXIS: y,
// the y texture's value (a second volume through its y range, render/slicer/scene_data.h
// SceneData::y_axis), stored as the scalar texture is; else g, the gradient's magnitude.
#ifdef Y_AXIS
float tf_y_at(vec3 t) { return texture(y_axis_volume, t).r * y_scale; }
float tf_y(vec3 t, vec4 grad) { return tf_y_at(t); }
#else
float tf_y_at(vec3 t) { return gradient_at(t).a; }
float tf_y(vec3 t, vec4 grad) { return grad.a; }
#endif

// Texture coordinate of x in [0, 1] on a table of n nodes at i / (n - 1) (tf_table.h).
float node_coordinate(float x, float n) { return (clamp(x, 0.0, 1.0) * (n - 1.0) + 0.5) / n; }

// The slab's length along this fragment's ray: the slice spacing over the cosine between the
// ray and the slice axis (exact for planar slices under perspective, seed 5.4/5.5).
float step_length(vec3 dir) { return slice_spacing_mm / abs(dot(dir, slice_axis)); }

// 1 / dir, components within 1e-20 of 0 taken as 1e-20 (the box's faces along the ray are then
// at +-infinity).
vec3 inverse_direction(vec3 dir) { return 1.0 / mix(vec3(1e-20), dir, greaterThan(abs(dir), vec3(1e-20))); }

#ifdef PERSPECTIVE
vec3 ray_direction() { return normalize(world_mm - eye_mm); }
vec3 ray_inverse_direction(vec3 dir) { return inverse_direction(dir); }
float ray_step_length(vec3 dir) { return step_length(dir); }
#else
vec3 ray_direction() { return view_forward; }
vec3 ray_inverse_direction(vec3 dir) { return view_forward_inv; }
float ray_step_length(vec3 dir) { return view_step_length_mm; }
#endif

// The ray interval [t_in, t_out] inside the box, t measured from `origin` along the direction
// whose reciprocal is inv_dir.
vec2 box_interval_inv(vec3 origin, vec3 inv_dir) {
  vec3 a = (-0.5 * box_extent_mm - origin) * inv_dir, b = (0.5 * box_extent_mm - origin) * inv_dir;
  vec3 lo = min(a, b), hi = max(a, b);
  return vec2(max(max(lo.x, lo.y), lo.z), min(min(hi.x, hi.y), hi.z));
}
vec2 box_interval_from(vec3 origin, vec3 dir) { return box_interval_inv(origin, inverse_direction(dir)); }

#ifdef CLIP
// The ray's interval inside the clip region (the crop box and the plane's half-space; C++:
// render/clip.h clip_interval): `slab` cut to it.
vec2 clipped(vec2 slab, vec3 origin, vec3 dir) {
  vec3 inv_dir = inverse_direction(dir);
  vec3 a = (clip_lo - origin) * inv_dir, b = (clip_hi - origin) * inv_dir;
  vec3 lo = min(a, b), hi = max(a, b);
  vec2 keep = vec2(max(max(lo.x, lo.y), lo.z), min(min(hi.x, hi.y), hi.z));
  float along = dot(clip_plane_normal, dir), at = clip_plane_offset - dot(clip_plane_normal, origin);
  if (along > 0.0) keep.y = min(keep.y, at / along);
  else if (along < 0.0) keep.x = max(keep.x, at / along);
  else if (at < 0.0) keep = vec2(1.0, 0.0);
  return vec2(max(slab.x, keep.x), min(slab.y, keep.y));
}
#endif
vec2 box_interval(vec3 dir) { return box_interval_inv(world_mm, ray_inverse_direction(dir)); }

// The slab [t_start, t_end] on the ray from `origin` (a point of the slice's plane) whose box
// interval is `box`: its depth cell, half a step to
// either side (the cells of the extreme slices reach to the box's faces), clipped to the ray's
// box interval. Cells partition the box, so a ray's slabs tile its box interval exactly
// (render/slicer/slice_geometry.h); an empty slab means this ray misses the cell.
vec2 slab_in_box(vec3 origin, vec3 dir, vec2 box) {
  float L = ray_step_length(dir);
  float depth = dot(origin, slice_axis);
  bool min_cell = depth < min_slice_depth + 0.25 * slice_spacing_mm;
  bool max_cell = depth > max_slice_depth - 0.25 * slice_spacing_mm;
  // Along the ray depth falls (toward the back, unlit) or rises: which extreme cell extends
  // toward the ray's start and which toward its end.
  bool falling = dot(dir, slice_axis) < 0.0;
  float t_start = (falling ? max_cell : min_cell) ? box.x : max(box.x, -0.5 * L);
  float t_end = (falling ? min_cell : max_cell) ? box.y : min(box.y, 0.5 * L);
  return vec2(t_start, t_end);
}
