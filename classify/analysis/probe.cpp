#include "classify/analysis/probe.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tfwb {
namespace {

bool finite3(const Vec3d& v) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

Vec3d normalized_direction(const Vec3d& d) {
  const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (!finite3(d) || !(len > 0.0) || !std::isfinite(len))
    throw std::invalid_argument("probe ray direction must be finite and non-zero");
  return {d[0] / len, d[1] / len, d[2] / len};
}

// Trilinear weights at continuous voxel coordinate q (clamped to the voxel centres).
struct Trilinear {
  std::size_t i0[3], i1[3];
  double w[3];  // weight of i1 per axis
};

Trilinear trilinear_at(const Volume& volume, const Vec3d& position_mm) {
  Trilinear t{};
  for (int a = 0; a < 3; ++a) {
    const std::size_t n = volume.dims()[a];
    const double q = std::clamp((position_mm[a] - volume.origin_mm()[a]) / volume.spacing_mm()[a], 0.0,
                                static_cast<double>(n - 1));
    const std::size_t i = std::min(static_cast<std::size_t>(q), n - 1);
    t.i0[a] = i;
    t.i1[a] = std::min(i + 1, n - 1);
    t.w[a] = q - static_cast<double>(i);
  }
  return t;
}

template <class Fetch>
double interpolate(const Volume& v, const Trilinear& t, Fetch&& fetch) {
  double acc = 0.0;
  for (int c = 0; c < 8; ++c) {
    const std::size_t x = (c & 1) ? t.i1[0] : t.i0[0];
    const std::size_t y = (c & 2) ? t.i1[1] : t.i0[1];
    const std::size_t z = (c & 4) ? t.i1[2] : t.i0[2];
    const double w = ((c & 1) ? t.w[0] : 1.0 - t.w[0]) * ((c & 2) ? t.w[1] : 1.0 - t.w[1]) *
                     ((c & 4) ? t.w[2] : 1.0 - t.w[2]);
    if (w == 0.0) continue;  // keeps a NaN neighbour with zero weight out
    acc += w * fetch(v.index(x, y, z));
  }
  return acc;
}

// A material's (s, g): the mean over its run (finite samples).
void set_mean(ProbeFeature& f, const std::vector<ProbeSample>& samples) {
  double n = 0.0, s = 0.0, g = 0.0;
  for (std::size_t k = f.begin; k < f.end; ++k)
    if (std::isfinite(samples[k].s)) n += 1.0, s += samples[k].s, g += samples[k].g;
  f.s = n > 0.0 ? static_cast<float>(s / n) : samples[f.index].s;
  f.g = n > 0.0 ? static_cast<float>(g / n) : samples[f.index].g;
}

// First significant boundary: the first local maximum of g at or above `threshold`. Its run
// extends from the peak while g stays >= half the peak and keeps falling (so a neighbouring
// boundary behind a shallow valley is not merged in). Its centre is the peak refined to a
// fraction of a sample by a parabola through g one voxel before, at and one voxel after it,
// where s is interpolated: for a blurred step, the mid value.
ProbeFeature find_boundary(const std::vector<ProbeSample>& samples, double threshold, std::size_t k) {
  ProbeFeature f;
  const std::size_t n = samples.size();
  std::size_t i = 0;
  while (i < n && !(samples[i].g >= threshold)) ++i;
  if (i == n) return f;
  while (i + 1 < n && samples[i + 1].g >= samples[i].g) ++i;  // climb to the (last sample of the) peak
  f.kind = FeatureKind::Boundary;
  const float peak = samples[i].g, half = 0.5f * peak;
  f.begin = i;
  while (f.begin > 0 && samples[f.begin - 1].g >= half && samples[f.begin - 1].g <= samples[f.begin].g) --f.begin;
  f.end = i + 1;
  while (f.end < n && samples[f.end].g >= half && samples[f.end].g <= samples[f.end - 1].g) ++f.end;
  // Parabola through the samples about one voxel (k samples) either side: trilinear g is linear
  // between voxels, so closer samples would only see straight lines.
  double offset = 0.0;  // of the refined peak from sample i, in samples
  if (i >= k && i + k < n) {
    const double gm = samples[i - k].g, g0 = samples[i].g, gp = samples[i + k].g;
    const double curvature = gm - 2.0 * g0 + gp;
    if (curvature < 0.0) offset = std::clamp(0.5 * (gm - gp) / curvature, -0.5, 0.5) * static_cast<double>(k);
  }
  const double at = static_cast<double>(i) + offset;
  const std::size_t a = std::min(static_cast<std::size_t>(std::floor(at)), n - 1), b = std::min(a + 1, n - 1);
  const double w = at - static_cast<double>(a);
  f.s = static_cast<float>((1.0 - w) * samples[a].s + w * samples[b].s);
  f.g = peak;
  f.index = std::clamp(static_cast<std::size_t>(std::lround(at)), f.begin, f.end - 1);
  return f;
}

// The low-g stretch right behind `boundary`.
ProbeFeature find_material_behind(const std::vector<ProbeSample>& samples, const ProbeFeature& boundary) {
  ProbeFeature f;
  const std::size_t n = samples.size();
  const float low = 0.25f * samples[boundary.index].g;
  std::size_t i = boundary.end;
  while (i < n && samples[i].g >= low) ++i;
  if (i == n) return f;
  std::size_t e = i;
  while (e < n && samples[e].g < low) ++e;
  f.kind = FeatureKind::Material;
  f.begin = i;
  f.end = e;
  f.index = i + (e - i) / 2;
  set_mean(f, samples);
  return f;
}

// Where no boundary was found: the first sample whose s differs from the entry s by more than
// delta starts the feature; the material is the stretch after it where s has settled (changes
// by at most delta / 4 per sample) and stays within delta of where it settled.
ProbeFeature find_material_change(const std::vector<ProbeSample>& samples, double delta, std::size_t& change) {
  ProbeFeature f;
  const std::size_t n = samples.size();
  std::size_t first = 0;
  while (first < n && !std::isfinite(samples[first].s)) ++first;
  if (first == n) return f;
  const double s0 = samples[first].s;
  std::size_t i = first;
  while (i < n && !(std::abs(samples[i].s - s0) > delta)) ++i;
  if (i == n) return f;
  change = i;
  std::size_t b = i;
  while (b + 1 < n && !(std::abs(samples[b + 1].s - samples[b].s) <= 0.25 * delta)) ++b;
  const double s1 = samples[b].s;
  std::size_t e = b;
  while (e < n && std::abs(samples[e].s - s1) <= delta) ++e;
  f.kind = FeatureKind::Material;
  f.begin = b;
  f.end = std::max(e, b + 1);
  f.index = b + (f.end - b) / 2;
  set_mean(f, samples);
  return f;
}

}  // namespace

std::optional<std::pair<double, double>> clip_ray_to_box(const Volume& volume, const ProbeRay& ray) {
  if (!finite3(ray.origin_mm)) throw std::invalid_argument("probe ray origin must be finite");
  const Vec3d d = normalized_direction(ray.direction);
  double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double sp = volume.spacing_mm()[a];
    const double lo = volume.origin_mm()[a] - 0.5 * sp;
    const double hi = volume.origin_mm()[a] + (static_cast<double>(volume.dims()[a]) - 0.5) * sp;
    const double o = ray.origin_mm[a];
    if (d[a] == 0.0) {
      if (o < lo || o > hi) return std::nullopt;  // parallel to this slab and outside it
      continue;
    }
    double ta = (lo - o) / d[a], tb = (hi - o) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  if (!(t0 <= t1)) return std::nullopt;
  return std::pair{t0, t1};
}

ProbeResult probe_ray(const Volume& volume, const ValueWindow& window, const MagnitudeSource& magnitudes,
                      double g_max, const ProbeRay& ray, const ProbeOptions& options) {
  if (magnitudes.size() != volume.voxel_count())
    throw std::invalid_argument("probe: the gradient magnitudes do not match the volume's voxel count");
  const auto& sp = volume.spacing_mm();
  const double step = options.step_mm > 0.0 ? options.step_mm : 0.5 * std::min({sp[0], sp[1], sp[2]});
  if (!std::isfinite(step)) throw std::invalid_argument("probe: the step must be finite");

  ProbeResult result;
  const auto range = clip_ray_to_box(volume, ray);
  if (!range) return result;
  const Vec3d d = normalized_direction(ray.direction);
  const double span = range->second - range->first;
  const double count = std::floor(span / step) + 1.0;
  if (count > static_cast<double>(options.max_samples))
    throw std::invalid_argument("probe: the step is too small for this ray (more than max_samples samples)");
  const std::size_t n = static_cast<std::size_t>(count);
  const double g_scale = (g_max > 0.0 && std::isfinite(g_max)) ? 1.0 / g_max : 0.0;

  result.samples.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    ProbeSample p;
    p.t_mm = range->first + static_cast<double>(k) * step;
    for (int a = 0; a < 3; ++a) p.position_mm[a] = ray.origin_mm[a] + p.t_mm * d[a];
    const Trilinear t = trilinear_at(volume, p.position_mm);
    p.value = interpolate(volume, t, [&](std::size_t i) { return volume.value(i); });
    p.s = window.normalize(p.value);
    const double g = interpolate(volume, t, [&](std::size_t i) { return static_cast<double>(magnitudes.at(i)); });
    p.g = static_cast<float>(std::isfinite(g) ? std::clamp(g * g_scale, 0.0, 1.0) : 0.0);
    result.g_peak = std::max(result.g_peak, static_cast<double>(p.g));
    result.samples.push_back(p);
  }

  const double threshold = std::max(options.boundary_relative * result.g_peak, options.min_boundary_g);
  const std::size_t samples_per_voxel =
      std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(std::min({sp[0], sp[1], sp[2]}) / step)));
  if (result.g_peak > 0.0) result.boundary = find_boundary(result.samples, threshold, samples_per_voxel);
  if (result.boundary.found()) {
    result.material = find_material_behind(result.samples, result.boundary);
    result.first_feature = result.boundary.index;
  } else {
    std::size_t change = 0;
    result.material = find_material_change(result.samples, options.material_delta_s, change);
    if (result.material.found()) result.first_feature = change;  // where s first changed
  }
  return result;
}

std::vector<float> probe_y(const Volume& volume, std::span<const float> y, const ProbeResult& result) {
  if (y.size() != volume.voxel_count()) throw std::invalid_argument("probe_y: y does not match the volume's voxel count");
  std::vector<float> out;
  out.reserve(result.samples.size());
  for (const ProbeSample& p : result.samples)
    out.push_back(static_cast<float>(
        interpolate(volume, trilinear_at(volume, p.position_mm), [&](std::size_t i) { return static_cast<double>(y[i]); })));
  return out;
}

}  // namespace tfwb
