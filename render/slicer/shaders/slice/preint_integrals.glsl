// Pre-integrated slabs from the TF's integrals (classify/preintegration/preintegration_integrals.h):
// wide slabs from the integral functions over their window, narrow ones from the TF itself.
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

// A slab whose s spans less than one node spacing of the integrals takes the TF at its mean s,
// as post does (its midpoint rule's error is second order in the span): the integrals, linear
// between their nodes, would take the TF's mean over a whole node spacing instead, the plateau
// that finer sampling along the rays never got below.
bool narrow_slab(float sf, float sb) { return abs(sb - sf) < preint_node_spacing; }

// The slab's extinction-weighted mean colour and its optical depth (seed 19.4-19.6).
vec4 integral_slab(float sf, float sb, float g, float D) {
  if (narrow_slab(sf, sb)) {
    vec4 tf = tf_lookup(0.5 * (sf + sb), g);
    return vec4(tf.rgb, extinction(tf.a) * D);
  }
  vec3 win = integral_window(sf, sb, D);
  float y = node_coordinate(g, preint_gradient_bins);
  vec4 d = max(texture(preint_integrals, vec2(win.y, y)) - texture(preint_integrals, vec2(win.x, y)), vec4(0.0));
  vec3 c = d.x > 0.0 ? min(d.yzw / d.x, vec3(1.0)) : vec3(0.0);
  return vec4(c, d.x * win.z);
}

// The slab's optical depth for the indirect light, per channel.
vec3 integral_indirect_depth(float sf, float sb, float g, float D) {
  if (narrow_slab(sf, sb)) return extinction3(tf_extra_lookup(0.5 * (sf + sb), g).rgb) * D;
  vec3 win = integral_window(sf, sb, D);
  float y = node_coordinate(g, preint_gradient_bins);
  vec3 d = texture(preint_integrals_indirect, vec2(win.y, y)).rgb - texture(preint_integrals_indirect, vec2(win.x, y)).rgb;
  return max(d, vec3(0.0)) * win.z;
}
#endif
