// The light pass (LIGHT_PASS): the blurred indirect light, and the slice seen from the light
// attenuating the light buffer.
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
#ifdef CLIP
  slab = clipped(slab, world_mm, dir);  // clipped material casts no shadow
#endif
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
  float g_mid = tf_y_at(p);
#else
  float g_mid = 0.0;
#endif
#if MODE == MODE_PREINT && defined(PREINT_INTEGRALS)
  float sf = scalar_at(texcoord(front));
  float sb = scalar_at(texcoord(back));
#ifdef TF_2D
  float g_slab = 0.5 * (tf_y_at(texcoord(front)) + tf_y_at(texcoord(back)));
#else
  float g_slab = 0.0;
#endif
  float depth = integral_slab(sf, sb, g_slab, D).a;
#ifdef TRANSLUCENT
  vec3 indirect_transmittance = exp(-integral_indirect_depth(sf, sb, g_slab, D));
#endif
#elif MODE == MODE_PREINT
  // The table's optical depth for its length, scaled to this slab's length.
  float sf = scalar_at(texcoord(front));
  float sb = scalar_at(texcoord(back));
#ifdef TF_2D
  float g_slab = 0.5 * (tf_y_at(texcoord(front)) + tf_y_at(texcoord(back)));
  vec3 table_coord = vec3(node_coordinate(sf, preint_size), node_coordinate(sb, preint_size),
                          node_coordinate(g_slab, preint_gradient_bins));
  float table_depth = preint_entry_depth(texture(preint_table_3d, table_coord).a);
#ifdef TRANSLUCENT
  vec3 indirect_alpha = texture(preint_indirect_3d, table_coord).rgb;
#endif
#else
  vec2 table_coord = vec2(node_coordinate(sf, preint_size), node_coordinate(sb, preint_size));
  float table_depth = preint_entry_depth(texture(preint_table, table_coord).a);
#ifdef TRANSLUCENT
  vec3 indirect_alpha = texture(preint_indirect, table_coord).rgb;
#endif
#endif
  float depth = table_depth * (D / preint_length_mm);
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
