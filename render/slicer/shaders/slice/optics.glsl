// The optical model (classify/tf/optical_model.h, render/optics.h): extinction from opacity,
// opacity correction, pre-integrated slabs rescaled to their length (the TF's integrals are in
// preint_integrals.glsl).
// tau = -ln(1 - min(alpha, 1 - 1e-6)) / l0 (optical_model.h); a series keeps small alphas exact.
float extinction(float alpha) {
  float a = clamp(alpha, 0.0, 1.0 - 1e-6);
  float optical_depth = a < 0.01 ? a * (1.0 + a * (0.5 + a * (1.0 / 3.0 + a * 0.25))) : -log(1.0 - a);
  return optical_depth * inv_tf_l0_mm;
}

// alpha_D = 1 - exp(-tau D) (opacity correction).
float corrected_alpha(float alpha_l0, float length_mm) { return 1.0 - exp(-extinction(alpha_l0) * length_mm); }

// Per-channel extinction of the indirect light from the TF's indirect attenuation (for l0).
vec3 extinction3(vec3 alpha) { return vec3(extinction(alpha.r), extinction(alpha.g), extinction(alpha.b)); }

// 1 - exp(-depth); a series keeps small depths exact.
float opacity_from_depth(float depth) {
  return depth < 0.01 ? depth * (1.0 - depth * (0.5 - depth * (1.0 / 6.0 - depth * (1.0 / 24.0)))) : 1.0 - exp(-depth);
}

// A pre-integrated table entry's A (render/slicer/preint_textures.h preint_texel_a): the slab's
// opacity up to optical depth 9, beyond it the depth, as kPreintKneeAlpha + (depth - 9) exp(-9).
const float kPreintKneeDepth = 9.0;
const float kPreintKneeAlpha = 0.99987659;  // 1 - exp(-9)
float preint_entry_depth(float A) {
  return A <= kPreintKneeAlpha ? (A < 0.01 ? A * (1.0 + A * (0.5 + A * (1.0 / 3.0 + A * 0.25))) : -log(1.0 - A))
                               : kPreintKneeDepth + (A - kPreintKneeAlpha) * 8103.0839;  // exp(9)
}
float preint_entry_alpha(float A) { return A <= kPreintKneeAlpha ? A : 1.0 - exp(-preint_entry_depth(A)); }

// The entry (associated colour, A; the table is for preint_length_mm) as the slab of its own
// length: RGBA.
vec4 preint_table_slab(vec4 entry) { return vec4(entry.rgb, preint_entry_alpha(entry.a)); }

// The entry for a slab of length D: scaling the optical depth keeps the colour per opacity
// (seed 19.1). The depth is the table's own, also where its opacity rounds to 1 in float (at
// 16.6, and the TF's clamp took it to 13.8 per l0), so a slab clipped at a silhouette keeps the
// opacity of its length.
vec4 preint_rescaled(vec4 entry, float D) {
  vec4 slab_rgba = preint_table_slab(entry);
  if (abs(D - preint_length_mm) > 1e-5 * preint_length_mm && slab_rgba.a > 0.0) {
    float a = opacity_from_depth(preint_entry_depth(entry.a) * (D / preint_length_mm));
    slab_rgba = vec4(slab_rgba.rgb * (a / slab_rgba.a), a);
  }
  return slab_rgba;
}
