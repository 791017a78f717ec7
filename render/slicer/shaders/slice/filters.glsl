// Tricubic reconstruction of s (classify/reconstruction_filter.h; seed ch. 18). The C++ mirror,
// which the CPU reference samples, is render/reference/cubic_sampler.h: voxel coordinate
// u = t size - 1/2 (centres at whole u), taps i-1 .. i+2 around i = floor(u), weights of a cubic
// at f = u - i, taps beyond the volume read as its edge voxels (clamp to edge).
#if defined(FILTER_BSPLINE)
// The B-spline of the prefiltered coefficients (filter_coefficients, in units of s) in 8
// trilinear fetches (Sigg and Hadwiger, GPU Gems 2 ch. 20): along each axis the taps pair up
// (i-1, i) and (i+1, i+2) with weights of one sign, so each pair is one linear fetch at the
// position between its taps that splits its weight, times the pair's weight. The derivative
// along an axis pairs the derivative's weights the same way (both <= 0, then both >= 0).

// sum over the 8 corners of the per-axis pair weights q times the fetch at the per-axis pair
// positions p (texture coordinates).
float bspline_fetch8(vec3 p0, vec3 p1, vec3 q0, vec3 q1) {
  return q0.z * (q0.y * (q0.x * texture(filter_coefficients, vec3(p0.x, p0.y, p0.z)).r +
                         q1.x * texture(filter_coefficients, vec3(p1.x, p0.y, p0.z)).r) +
                 q1.y * (q0.x * texture(filter_coefficients, vec3(p0.x, p1.y, p0.z)).r +
                         q1.x * texture(filter_coefficients, vec3(p1.x, p1.y, p0.z)).r)) +
         q1.z * (q0.y * (q0.x * texture(filter_coefficients, vec3(p0.x, p0.y, p1.z)).r +
                         q1.x * texture(filter_coefficients, vec3(p1.x, p0.y, p1.z)).r) +
                 q1.y * (q0.x * texture(filter_coefficients, vec3(p0.x, p1.y, p1.z)).r +
                         q1.x * texture(filter_coefficients, vec3(p1.x, p1.y, p1.z)).r));
}

// The pairs of the value's weights at t: positions h0, h1 and weights g0, g1 per axis.
void bspline_pairs(vec3 t, out vec3 h0, out vec3 h1, out vec3 g0, out vec3 g1, out vec3 i, out vec3 f) {
  vec3 size = vec3(textureSize(filter_coefficients, 0));
  vec3 u = t * size - 0.5;
  i = floor(u);
  f = u - i;
  vec3 g = 1.0 - f, f2 = f * f, f3 = f2 * f;
  vec3 w0 = g * g * g / 6.0, w1 = (4.0 - 6.0 * f2 + 3.0 * f3) / 6.0;
  vec3 w2 = (1.0 + 3.0 * f + 3.0 * f2 - 3.0 * f3) / 6.0, w3 = f3 / 6.0;
  g0 = w0 + w1;
  g1 = w2 + w3;
  h0 = (i - 0.5 + w1 / g0) / size;  // texel centre of tap i-1 is (i - 1 + 0.5) / size
  h1 = (i + 1.5 + w3 / g1) / size;
}

float filtered_scalar(vec3 t) {
  vec3 h0, h1, g0, g1, i, f;
  bspline_pairs(t, h0, h1, g0, g1, i, f);
  return bspline_fetch8(h0, h1, g0, g1);
}

// ds/du per axis (s per voxel) at t.
vec3 filtered_derivative(vec3 t) {
  vec3 h0, h1, g0, g1, i, f;
  bspline_pairs(t, h0, h1, g0, g1, i, f);
  vec3 size = vec3(textureSize(filter_coefficients, 0));
  vec3 g = 1.0 - f, f2 = f * f;
  vec3 dw0 = -0.5 * g * g, dw1 = 1.5 * f2 - 2.0 * f, dw2 = 0.5 + f - 1.5 * f2, dw3 = 0.5 * f2;
  vec3 d0 = dw0 + dw1, d1 = dw2 + dw3;  // d0 <= -1/2, d1 >= 1/2: never 0
  vec3 k0 = (i - 0.5 + dw1 / d0) / size, k1 = (i + 1.5 + dw3 / d1) / size;
  return vec3(bspline_fetch8(vec3(k0.x, h0.yz), vec3(k1.x, h1.yz), vec3(d0.x, g0.yz), vec3(d1.x, g1.yz)),
              bspline_fetch8(vec3(h0.x, k0.y, h0.z), vec3(h1.x, k1.y, h1.z), vec3(g0.x, d0.y, g0.z), vec3(g1.x, d1.y, g1.z)),
              bspline_fetch8(vec3(h0.xy, k0.z), vec3(h1.xy, k1.z), vec3(g0.xy, d0.z), vec3(g1.xy, d1.z)));
}
#elif defined(FILTER_CATMULL_ROM)
// Catmull-Rom of the voxels themselves: its outer weights are negative, so the 64 taps are read
// one by one (texelFetch), the value and its derivatives from the same reads.
float catmull_rom(vec3 t, bool with_derivative, out vec3 d) {
  ivec3 size = textureSize(scalar_volume, 0);
  vec3 u = t * vec3(size) - 0.5;
  vec3 i = floor(u), f = u - i, f2 = f * f, f3 = f2 * f;
  vec3 w[4] = vec3[4](0.5 * (-f3 + 2.0 * f2 - f), 0.5 * (3.0 * f3 - 5.0 * f2 + 2.0), 0.5 * (-3.0 * f3 + 4.0 * f2 + f),
                      0.5 * (f3 - f2));
  vec3 dw[4] = vec3[4](0.5 * (-3.0 * f2 + 4.0 * f - 1.0), 0.5 * (9.0 * f2 - 10.0 * f), 0.5 * (-9.0 * f2 + 8.0 * f + 1.0),
                       0.5 * (3.0 * f2 - 2.0 * f));
  ivec3 base = ivec3(i) - 1, last = size - 1;
  float v = 0.0;
  d = vec3(0.0);
  for (int c = 0; c < 4; ++c) {
    int z = clamp(base.z + c, 0, last.z);
    for (int b = 0; b < 4; ++b) {
      int y = clamp(base.y + b, 0, last.y);
      float vx = 0.0, dx = 0.0;
      for (int a = 0; a < 4; ++a) {
        float s = texelFetch(scalar_volume, ivec3(clamp(base.x + a, 0, last.x), y, z), 0).r;
        vx += w[a].x * s;
        dx += dw[a].x * s;
      }
      float wyz = w[b].y * w[c].z;
      v += wyz * vx;
      if (with_derivative) d += vec3(wyz * dx, dw[b].y * w[c].z * vx, w[b].y * dw[c].z * vx);
    }
  }
  return v;
}
float filtered_scalar(vec3 t) {
  vec3 d;
  return catmull_rom(t, false, d) * scalar_scale;
}
vec3 filtered_derivative(vec3 t) {
  vec3 d;
  catmull_rom(t, true, d);
  return d * scalar_scale;
}
#endif
