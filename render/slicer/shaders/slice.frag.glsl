// One fragment of one slice: the contribution of the slab of thickness slice_spacing_mm (along
// the slice axis) centred on the slice. Unlit, the axis is the viewing axis and slices are
// composited back to front with glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA):
// C = C_i + (1 - alpha_i) C_behind (seed eq. 2.11). The first and last slab on each ray reach
// exactly to where the ray enters and leaves the box, so the slabs of a ray tile its box
// interval with no gap and no overlap.
// Variants by #define: MODE_POST, MODE_PREINT, MODE_PRECLASS, MODE_MIP, MODE_ISO; TF_2D;
// SHADING (with SURFACE_SCALAR unless the surface scalar is switched off, UNIFORM_SHADING_WEIGHT
// when every TF entry has the same shading weight); NEEDS_GRADIENT.
// Half-angle lighting (seed ch. 16.4-16.5, docs/rendering.md): EYE_LIT (the eye pass, lit by the
// light buffer), LIGHT_PASS (the same slice seen from the light,
// attenuating the light buffer), LIGHT_INIT (a light map into the light buffer); TRANSLUCENT;
// POINT_LIGHT. PERSPECTIVE when the pass's rays (the eye's, or the light's in the light pass)
// start at a point; orthographic passes take their ray's direction, its reciprocal and the slab
// length from uniforms, so that a fragment does no division for them.
// Orthographic frames with empty-space skipping in three passes (render/slicer/slab_passes.h):
// SLAB_EXIT draws only each ray's last slab, SLAB_INTERIOR slabs that are whole cells (no
// clipping, no rescaling), SLAB_ENTRY only each ray's first slab. CORRECTED_TF (post, 1D TF,
// interior slabs): the TF's opacity comes already corrected to the (sub-)slab length. SLAB_SAMPLES m
// (post, preint, preclass, unlit): each slab in m sub-slabs composited in the fragment.
// PREINT_INTEGRALS (preint): the slab is evaluated from the TF's integral functions along s
// (classify/preintegration/preintegration_integrals.h) instead of looked up in a table per slab length.
// The C++ mirror of every formula is render/optics.h.
in vec3 world_mm;
layout(location = 0) out vec4 out_color;

layout(binding = UNIT_SCALAR) uniform sampler3D scalar_volume;    // s in [0, 1]
layout(binding = UNIT_GRADIENT) uniform sampler3D gradient_volume;  // (grad f / g_max, g)
#ifdef TF_2D
layout(binding = UNIT_TF_COLOR) uniform sampler2D tf_color;         // (c, alpha at l0) over (s, g)
layout(binding = UNIT_TF_EXTRA) uniform sampler2D tf_extra;         // (indirect, shading weight)
#else
layout(binding = UNIT_TF_COLOR) uniform sampler1D tf_color;
layout(binding = UNIT_TF_EXTRA) uniform sampler1D tf_extra;
#endif
layout(binding = UNIT_PREINT) uniform sampler2D preint_table;     // (C, alpha) over (s_front, s_back)
layout(binding = UNIT_CLASSIFIED) uniform sampler3D classified_volume;  // (alpha c, alpha) at the voxels
layout(binding = UNIT_PREINT_3D) uniform sampler3D preint_table_3d;    // 2D TF: (C, alpha) over (s_front, s_back, g)
layout(binding = UNIT_LIGHT_BUFFER) uniform sampler2D light_buffer;       // (light colour | indirect light's optical depth, optical depth)
layout(binding = UNIT_LIGHT_MAP) uniform sampler2D light_map;          // the light's intensity across its view (white without one)
layout(binding = UNIT_PREINT_INDIRECT) uniform sampler2D preint_indirect;    // (indirect alpha RGB, alpha) over (s_front, s_back)
layout(binding = UNIT_PREINT_INDIRECT_3D) uniform sampler3D preint_indirect_3d;  // 2D TF: the same per gradient node
layout(binding = UNIT_CORRECTED_TF) uniform sampler1D corrected_tf;  // (c, alpha for the slab length) on a finer grid
layout(binding = UNIT_PREINT_INTEGRALS) uniform sampler2D preint_integrals;           // (T, K_rgb) over (s, g)
layout(binding = UNIT_PREINT_INTEGRALS_INDIRECT) uniform sampler2D preint_integrals_indirect;  // (T of the indirect RGB, 0) over (s, g)

// The frame's shared uniforms are the FrameUniforms block (render/slicer/frame_uniforms_fields.h),
// prepended with the texture units' UNIT_* numbers (render/slicer/texture_units.h). Per pass:
uniform vec3 eye_mm;         // the rays' origin under perspective (the light's, in the light pass)
uniform vec3 view_forward;   // unit, into the scene
uniform vec3 view_forward_inv;  // orthographic: 1 / view_forward (components near 0 taken as 1e-20)
uniform float view_step_length_mm;  // orthographic: step_length(view_forward)
uniform vec3 view_half_vector;  // orthographic, directional light: Blinn-Phong's h for every fragment
uniform int slice_index;           // the light pass's slice, seeds the blur's jitter
uniform bool copy_only;            // translucent light pass: copy the current buffer (ping-pong upkeep)

vec3 texcoord(vec3 p_mm) { return p_mm * inv_box_extent_mm + 0.5; }

// s at texture coordinate t. A 16-bit volume holds k / 65535 for s = k / levels (scene_data.h).
float scalar_at(vec3 t) { return texture(scalar_volume, t).r * scalar_scale; }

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

// tau = -ln(1 - min(alpha, 1 - 1e-6)) / l0 (optical_model.h); a series keeps small alphas exact.
float extinction(float alpha) {
  float a = clamp(alpha, 0.0, 1.0 - 1e-6);
  float optical_depth = a < 0.01 ? a * (1.0 + a * (0.5 + a * (1.0 / 3.0 + a * 0.25))) : -log(1.0 - a);
  return optical_depth * inv_tf_l0_mm;
}

// alpha_D = 1 - exp(-tau D) (opacity correction).
float corrected_alpha(float alpha_l0, float length_mm) { return 1.0 - exp(-extinction(alpha_l0) * length_mm); }

vec4 tf_lookup(float s, float g) {
#ifdef TF_2D
  return texture(tf_color, vec2(node_coordinate(s, tf_size.x), node_coordinate(g, tf_size.y)));
#else
  return texture(tf_color, node_coordinate(s, tf_size.x));
#endif
}

#ifdef UNIFORM_SHADING_WEIGHT
// Every TF entry has this shading weight: no lookup, and (preint) no fetch of s for it.
float shading_weight(float s, float g) { return tf_shading_weight; }
#else
float shading_weight(float s, float g) {
#ifdef TF_2D
  return texture(tf_extra, vec2(node_coordinate(s, tf_size.x), node_coordinate(g, tf_size.y))).a;
#else
  return texture(tf_extra, node_coordinate(s, tf_size.x)).a;
#endif
}
#endif

// Two-sided Blinn-Phong factor f_s for the normal n = -grad f / |grad f| and the light l
// (seed ch. 8).
#if defined(PERSPECTIVE) || defined(POINT_LIGHT)
vec3 half_vector(vec3 dir, vec3 l) {
  vec3 v = l - dir;  // the light straight behind has no half vector: take l
  return dot(v, v) > 1e-12 ? normalize(v) : l;
}
#else
vec3 half_vector(vec3 dir, vec3 l) { return view_half_vector; }  // the same for every fragment
#endif
float blinn_phong(vec3 gradient, vec3 dir, vec3 l) {
  float len = length(gradient);
  vec3 n = len > 1e-20 ? -gradient / len : -dir;
  vec3 h = half_vector(dir, l);
  return lighting.x + lighting.y * abs(dot(n, l)) + lighting.z * pow(abs(dot(n, h)), lighting.w);
}

// The direction toward the light at p (unit, world space).
vec3 light_direction_at(vec3 p) {
#ifdef POINT_LIGHT
  return normalize(light_pos_mm - p);
#else
  return light_dir;
#endif
}

// Per-channel extinction of the indirect light from the TF's indirect attenuation (for l0).
vec3 extinction3(vec3 alpha) { return vec3(extinction(alpha.r), extinction(alpha.g), extinction(alpha.b)); }

vec4 tf_extra_lookup(float s, float g) {
#ifdef TF_2D
  return texture(tf_extra, vec2(node_coordinate(s, tf_size.x), node_coordinate(g, tf_size.y)));
#else
  return texture(tf_extra, node_coordinate(s, tf_size.x));
#endif
}

// A pre-integrated table entry for a slab of length D (the table is for preint_length_mm):
// scaling the optical depth keeps the colour per opacity (seed 19.1).
vec4 preint_rescaled(vec4 slab_rgba, float D) {
  if (abs(D - preint_length_mm) > 1e-5 * preint_length_mm && slab_rgba.a > 0.0) {
    float a = 1.0 - pow(1.0 - min(slab_rgba.a, 1.0 - 1e-6), D / preint_length_mm);
    slab_rgba = vec4(slab_rgba.rgb * (a / slab_rgba.a), a);
  }
  return slab_rgba;
}

#ifdef PREINT_INTEGRALS
// The window [x, y] over which the slab from sf to sb takes the TF's mean: the two ordered, at
// least one node spacing wide (no cancellation), inside [0, 1]; z = D / (l0 (y - x)) turns the
// integral over it into the slab's optical depth.
vec3 integral_window(float sf, float sb, float D) {
  float lo = clamp(min(sf, sb), 0.0, 1.0), hi = clamp(max(sf, sb), 0.0, 1.0);
  float w = max(hi - lo, preint_node_spacing);
  float a = clamp(0.5 * (lo + hi) - 0.5 * w, 0.0, 1.0 - w);
  return vec3(node_coordinate(a, preint_size), node_coordinate(a + w, preint_size), D * inv_tf_l0_mm / w);
}

// The slab's extinction-weighted mean colour and its optical depth (seed 19.4-19.6).
vec4 integral_slab(float sf, float sb, float g, float D) {
  vec3 win = integral_window(sf, sb, D);
  float y = node_coordinate(g, preint_gradient_bins);
  vec4 d = max(texture(preint_integrals, vec2(win.y, y)) - texture(preint_integrals, vec2(win.x, y)), vec4(0.0));
  vec3 c = d.x > 0.0 ? min(d.yzw / d.x, vec3(1.0)) : vec3(0.0);
  return vec4(c, d.x * win.z);
}

// The slab's optical depth for the indirect light, per channel.
vec3 integral_indirect_depth(float sf, float sb, float g, float D) {
  vec3 win = integral_window(sf, sb, D);
  float y = node_coordinate(g, preint_gradient_bins);
  vec3 d = texture(preint_integrals_indirect, vec2(win.y, y)).rgb - texture(preint_integrals_indirect, vec2(win.x, y)).rgb;
  return max(d, vec3(0.0)) * win.z;
}
#endif

#if defined(EYE_LIT) || defined(LIGHT_PASS)
// Where p falls in the light buffer (and in the light map): [0, 1]^2.
vec2 light_uv(vec3 p) {
  vec4 c = light_world_to_clip * vec4(p, 1.0);
  return 0.5 * c.xy / c.w + 0.5;
}

// Henyey-Greenstein phase function of the angle between the light's travel (-l) and the eye's
// view (-dir), scaled to peak 1 so that no sample receives more light than arrives there:
// P = ((1 - |g|)^2 / (1 + g^2 - 2 g cos))^(3/2), cos = dot(l, dir); P = 1 for g = 0.
float phase(vec3 l, vec3 dir) {
  float c = dot(l, dir);
  return pow((1.0 - abs(phase_g)) * (1.0 - abs(phase_g)) / max(1.0 + phase_g * phase_g - 2.0 * phase_g * c, 1e-12), 1.5);
}
#endif

#ifdef EYE_LIT
// The direct transmittance (and the indirect one per channel) of the segment [a, b] of length
// len_mm along a light ray: post samples its midpoint, preint looks its ends up in the
// pre-integrated tables.
void segment_transmittance(vec3 a_mm, vec3 b_mm, float len_mm, out float T, out vec3 T_indirect) {
#if defined(MODE_PREINT) && defined(PREINT_INTEGRALS)
  float sa = scalar_at(texcoord(a_mm)), sb = scalar_at(texcoord(b_mm));
#ifdef TF_2D
  float g = 0.5 * (texture(gradient_volume, texcoord(a_mm)).a + texture(gradient_volume, texcoord(b_mm)).a);
#else
  float g = 0.0;
#endif
  T = exp(-integral_slab(sa, sb, g, len_mm).a);
#ifdef TRANSLUCENT
  T_indirect = exp(-integral_indirect_depth(sa, sb, g, len_mm));
#else
  T_indirect = vec3(1.0);
#endif
#elif defined(MODE_PREINT)
  float sa = scalar_at(texcoord(a_mm)), sb = scalar_at(texcoord(b_mm));
#ifdef TF_2D
  float g = 0.5 * (texture(gradient_volume, texcoord(a_mm)).a + texture(gradient_volume, texcoord(b_mm)).a);
  vec3 c = vec3(node_coordinate(sa, preint_size), node_coordinate(sb, preint_size), node_coordinate(g, preint_gradient_bins));
  T = 1.0 - preint_rescaled(texture(preint_table_3d, c), len_mm).a;
#ifdef TRANSLUCENT
  vec3 indirect_alpha = texture(preint_indirect_3d, c).rgb;
#endif
#else
  vec2 c = vec2(node_coordinate(sa, preint_size), node_coordinate(sb, preint_size));
  T = 1.0 - preint_rescaled(texture(preint_table, c), len_mm).a;
#ifdef TRANSLUCENT
  vec3 indirect_alpha = texture(preint_indirect, c).rgb;
#endif
#endif
#ifdef TRANSLUCENT
  T_indirect = pow(1.0 - min(indirect_alpha, vec3(1.0 - 1e-6)), vec3(len_mm / preint_length_mm));
#else
  T_indirect = vec3(1.0);
#endif
#else
  vec3 m = texcoord(0.5 * (a_mm + b_mm));
  float s = scalar_at(m);
#ifdef TF_2D
  float g = texture(gradient_volume, m).a;
#else
  float g = 0.0;
#endif
  T = exp(-extinction(tf_lookup(s, g).a) * len_mm);
#ifdef TRANSLUCENT
  T_indirect = exp(-extinction3(tf_extra_lookup(s, g).rgb) * len_mm);
#else
  T_indirect = vec3(1.0);
#endif
#endif
}

// The light reaching p, a point of this fragment's slab in slice k's cell. The light buffer
// holds the optical depth of the cells nearer the light than k (and, translucent, the indirect
// light after them); the light has then crossed k's cell from its light-side face (the box, for
// the cell nearest the light) to p.
vec3 light_at(vec3 p, vec3 dir) {
  vec3 l = light_direction_at(p);
  float t_box = box_interval_from(p, l).y;
  float depth = dot(world_mm, slice_axis);  // slice k's plane
  bool nearest_light = depth > max_slice_depth - 0.25 * slice_spacing_mm;
  float t_face = nearest_light ? t_box : min(t_box, (depth + 0.5 * slice_spacing_mm - dot(p, slice_axis)) / dot(l, slice_axis));
  t_face = max(t_face, 0.0);
  float T;
  vec3 T_indirect;
  segment_transmittance(p + t_face * l, p, t_face, T, T_indirect);
  vec2 uv = light_uv(p);
  vec4 stored = texture(light_buffer, uv);
#ifdef TRANSLUCENT
  // Direct light: the light's colour (and map) through the direct transmittance; indirect: the
  // blurred light through the indirect attenuation, of which the direct light is a part.
  vec3 direct = light_color * texture(light_map, uv).rgb * (exp(-stored.a) * T);
  vec3 indirect = exp(-stored.rgb) * T_indirect;
  return phase(l, dir) * direct + max(indirect - direct, vec3(0.0));
#else
  return stored.rgb * (exp(-stored.a) * T);  // the light's colour (and map), its optical depth
#endif
}
#endif

#ifdef LIGHT_PASS
float hash(vec2 v) { return fract(sin(dot(v, vec2(12.9898, 78.233))) * 43758.5453); }

// The indirect light entering this light-buffer texel: the current buffer's light averaged over the
// disc of radius D tan(theta / 2) around it (the blur cone's cross-section one step back,
// seed eq. 16.13), with BLUR_SAMPLES points of a golden-angle spiral rotated and scaled at random
// per texel and slice. theta = 0 reads the texel itself.
#define BLUR_SAMPLES 8
vec3 blurred_light(vec2 uv, vec3 p, float D) {
#ifdef PERSPECTIVE
  float half_mm = light_half_extent * dot(p - eye_mm, view_forward);
#else
  float half_mm = light_half_extent;
#endif
  float radius_uv = 0.5 * D * blur_tan_half / half_mm;
  vec2 seed = gl_FragCoord.xy + vec2(17.0, 59.0) * float(slice_index);
  float turn = 6.2831853 * hash(seed), jitter = hash(seed + vec2(3.1, 7.7));
  vec3 sum = vec3(0.0);
  for (int i = 0; i < BLUR_SAMPLES; ++i) {
    float r = radius_uv * sqrt((float(i) + jitter) / float(BLUR_SAMPLES));
    float a = turn + 2.3999632 * float(i);
    sum += exp(-texture(light_buffer, uv + r * vec2(cos(a), sin(a))).rgb);
  }
  return sum / float(BLUR_SAMPLES);
}
#endif

// Surface scalar S = 1 - (1 - g)^2 (DESIGN.md), scaled by the TF's shading weight; switched
// off, S = 1 and the shading weight alone blends (a variant, not a branch per fragment).
#ifdef SURFACE_SCALAR
float surface_scalar(float g) { return 1.0 - (1.0 - g) * (1.0 - g); }
#else
float surface_scalar(float g) { return 1.0; }
#endif

#if defined(LIGHT_INIT)
// The light buffer's initial value: the light's colour times its map (translucent: as the
// indirect light's optical depth), optical depth 0.
void main() {
  vec3 light = light_color * texture(light_map, gl_FragCoord.xy * light_buffer_texel).rgb;
#ifdef TRANSLUCENT
  light = -log(max(light, vec3(1e-30)));
#endif
  out_color = vec4(light, 0.0);
}

#elif defined(LIGHT_PASS)
// Slice k seen from the light: the light crossing k's cell along its own ray meets the slab's
// optical depth there. The buffer's alpha accumulates the optical depth toward the light
// (additive blending for shadows), which the eye pass reads between texels: linear
// interpolation of the depth is exact where the light fades exponentially across the view.
// Translucency reads the current buffer and writes the next one, blurring the indirect light,
// which it keeps as optical depth too (-ln of its intensity, per channel).
void main() {
  vec3 dir = ray_direction();
  vec2 box = box_interval(dir);
  // Faces along the light's rays (to 1e-3), which this slice's point lies beyond.
  bvec3 outside = bvec3(vec3(greaterThan(abs(world_mm), 0.5 * box_extent_mm)) * vec3(lessThan(abs(dir), vec3(1e-3))));
  if (box.y <= box.x && any(outside)) {
    // A texel whose ray misses the box just beyond a face that runs along the light (a
    // silhouette in the light's view behind which the rays inside travel far through the
    // volume): the box is taken as reaching on past that face and the volume is sampled
    // clamped there, so that the texel's optical depth continues the inside's and samples
    // inside the box next to the face do not read unattenuated light between texels (bilinear
    // reads reach half a texel out; the cover polygons one).
    vec3 inv_dir = inverse_direction(dir);
    vec3 a = (-0.5 * box_extent_mm - world_mm) * inv_dir, b = (0.5 * box_extent_mm - world_mm) * inv_dir;
    vec3 lo = mix(min(a, b), vec3(-1e30), outside), hi = mix(max(a, b), vec3(1e30), outside);
    box = vec2(max(max(lo.x, lo.y), lo.z), min(min(hi.x, hi.y), hi.z));
  }
  vec2 slab = slab_in_box(world_mm, dir, box);
#ifdef TRANSLUCENT
  vec2 uv = gl_FragCoord.xy * light_buffer_texel;
  vec4 current = texture(light_buffer, uv);
  if (copy_only || slab.y <= slab.x) {  // outside this cell: the light passes unchanged
    out_color = current;
    return;
  }
#else
  if (slab.y <= slab.x) discard;
#endif
  float D = slab.y - slab.x;
  vec3 front = world_mm + slab.x * dir, back = world_mm + slab.y * dir;
  vec3 p = texcoord(0.5 * (front + back));
#ifdef NEEDS_GRADIENT
  float g_mid = texture(gradient_volume, p).a;
#else
  float g_mid = 0.0;
#endif
#if defined(MODE_PREINT) && defined(PREINT_INTEGRALS)
  float sf = scalar_at(texcoord(front));
  float sb = scalar_at(texcoord(back));
#ifdef TF_2D
  float g_slab = 0.5 * (texture(gradient_volume, texcoord(front)).a + texture(gradient_volume, texcoord(back)).a);
#else
  float g_slab = 0.0;
#endif
  float depth = integral_slab(sf, sb, g_slab, D).a;
#ifdef TRANSLUCENT
  vec3 indirect_transmittance = exp(-integral_indirect_depth(sf, sb, g_slab, D));
#endif
#elif defined(MODE_PREINT)
  // The table's slab opacity for its length, as optical depth scaled to this slab's length.
  float sf = scalar_at(texcoord(front));
  float sb = scalar_at(texcoord(back));
#ifdef TF_2D
  float g_slab = 0.5 * (texture(gradient_volume, texcoord(front)).a + texture(gradient_volume, texcoord(back)).a);
  vec3 table_coord = vec3(node_coordinate(sf, preint_size), node_coordinate(sb, preint_size),
                          node_coordinate(g_slab, preint_gradient_bins));
  float table_alpha = texture(preint_table_3d, table_coord).a;
#ifdef TRANSLUCENT
  vec3 indirect_alpha = texture(preint_indirect_3d, table_coord).rgb;
#endif
#else
  vec2 table_coord = vec2(node_coordinate(sf, preint_size), node_coordinate(sb, preint_size));
  float table_alpha = texture(preint_table, table_coord).a;
#ifdef TRANSLUCENT
  vec3 indirect_alpha = texture(preint_indirect, table_coord).rgb;
#endif
#endif
  float depth = -log(1.0 - min(table_alpha, 1.0 - 1e-6)) * (D / preint_length_mm);
#ifdef TRANSLUCENT
  vec3 indirect_transmittance = pow(1.0 - min(indirect_alpha, vec3(1.0 - 1e-6)), vec3(D / preint_length_mm));
#endif
#else
  float s = scalar_at(p);
  float depth = extinction(tf_lookup(s, g_mid).a) * D;
#ifdef TRANSLUCENT
  vec3 indirect_transmittance = exp(-extinction3(tf_extra_lookup(s, g_mid).rgb) * D);
#endif
#endif
#ifdef TRANSLUCENT
  vec3 indirect = blurred_light(uv, 0.5 * (front + back), D) * indirect_transmittance;
  out_color = vec4(-log(max(indirect, vec3(1e-30))), current.a + depth);
#else
  out_color = vec4(0.0, 0.0, 0.0, depth);  // glBlendFuncSeparate(GL_ZERO, GL_ONE, GL_ONE, GL_ONE)
#endif
}

#else
// The eye's slabs, each in SLAB_SAMPLES equal sub-slabs (FrameSettings::samples_per_slab):
// classified as a slab of its own, composited front to back within the fragment. m sub-slabs
// of one slice sample the ray as m slices would, for one slice's rasterization and blending.
// The sub-slabs are written out by the preprocessor, not looped over: llvmpipe runs a loop's
// texture fetches through a far slower path.
#ifndef SLAB_SAMPLES
#define SLAB_SAMPLES 1
#endif

// The end of sub-slab i - 1 (the start of sub-slab i) of the slab [front, back].
vec3 sub_slab_end(vec3 front, vec3 back, int i) { return mix(front, back, float(i) / float(SLAB_SAMPLES)); }

// What a pre-integrated sub-slab reads at one of its ends: (s, g for a 2D TF, 0, 0).
vec4 scalar_gradient_at(vec3 p_mm) {
  vec3 t = texcoord(p_mm);
#ifdef TF_2D
  return vec4(scalar_at(t), texture(gradient_volume, t).a, 0.0, 0.0);
#else
  return vec4(scalar_at(t), 0.0, 0.0, 0.0);
#endif
}

#if defined(MODE_POST) || defined(MODE_PRECLASS) || defined(MODE_PREINT)
// Composites the sub-slab [a, b] of length d behind `acc` (premultiplied, front to back:
// acc += (1 - acc.a) slab). Preint: `front_sg` holds what a reads (scalar_gradient_at) and
// becomes b's, the next sub-slab's front.
void add_sub_slab(inout vec4 acc, inout vec4 front_sg, vec3 a, vec3 b, float d, vec3 dir) {
  vec3 mid_mm = 0.5 * (a + b);
  vec3 p = texcoord(mid_mm);
#ifdef NEEDS_GRADIENT
  vec4 grad = texture(gradient_volume, p);
#else
  vec4 grad = vec4(0.0);
#endif
#ifdef EYE_LIT
  vec3 shade_light = light_direction_at(mid_mm);
#else
  vec3 shade_light = light_dir;
#endif

#if defined(MODE_POST)
  float s = scalar_at(p);
#ifdef CORRECTED_TF
  // Within the table's tolerance of correcting the interpolated opacity
  // (classify/tf/corrected_tf_table.h); the entry nearest s is one texel where interpolation reads two.
#ifdef CORRECTED_TF_NEAREST
  vec4 tf = texelFetch(corrected_tf, int(clamp(s, 0.0, 1.0) * (corrected_tf_size - 1.0) + 0.5), 0);
#else
  vec4 tf = texture(corrected_tf, node_coordinate(s, corrected_tf_size));
#endif
  float alpha = tf.a;
#else
  vec4 tf = tf_lookup(s, grad.a);
  float alpha = corrected_alpha(tf.a, d);
#endif
  vec3 c = tf.rgb;
#ifdef SHADING
  float S = shading_weight(s, grad.a) * surface_scalar(grad.a);
  c *= (1.0 - S) + blinn_phong(grad.rgb, dir, shade_light) * S;
#endif
#ifdef EYE_LIT
  c *= light_at(mid_mm, dir);
#endif
  vec4 slab_rgba = vec4(c * alpha, alpha);

#elif defined(MODE_PRECLASS)
  vec4 v = texture(classified_volume, p);
  float alpha = corrected_alpha(v.a, d);
  vec3 c = v.a > 0.0 ? v.rgb / v.a : vec3(0.0);
#ifdef SHADING
  float S = surface_scalar(grad.a);
  c *= (1.0 - S) + blinn_phong(grad.rgb, dir, shade_light) * S;
#endif
  vec4 slab_rgba = vec4(c * alpha, alpha);

#elif defined(MODE_PREINT)
  // Front and back scalar of the slab, looked up in the pre-integrated table (seed ch. 19-20).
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
  vec4 slab_rgba = texture(preint_table_3d, vec3(node_coordinate(sf, preint_size), node_coordinate(sb, preint_size),
                                                 node_coordinate(g_slab, preint_gradient_bins)));
#else
  vec4 slab_rgba = texture(preint_table, vec2(node_coordinate(sf, preint_size), node_coordinate(sb, preint_size)));
#endif
  front_sg = back_sg;
  // A slab of another length (perspective rays, a ray's first and last slab): scale its optical
  // depth, keeping the table's colour per opacity (seed 19.1's linear dependence on length).
#if !defined(SLAB_INTERIOR) && !defined(PREINT_INTEGRALS)
  slab_rgba = preint_rescaled(slab_rgba, d);
#endif
#ifdef SHADING
  float s = scalar_at(p);
  float S = shading_weight(s, grad.a) * surface_scalar(grad.a);
  slab_rgba.rgb *= (1.0 - S) + blinn_phong(grad.rgb, dir, shade_light) * S;
#endif
#ifdef EYE_LIT
  slab_rgba.rgb *= light_at(mid_mm, dir);  // the light reaching the slab's midpoint
#endif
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
#ifdef SLAB_EXIT
  float k = clamp(ceil(x - 0.5), 0.0, slice_count - 1.0);
#else
  float k = clamp(floor(x + 0.5), 0.0, slice_count - 1.0);
#endif
  vec3 origin = world_mm + ((min_slice_depth + k * slice_spacing_mm - face_depth) / dot(dir, slice_axis)) * dir;
#else
  vec3 origin = world_mm;
#endif
#ifdef SLAB_INTERIOR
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
#if defined(SLAB_EXIT)
  if (slab.y < box.y) discard;  // not the ray's last slab
#elif defined(SLAB_ENTRY)
  if (slab.x > box.x || slab.y >= box.y) discard;  // not its first, or also its last (the exit pass drew it)
#endif
#endif
  float D = slab.y - slab.x;                                  // this slab's length along the ray
  vec3 front = origin + slab.x * dir, back = origin + slab.y * dir;
#ifdef SLAB_INTERIOR
  // Outside I_k, where the interior's triangles overlap the ring: the ring draws that slab.
  vec3 half_box = 0.5 * box_extent_mm;
  if (any(greaterThan(abs(front), half_box)) || any(greaterThan(abs(back), half_box))) discard;
#endif
#if defined(MODE_POST) || defined(MODE_PRECLASS) || defined(MODE_PREINT)
  // The slab in SLAB_SAMPLES equal parts, composited front to back (add_sub_slab above).
  float d = D / float(SLAB_SAMPLES);
#ifdef MODE_PREINT
  vec4 front_sg = scalar_gradient_at(front);
#else
  vec4 front_sg = vec4(0.0);
#endif
  vec4 acc = vec4(0.0);
  // Sub-slab i (the first starts at front, the last ends at back exactly); up to kMaxSamplesPerSlab.
#define SUB_SLAB(i) add_sub_slab(acc, front_sg, i == 0 ? front : sub_slab_end(front, back, i), i + 1 == SLAB_SAMPLES ? back : sub_slab_end(front, back, i + 1), d, dir)
  SUB_SLAB(0);
#if SLAB_SAMPLES > 1
  SUB_SLAB(1);
#endif
#if SLAB_SAMPLES > 2
  SUB_SLAB(2);
#endif
#if SLAB_SAMPLES > 3
  SUB_SLAB(3);
#endif
#if SLAB_SAMPLES > 4
  SUB_SLAB(4);
#endif
#if SLAB_SAMPLES > 5
  SUB_SLAB(5);
#endif
#if SLAB_SAMPLES > 6
  SUB_SLAB(6);
#endif
#if SLAB_SAMPLES > 7
  SUB_SLAB(7);
#endif
  out_color = acc;

#elif defined(MODE_MIP)
  // Grey with opacity s (premultiplied): over black the plain MIP, over a colour it fades in.
  float s = scalar_at(texcoord(0.5 * (front + back)));
  out_color = vec4(s);

#elif defined(MODE_ISO)
  // Linear s between the slab's ends finds every crossing between slices (seed ch. 21).
  float df = scalar_at(texcoord(front)) - iso_value;
  float db = scalar_at(texcoord(back)) - iso_value;
  if ((df > 0.0 && db > 0.0) || (df < 0.0 && db < 0.0) || df == db) discard;
  vec3 hit = mix(front, back, df / (df - db));
  vec4 g = texture(gradient_volume, texcoord(hit));
  out_color = vec4(iso_color * blinn_phong(g.rgb, dir, light_dir), 1.0);
#endif
}
#endif
