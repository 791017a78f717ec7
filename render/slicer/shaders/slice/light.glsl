// Half-angle lighting (seed ch. 16.4-16.5, docs/rendering.md): where a point falls in the
// light buffer, the phase function, and (EYE_LIT) the light reaching a point of the eye's slab.
// (The eye and light passes' programs include this part; the unlit eye calls none of it.)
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

#ifdef EYE_LIT
// The direct transmittance (and the indirect one per channel) of the segment [a, b] of length
// len_mm along a light ray: post samples its midpoint, preint looks its ends up in the
// pre-integrated tables.
void segment_transmittance(vec3 a_mm, vec3 b_mm, float len_mm, out float T, out vec3 T_indirect) {
#if MODE == MODE_PREINT && defined(PREINT_INTEGRALS)
  float sa = scalar_at(texcoord(a_mm)), sb = scalar_at(texcoord(b_mm));
#ifdef TF_2D
  float g = 0.5 * (tf_y_at(texcoord(a_mm)) + tf_y_at(texcoord(b_mm)));
#else
  float g = 0.0;
#endif
  T = exp(-integral_slab(sa, sb, g, len_mm).a);
#ifdef TRANSLUCENT
  T_indirect = exp(-integral_indirect_depth(sa, sb, g, len_mm));
#else
  T_indirect = vec3(1.0);
#endif
#elif MODE == MODE_PREINT
  float sa = scalar_at(texcoord(a_mm)), sb = scalar_at(texcoord(b_mm));
#ifdef TF_2D
  float g = 0.5 * (tf_y_at(texcoord(a_mm)) + tf_y_at(texcoord(b_mm)));
  vec3 c = vec3(node_coordinate(sa, preint_size), node_coordinate(sb, preint_size), node_coordinate(g, preint_gradient_bins));
  T = exp(-preint_entry_depth(texture(preint_table_3d, c).a) * (len_mm / preint_length_mm));  // rescaled
#ifdef TRANSLUCENT
  vec3 indirect_alpha = texture(preint_indirect_3d, c).rgb;
#endif
#else
  vec2 c = vec2(node_coordinate(sa, preint_size), node_coordinate(sb, preint_size));
  T = exp(-preint_entry_depth(texture(preint_table, c).a) * (len_mm / preint_length_mm));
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
  float g = tf_y_at(m);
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
