// Local shading: two-sided Blinn-Phong, the light's direction, the extra lights and the
// reflection map, the surface scalar.
// Two-sided Blinn-Phong factor f_s for the normal n = -grad f / |grad f| and the light l
// (seed ch. 8).
vec3 half_vector_of(vec3 dir, vec3 l) {
  vec3 v = l - dir;  // the light straight behind has no half vector: take l
  return dot(v, v) > 1e-12 ? normalize(v) : l;
}
#if defined(PERSPECTIVE) || defined(POINT_LIGHT)
vec3 half_vector(vec3 dir, vec3 l) { return half_vector_of(dir, l); }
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

// The part of f_s that no shadow attenuates (render/optics.h unshadowed_shading): EXTRA_LIGHTS
// more lights and the reflection map (ENVIRONMENT).
#if defined(EXTRA_LIGHTS) || defined(ENVIRONMENT)
#define UNSHADOWED_SHADING
vec3 extra_light(vec3 n, vec3 dir, vec4 l, vec4 color) {
  vec3 h = half_vector_of(dir, l.xyz);
  return color.rgb * (lighting.y * abs(dot(n, l.xyz)) + lighting.z * pow(abs(dot(n, h)), lighting.w));
}
#ifdef ENVIRONMENT
// The map's radiance along world direction r (u wraps by the texture's GL_REPEAT; straight up
// or down, where atan(0, 0) is undefined, u = 0 as the CPU's atan2 gives).
vec3 environment_at(vec3 r) {
  const float pi = 3.14159265358979;
  float u = r.x == 0.0 && r.y == 0.0 ? 0.0 : atan(r.y, r.x) * (0.5 / pi);
  float v = acos(clamp(r.z / length(r), -1.0, 1.0)) * (1.0 / pi);
  return textureLod(environment_map, vec2(u, v), 0.0).rgb;
}
#endif
vec3 unshadowed_shading(vec3 gradient, vec3 dir) {
  float len = length(gradient);
  vec3 n = len > 1e-20 ? -gradient / len : -dir;
  vec3 f = vec3(0.0);
#if EXTRA_LIGHTS >= 1
  f += extra_light(n, dir, extra_light_dir_0, extra_light_color_0);
#endif
#if EXTRA_LIGHTS >= 2
  f += extra_light(n, dir, extra_light_dir_1, extra_light_color_1);
#endif
#if EXTRA_LIGHTS >= 3
  f += extra_light(n, dir, extra_light_dir_2, extra_light_color_2);
#endif
#ifdef ENVIRONMENT
  vec3 facing = dot(n, dir) > 0.0 ? -n : n;
  f += reflectivity * environment_at(mat3(world_from_box) * reflect(dir, facing));
#endif
  return f;
}
#endif
