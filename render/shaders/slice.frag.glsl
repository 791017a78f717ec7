// One fragment of one view-aligned slice: the contribution of the slab of thickness
// slice_spacing_mm (along the viewing axis) centred on the slice, composited back to front with
// glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA): C = C_i + (1 - alpha_i) C_behind (seed eq. 2.11).
// The first and last slab on each ray reach exactly to where the ray enters and leaves the box,
// so the slabs of a ray tile its box interval with no gap and no overlap.
// Variants by #define: MODE_POST, MODE_PREINT, MODE_PRECLASS, MODE_MIP, MODE_ISO; TF_2D;
// SHADING; NEEDS_GRADIENT. The C++ mirror of every formula is render/optics.h.
in vec3 world_mm;
layout(location = 0) out vec4 out_color;

layout(binding = 0) uniform sampler3D scalar_volume;    // s in [0, 1]
layout(binding = 1) uniform sampler3D gradient_volume;  // (grad f / g_max, g)
#ifdef TF_2D
layout(binding = 2) uniform sampler2D tf_color;         // (c, alpha at l0) over (s, g)
layout(binding = 3) uniform sampler2D tf_extra;         // (indirect, shading weight)
#else
layout(binding = 2) uniform sampler1D tf_color;
layout(binding = 3) uniform sampler1D tf_extra;
#endif
layout(binding = 4) uniform sampler2D preint_table;     // (C, alpha) over (s_front, s_back)
layout(binding = 5) uniform sampler3D classified_volume;  // (alpha c, alpha) at the voxels
layout(binding = 6) uniform sampler3D preint_table_3d;    // 2D TF: (C, alpha) over (s_front, s_back, g)

uniform vec3 box_extent_mm;
uniform vec3 eye_mm;
uniform vec3 view_forward;   // unit, into the scene
uniform bool perspective;
uniform float slice_spacing_mm;
uniform float back_slice_depth;   // depth dot(p, -view_forward) of the back-most slice
uniform float front_slice_depth;  // ... and of the front-most one
uniform float tf_l0_mm;
uniform vec2 tf_size;        // entries along s (and g)
uniform float preint_size;
uniform float preint_gradient_bins;
uniform float preint_length_mm;
uniform float iso_value;
uniform vec3 iso_color;
uniform vec3 light_dir;      // unit, toward the light, world space
uniform vec4 lighting;       // ambient, diffuse, specular, shininess

vec3 texcoord(vec3 p_mm) { return p_mm / box_extent_mm + 0.5; }

// Texture coordinate of x in [0, 1] on a table of n nodes at i / (n - 1) (tf_table.h).
float node_coordinate(float x, float n) { return (clamp(x, 0.0, 1.0) * (n - 1.0) + 0.5) / n; }

vec3 ray_direction() { return perspective ? normalize(world_mm - eye_mm) : view_forward; }

// The slab's length along this fragment's ray: the slice spacing over the cosine between the
// ray and the viewing axis (exact for planar slices under perspective, seed 5.4/5.5).
float step_length(vec3 dir) { return slice_spacing_mm / dot(dir, view_forward); }

// The ray interval [t_in, t_out] inside the box, t measured from this fragment along dir.
vec2 box_interval(vec3 dir) {
  vec3 safe = mix(vec3(1e-20), dir, greaterThan(abs(dir), vec3(1e-20)));
  vec3 a = (-0.5 * box_extent_mm - world_mm) / safe, b = (0.5 * box_extent_mm - world_mm) / safe;
  vec3 lo = min(a, b), hi = max(a, b);
  return vec2(max(max(lo.x, lo.y), lo.z), min(min(hi.x, hi.y), hi.z));
}

// This fragment's slab [t_start, t_end] on its ray: its slice's depth cell, half a step to
// either side (the back-most cell reaches to the box's back, the front-most to its front),
// clipped to the ray's box interval (and, under perspective, to the part in front of the eye).
// Cells partition the box, so a ray's slabs tile its box interval exactly
// (render/slice_geometry.h); an empty slab means this ray misses the cell.
vec2 slab_interval(vec3 dir) {
  float L = step_length(dir);
  vec2 box = box_interval(dir);
  float depth = dot(world_mm, -view_forward);
  bool back_most = depth < back_slice_depth + 0.25 * slice_spacing_mm;
  bool front_most = depth > front_slice_depth - 0.25 * slice_spacing_mm;
  float t_start = front_most ? box.x : max(box.x, -0.5 * L);
  float t_end = back_most ? box.y : min(box.y, 0.5 * L);
  if (perspective) t_start = max(t_start, -distance(world_mm, eye_mm));  // rays start at the eye
  return vec2(t_start, t_end);
}

// tau = -ln(1 - min(alpha, 1 - 1e-6)) / l0 (optical_model.h); a series keeps small alphas exact.
float extinction(float alpha) {
  float a = clamp(alpha, 0.0, 1.0 - 1e-6);
  float optical_depth = a < 0.01 ? a * (1.0 + a * (0.5 + a * (1.0 / 3.0 + a * 0.25))) : -log(1.0 - a);
  return optical_depth / tf_l0_mm;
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

float shading_weight(float s, float g) {
#ifdef TF_2D
  return texture(tf_extra, vec2(node_coordinate(s, tf_size.x), node_coordinate(g, tf_size.y))).a;
#else
  return texture(tf_extra, node_coordinate(s, tf_size.x)).a;
#endif
}

// Two-sided Blinn-Phong factor f_s for the normal n = -grad f / |grad f| (seed ch. 8).
float blinn_phong(vec3 gradient, vec3 dir) {
  float len = length(gradient);
  vec3 n = len > 1e-20 ? -gradient / len : -dir;
  vec3 h = normalize(light_dir - dir);
  return lighting.x + lighting.y * abs(dot(n, light_dir)) + lighting.z * pow(abs(dot(n, h)), lighting.w);
}

// Surface scalar S = 1 - (1 - g)^2 (DESIGN.md), scaled by the TF's shading weight.
float surface_scalar(float g) { return 1.0 - (1.0 - g) * (1.0 - g); }

void main() {
  vec3 dir = ray_direction();
  vec2 slab = slab_interval(dir);
  if (slab.y <= slab.x) discard;
  float D = slab.y - slab.x;                                  // this slab's length along the ray
  vec3 front = world_mm + slab.x * dir, back = world_mm + slab.y * dir;
  vec3 p = texcoord(0.5 * (front + back));                    // its midpoint
#ifdef NEEDS_GRADIENT
  vec4 grad = texture(gradient_volume, p);
#else
  vec4 grad = vec4(0.0);
#endif

#if defined(MODE_POST)
  float s = texture(scalar_volume, p).r;
  vec4 tf = tf_lookup(s, grad.a);
  float alpha = corrected_alpha(tf.a, D);
  vec3 c = tf.rgb;
#ifdef SHADING
  float S = shading_weight(s, grad.a) * surface_scalar(grad.a);
  c *= (1.0 - S) + blinn_phong(grad.rgb, dir) * S;
#endif
  out_color = vec4(c * alpha, alpha);

#elif defined(MODE_PRECLASS)
  vec4 v = texture(classified_volume, p);
  float alpha = corrected_alpha(v.a, D);
  vec3 c = v.a > 0.0 ? v.rgb / v.a : vec3(0.0);
#ifdef SHADING
  float S = surface_scalar(grad.a);
  c *= (1.0 - S) + blinn_phong(grad.rgb, dir) * S;
#endif
  out_color = vec4(c * alpha, alpha);

#elif defined(MODE_PREINT)
  // Front and back scalar of the slab, looked up in the pre-integrated table (seed ch. 19-20).
  float sf = texture(scalar_volume, texcoord(front)).r;
  float sb = texture(scalar_volume, texcoord(back)).r;
#ifdef TF_2D
  // g is taken as constant over the slab, the mean of its ends (classify/preintegration_2d.h).
  float g_slab = 0.5 * (texture(gradient_volume, texcoord(front)).a + texture(gradient_volume, texcoord(back)).a);
  vec4 slab_rgba = texture(preint_table_3d, vec3(node_coordinate(sf, preint_size), node_coordinate(sb, preint_size),
                                                 node_coordinate(g_slab, preint_gradient_bins)));
#else
  vec4 slab_rgba = texture(preint_table, vec2(node_coordinate(sf, preint_size), node_coordinate(sb, preint_size)));
#endif
  if (abs(D - preint_length_mm) > 1e-5 * preint_length_mm && slab_rgba.a > 0.0) {
    // A slab of another length (perspective rays, a ray's first and last slab): scale its optical
    // depth, keeping the table's colour per opacity (seed 19.1's linear dependence on length).
    float a = 1.0 - pow(1.0 - min(slab_rgba.a, 1.0 - 1e-6), D / preint_length_mm);
    slab_rgba = vec4(slab_rgba.rgb * (a / slab_rgba.a), a);
  }
#ifdef SHADING
  float s = texture(scalar_volume, p).r;
  float S = shading_weight(s, grad.a) * surface_scalar(grad.a);
  slab_rgba.rgb *= (1.0 - S) + blinn_phong(grad.rgb, dir) * S;
#endif
  out_color = slab_rgba;

#elif defined(MODE_MIP)
  // Grey with opacity s (premultiplied): over black the plain MIP, over a colour it fades in.
  float s = texture(scalar_volume, p).r;
  out_color = vec4(s);

#elif defined(MODE_ISO)
  // Linear s between the slab's ends finds every crossing between slices (seed ch. 21).
  float df = texture(scalar_volume, texcoord(front)).r - iso_value;
  float db = texture(scalar_volume, texcoord(back)).r - iso_value;
  if ((df > 0.0 && db > 0.0) || (df < 0.0 && db < 0.0) || df == db) discard;
  vec3 hit = mix(front, back, df / (df - db));
  vec4 g = texture(gradient_volume, texcoord(hit));
  out_color = vec4(iso_color * blinn_phong(g.rgb, dir), 1.0);
#endif
}
