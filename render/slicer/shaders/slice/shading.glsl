// Local shading: two-sided Blinn-Phong, the light's direction, the surface scalar.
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

// Surface scalar S = 1 - (1 - g)^2 (DESIGN.md), scaled by the TF's shading weight; switched
// off, S = 1 and the shading weight alone blends (a variant, not a branch per fragment).
#ifdef SURFACE_SCALAR
float surface_scalar(float g) { return 1.0 - (1.0 - g) * (1.0 - g); }
#else
float surface_scalar(float g) { return 1.0; }
#endif
