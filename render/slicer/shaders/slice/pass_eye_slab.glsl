// The eye pass: each fragment's slab, in SLAB_SAMPLES sub-slabs for the classifying modes, or
// MIP's maximum, or iso's surface crossing.
// The eye's slabs, each in SLAB_SAMPLES equal sub-slabs (FrameSettings::samples_per_slab):
// classified as a slab of its own, composited front to back within the fragment. m sub-slabs
// of one slice sample the ray as m slices would, for one slice's rasterization and blending.
// The sub-slabs are written out, not looped over: llvmpipe does not unroll the loop, which then
// ran 1.5 to 2.3 times as long and changed images by up to 6e-4 (bench/RESULTS.md,
// "Renderer as plan and passes").
#ifndef SLAB_SAMPLES
#define SLAB_SAMPLES 1
#endif

// The end of sub-slab i - 1 (the start of sub-slab i) of the slab [front, back].
vec3 sub_slab_end(vec3 front, vec3 back, int i) { return mix(front, back, float(i) / float(SLAB_SAMPLES)); }

// What a pre-integrated sub-slab reads at one of its ends: (s, a 2D TF's g or y, 0, 0).
vec4 scalar_gradient_at(vec3 p_mm) {
  vec3 t = texcoord(p_mm);
#ifdef TF_2D
  return vec4(scalar_at(t), tf_y_at(t), 0.0, 0.0);
#else
  return vec4(scalar_at(t), 0.0, 0.0, 0.0);
#endif
}

#ifdef SHADING
// The colour c of a sample at mid_mm shaded with weight S: the key light's Blinn-Phong, times
// the light arriving there in lit frames (EYE_LIT), plus what no shadow attenuates (the extra
// lights and the environment).
vec3 shaded(vec3 c, float S, vec3 gradient, vec3 dir, vec3 shade_light, vec3 mid_mm) {
  vec3 lit = c * ((1.0 - S) + blinn_phong(gradient, dir, shade_light) * S);
#ifdef EYE_LIT
  lit *= light_at(mid_mm, dir);
#endif
#ifdef UNSHADOWED_SHADING
  lit += c * S * unshadowed_shading(gradient, dir);
#endif
  return lit;
}
#endif

// One function per mode: a classifying mode's sub-slab [a, b] of length d (premultiplied
// RGBA), with the gradient `grad` and shading light read at its midpoint p (texture
// coordinates; mid_mm in box millimetres), or MIP's and iso's whole slab.
#if MODE == MODE_POST
vec4 post_sub_slab(vec3 p, vec3 mid_mm, vec4 grad, vec3 shade_light, float d, vec3 dir) {
  float s = scalar_at(p);
#if CORRECTED_TF_READ != CORRECTED_TF_NONE
  // Within the table's tolerance of correcting the interpolated opacity
  // (classify/tf/corrected_tf_table.h); the entry nearest s is one texel where interpolation reads two.
#if CORRECTED_TF_READ == CORRECTED_TF_NEAREST
  vec4 tf = texelFetch(corrected_tf, int(clamp(s, 0.0, 1.0) * (corrected_tf_size - 1.0) + 0.5), 0);
#else
  vec4 tf = texture(corrected_tf, node_coordinate(s, corrected_tf_size));
#endif
  float alpha = tf.a;
#else
  vec4 tf = tf_lookup(s, tf_y(p, grad));
  float alpha = corrected_alpha(tf.a, d);
#endif
  vec3 c = tf.rgb;
#ifdef SHADING
  float S = shading_weight(s, tf_y(p, grad)) * surface_scalar(grad.a);
  c = shaded(c, S, grad.rgb, dir, shade_light, mid_mm);
#elif defined(EYE_LIT)
  c *= light_at(mid_mm, dir);
#endif
  return vec4(c * alpha, alpha);
}
#endif

#if MODE == MODE_PRECLASS
// A 2D TF's second coordinate at voxel v of the n voxels: Y_AXIS: y; else g as the CPU's
// GradientVolume has it (classify/analysis/gradient.h: central differences, one-sided at the
// borders), from the gradient texture or, SHADER_GRADIENTS, the scalar texture's voxels.
#ifdef Y_AXIS
float voxel_tf_y(ivec3 v, ivec3 n) { return texelFetch(y_axis_volume, v, 0).r * y_scale; }
#elif defined(SHADER_GRADIENTS)
// s at the voxels v - e and v + e (e a unit axis) clamped to the volume: their difference per
// voxel apart, times 2 (one-sided where v is on a border; 0 along a single voxel). Written per
// axis by the caller: a loop writing vector components through its index made llvmpipe's
// compile of the 8-sub-slab shader take minutes.
float voxel_difference(ivec3 v, ivec3 e, ivec3 n) {
  ivec3 lo = clamp(v - e, ivec3(0), n - 1), hi = clamp(v + e, ivec3(0), n - 1);
  ivec3 apart = (hi - lo) * e;
  int span = apart.x + apart.y + apart.z;
  return span > 0 ? (texelFetch(scalar_volume, hi, 0).r - texelFetch(scalar_volume, lo, 0).r) * (2.0 / float(span)) : 0.0;
}
float voxel_tf_y(ivec3 v, ivec3 n) {
  vec3 d = vec3(voxel_difference(v, ivec3(1, 0, 0), n), voxel_difference(v, ivec3(0, 1, 0), n),
                voxel_difference(v, ivec3(0, 0, 1), n));
  return min(length(d * gradient_factor), 1.0);
}
#else
float voxel_tf_y(ivec3 v, ivec3 n) { return texelFetch(gradient_volume, v, 0).a; }
#endif

// (alpha c, alpha) of the TF at voxel v.
vec4 classified_voxel(ivec3 v, ivec3 n) {
  float s = texelFetch(scalar_volume, v, 0).r * scalar_scale;
#ifdef TF_2D
  vec4 tf = tf_lookup(s, voxel_tf_y(v, n));
#else
  vec4 tf = tf_lookup(s, 0.0);
#endif
  return vec4(tf.rgb * tf.a, tf.a);
}

// Pre-classification (seed ch. 6.2) at texture coordinate t: the TF applied at the 8 voxels
// around t and their (alpha c, alpha) interpolated trilinearly, clamped to the edge voxels: what
// a texture of classified voxels would give, without holding one (16 bytes a voxel) or
// classifying the volume again for each TF edit.
vec4 classified_at(vec3 t) {
  ivec3 n = textureSize(scalar_volume, 0);
  vec3 u = t * vec3(n) - 0.5;
  vec3 i = floor(u), f = u - i;
  ivec3 lo = clamp(ivec3(i), ivec3(0), n - 1), hi = clamp(ivec3(i) + 1, ivec3(0), n - 1);
  vec4 z0 = mix(mix(classified_voxel(lo, n), classified_voxel(ivec3(hi.x, lo.y, lo.z), n), f.x),
                mix(classified_voxel(ivec3(lo.x, hi.y, lo.z), n), classified_voxel(ivec3(hi.xy, lo.z), n), f.x), f.y);
  vec4 z1 = mix(mix(classified_voxel(ivec3(lo.xy, hi.z), n), classified_voxel(ivec3(hi.x, lo.y, hi.z), n), f.x),
                mix(classified_voxel(ivec3(lo.x, hi.yz), n), classified_voxel(hi, n), f.x), f.y);
  return mix(z0, z1, f.z);
}

vec4 preclass_sub_slab(vec3 p, vec3 mid_mm, vec4 grad, vec3 shade_light, float d, vec3 dir) {
  vec4 v = classified_at(p);
  float alpha = corrected_alpha(v.a, d);
  vec3 c = v.a > 0.0 ? v.rgb / v.a : vec3(0.0);
#ifdef SHADING
  float S = surface_scalar(grad.a);
  c = shaded(c, S, grad.rgb, dir, shade_light, mid_mm);
#endif
  return vec4(c * alpha, alpha);
}
#endif

#if MODE == MODE_PREINT
// Front and back scalar of the sub-slab, looked up in the pre-integrated table (seed ch. 19-20).
// `front_sg` holds what a reads (scalar_gradient_at) and becomes b's, the next sub-slab's front.
vec4 preint_sub_slab(inout vec4 front_sg, vec3 b, vec3 p, vec3 mid_mm, vec4 grad, vec3 shade_light, float d,
                     vec3 dir) {
  vec4 back_sg = scalar_gradient_at(b);
  float sf = front_sg.x, sb = back_sg.x;
#ifdef PREINT_INTEGRALS
  // Any slab length: the integrals scale with it (no table for one length to rescale).
  vec4 slab_cd = integral_slab(sf, sb, 0.5 * (front_sg.y + back_sg.y), d);
  float slab_alpha = 1.0 - exp(-slab_cd.a);
  vec4 slab_rgba = vec4(slab_cd.rgb * slab_alpha, slab_alpha);
#elif defined(TF_2D)
  // g is taken as constant over the slab, the mean of its ends (classify/preintegration/preintegration_2d.h).
  float g_slab = 0.5 * (front_sg.y + back_sg.y);
  vec4 entry = texture(preint_table_3d, vec3(node_coordinate(sf, preint_size), node_coordinate(sb, preint_size),
                                             node_coordinate(g_slab, preint_gradient_bins)));
#else
  vec4 entry = texture(preint_table, vec2(node_coordinate(sf, preint_size), node_coordinate(sb, preint_size)));
#endif
#ifndef PREINT_INTEGRALS
  // A slab of another length (perspective rays, a ray's first and last slab): scale its optical
  // depth, keeping the table's colour per opacity (seed 19.1's linear dependence on length).
#if SLAB_PASS == SLAB_INTERIOR
  vec4 slab_rgba = preint_table_slab(entry);
#else
  vec4 slab_rgba = preint_rescaled(entry, d);
#endif
#endif
  front_sg = back_sg;
#ifdef SHADING
  float s = scalar_at(p);
  float S = shading_weight(s, tf_y(p, grad)) * surface_scalar(grad.a);
  slab_rgba.rgb = shaded(slab_rgba.rgb, S, grad.rgb, dir, shade_light, mid_mm);
#elif defined(EYE_LIT)
  slab_rgba.rgb *= light_at(mid_mm, dir);  // the light reaching the slab's midpoint
#endif
  return slab_rgba;
}
#endif

#if MODE == MODE_MIP
// Grey with opacity s (premultiplied): over black the plain MIP, over a colour it fades in.
vec4 mip_slab(vec3 front, vec3 back) {
  float s = scalar_at(texcoord(0.5 * (front + back)));
  return vec4(s);
}
#endif

#if MODE == MODE_ISO
// Linear s between the slab's ends finds every crossing between slices (seed ch. 21).
vec4 iso_slab(vec3 front, vec3 back, vec3 dir) {
  float df = scalar_at(texcoord(front)) - iso_value;
  float db = scalar_at(texcoord(back)) - iso_value;
  if ((df > 0.0 && db > 0.0) || (df < 0.0 && db < 0.0) || df == db) discard;
  vec3 hit = mix(front, back, df / (df - db));
  vec4 g = gradient_at(texcoord(hit));
  vec3 f = vec3(blinn_phong(g.rgb, dir, light_dir));
#ifdef UNSHADOWED_SHADING
  f += unshadowed_shading(g.rgb, dir);
#endif
  return vec4(iso_color * f, 1.0);
}
#endif

#if MODE == MODE_POST || MODE == MODE_PRECLASS || MODE == MODE_PREINT
// Composites the sub-slab [a, b] of length d behind `acc` (premultiplied, front to back:
// acc += (1 - acc.a) slab), classified by the frame's mode.
void add_sub_slab(inout vec4 acc, inout vec4 front_sg, vec3 a, vec3 b, float d, vec3 dir) {
  vec3 mid_mm = 0.5 * (a + b);
  vec3 p = texcoord(mid_mm);
#ifdef NEEDS_GRADIENT
  vec4 grad = gradient_at(p);
#else
  vec4 grad = vec4(0.0);
#endif
#ifdef EYE_LIT
  vec3 shade_light = light_direction_at(mid_mm);
#else
  vec3 shade_light = light_dir;
#endif
#if MODE == MODE_POST
  vec4 slab_rgba = post_sub_slab(p, mid_mm, grad, shade_light, d, dir);
#elif MODE == MODE_PRECLASS
  vec4 slab_rgba = preclass_sub_slab(p, mid_mm, grad, shade_light, d, dir);
#else
  vec4 slab_rgba = preint_sub_slab(front_sg, b, p, mid_mm, grad, shade_light, d, dir);
#endif
  acc += (1.0 - acc.a) * slab_rgba;
}
#endif

void main() {
  vec3 dir = ray_direction();
#ifdef RING_FACES
  // world_mm is where the ray enters (SLAB_ENTRY) or leaves (SLAB_EXIT) the box
  // (render/slicer/slab_passes.h box_face_triangles): its slab is that of the slice whose cell holds
  // that point, taken from the ray's point on that slice's plane.
  float face_depth = dot(world_mm, slice_axis);
  // A point on the boundary of two cells goes to the one whose slab it leaves empty (the one
  // in front for an entry, behind for an exit): the other's slab, whole, is the interior's.
  float x = (face_depth - min_slice_depth) / slice_spacing_mm;
#if SLAB_PASS == SLAB_EXIT
  float k = clamp(ceil(x - 0.5), 0.0, slice_count - 1.0);
#else
  float k = clamp(floor(x + 0.5), 0.0, slice_count - 1.0);
#endif
  vec3 origin = world_mm + ((min_slice_depth + k * slice_spacing_mm - face_depth) / dot(dir, slice_axis)) * dir;
#else
  vec3 origin = world_mm;
#endif
#if SLAB_PASS == SLAB_INTERIOR
  // Inside the slice's interior the slab is the whole cell (render/slicer/slab_passes.h).
  float L = ray_step_length(dir);
  vec2 slab = vec2(-0.5 * L, 0.5 * L);
#else
  vec2 box = box_interval_inv(origin, ray_inverse_direction(dir));
  vec2 slab = slab_in_box(origin, dir, box);
#ifdef PERSPECTIVE
  slab.x = max(slab.x, -distance(world_mm, eye_mm));  // only the part in front of the eye (which may be inside the box)
#endif
  if (slab.y <= slab.x) discard;
#if SLAB_PASS == SLAB_EXIT
  if (slab.y < box.y) discard;  // not the ray's last slab
#elif SLAB_PASS == SLAB_ENTRY
  if (slab.x > box.x || slab.y >= box.y) discard;  // not its first, or also its last (the exit pass drew it)
#endif
#endif
#if SLAB_PASS == SLAB_INTERIOR
  {
    // Outside I_k, where the interior's triangles overlap the ring: the ring draws that slab.
    vec3 half_box = 0.5 * box_extent_mm;
    vec3 front = origin + slab.x * dir, back = origin + slab.y * dir;
    if (any(greaterThan(abs(front), half_box)) || any(greaterThan(abs(back), half_box))) discard;
  }
#endif
#ifdef CLIP
  slab = clipped(slab, origin, dir);  // what lies outside the clip region is not there
  if (slab.y <= slab.x) discard;
#endif
  float D = slab.y - slab.x;                                  // this slab's length along the ray
  vec3 front = origin + slab.x * dir, back = origin + slab.y * dir;
#if MODE == MODE_POST || MODE == MODE_PRECLASS || MODE == MODE_PREINT
  // The slab in SLAB_SAMPLES equal parts, composited front to back (add_sub_slab above).
  float d = D / float(SLAB_SAMPLES);
#if MODE == MODE_PREINT
  vec4 front_sg = scalar_gradient_at(front);
#else
  vec4 front_sg = vec4(0.0);
#endif
  vec4 acc = vec4(0.0);
  // Sub-slab i (the first starts at front, the last ends at back exactly), up to
  // kMaxSamplesPerSlab of them, each under a constant condition that the compiler folds.
#define SUB_SLAB(i) if (i < SLAB_SAMPLES) add_sub_slab(acc, front_sg, i == 0 ? front : sub_slab_end(front, back, i), i + 1 == SLAB_SAMPLES ? back : sub_slab_end(front, back, i + 1), d, dir)
  SUB_SLAB(0); SUB_SLAB(1); SUB_SLAB(2); SUB_SLAB(3);
  SUB_SLAB(4); SUB_SLAB(5); SUB_SLAB(6); SUB_SLAB(7);
#undef SUB_SLAB
  out_color = acc;

#elif MODE == MODE_MIP
  out_color = mip_slab(front, back);
#elif MODE == MODE_ISO
  out_color = iso_slab(front, back, dir);
#endif
}
