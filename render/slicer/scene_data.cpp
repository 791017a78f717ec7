#include "render/slicer/scene_data.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "classify/analysis/bspline_prefilter.h"
#include "classify/parallel.h"

namespace tfwb {

namespace {

// The number of stored steps the window spans when the volume holds integers and the window
// runs from a whole stored value over a whole number N <= 65535 of steps: then s = k / N with
// k = clamp(stored - window start, 0, N). 0 otherwise.
int window_levels(const Volume& volume, const ValueWindow& window) {
  if (is_floating(volume.type()) || !(volume.scale() != 0.0)) return 0;
  const double steps = (window.hi - window.lo) / volume.scale();
  const double start = (window.lo - volume.offset()) / volume.scale();
  const auto whole = [](double x) { return std::abs(x - std::round(x)) <= 1e-9 * std::max(1.0, std::abs(x)); };
  if (!(steps >= 1.0 && steps <= 65535.0) || !whole(steps) || !whole(start)) return 0;
  return static_cast<int>(std::round(steps));
}

}  // namespace

// Whether every s of such a field lies on its levels needs no pass over the voxels: the value
// of an integer stored x is scale x + offset, exact in double for these volumes, so s =
// k / levels up to one float rounding of the quotient, and |s levels - k| <= levels 2^-24 <
// 0.004 for levels <= 65535: always within the half step that rounding k back needs.
ScalarField ScalarField::view_of(const Volume& volume, const ValueWindow& window) {
  ScalarField field;
  field.dims = volume.dims();
  field.spacing_mm = {volume.spacing_mm()[0], volume.spacing_mm()[1], volume.spacing_mm()[2]};
  field.levels = window_levels(volume, window);
  field.view_source = &volume;
  field.view_window = window;
  return field;
}

ScalarField ScalarField::bspline_coefficients() const {
  ScalarField c;
  c.dims = dims;
  c.spacing_mm = spacing_mm;
  c.s.resize(size());
  read(0, c.s.size(), c.s.data());
  bspline_prefilter(c.s, dims);
  return c;
}

ScalarField ScalarField::from_volume(const Volume& volume, const ValueWindow& window) {
  ScalarField field = view_of(volume, window);
  field.s.resize(field.size());
  parallel_for(0, field.s.size(), [&](std::size_t lo, std::size_t hi) { field.read(lo, hi - lo, field.s.data() + lo); },
               1 << 16);
  field.view_source = nullptr;
  return field;
}

void ScalarField::read(std::size_t first, std::size_t count, float* out) const {
  if (!view_source) {
    std::copy_n(s.begin() + static_cast<std::ptrdiff_t>(first), count, out);
    return;
  }
  const Volume& volume = *view_source;
  const double scale = volume.scale(), offset = volume.offset();
  visit_scalar(volume.type(), [&](auto tag) {
    using T = decltype(tag);
    const T* stored = volume.voxels<T>().data() + first;
    for (std::size_t i = 0; i < count; ++i) {
      const float v = view_window.normalize(static_cast<double>(stored[i]) * scale + offset);
      out[i] = std::isnan(v) ? 0.f : v;  // a NaN voxel is treated as empty space
    }
  });
}

std::span<const float> ScalarField::samples(std::vector<float>& storage) const {
  if (!view_source) return s;
  storage.resize(size());
  parallel_for(0, storage.size(), [&](std::size_t lo, std::size_t hi) { read(lo, hi - lo, storage.data() + lo); },
               1 << 16);
  return storage;
}

double ScalarField::min_spacing_mm() const { return std::min({spacing_mm.x, spacing_mm.y, spacing_mm.z}); }

namespace {

void check_g_max(double g_max) {
  if (!(g_max > 0.0) || !std::isfinite(g_max)) throw std::invalid_argument("g_max must be positive and finite");
}

// One texel: (grad f / g_max shortened to length 1 where longer, min(|grad f| / g_max, 1)) in
// 16-bit snorm, a non-finite component as 0.
std::array<std::int16_t, 4> gradient_texel(const std::array<float, 3>& gradient, float inverse_g_max) {
  std::array<float, 3> v{};
  for (int c = 0; c < 3; ++c) v[c] = std::isfinite(gradient[c]) ? gradient[c] * inverse_g_max : 0.f;
  const float length = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  const float shorten = length > 1.f ? 1.f / length : 1.f;
  return {GradientVolume::snorm16(v[0] * shorten), GradientVolume::snorm16(v[1] * shorten),
          GradientVolume::snorm16(v[2] * shorten), GradientVolume::snorm16(std::min(1.f, length))};
}

}  // namespace

GradientVolume GradientVolume::from_vectors(const Dims& dims, std::span<const std::array<float, 3>> gradients,
                                            double g_max) {
  check_g_max(g_max);
  if (gradients.size() != dims[0] * dims[1] * dims[2])
    throw std::invalid_argument("gradient count does not match the volume's dimensions");
  GradientVolume out;
  out.dims = dims;
  out.g_max = g_max;
  out.texels = LargeArray<std::array<std::int16_t, 4>>(gradients.size());  // every texel written below, in parallel
  const float inv = static_cast<float>(1.0 / g_max);
  parallel_for(0, gradients.size(), [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) out.texels[i] = gradient_texel(gradients[i], inv);
  }, 1 << 16);
  return out;
}

GradientVolume GradientVolume::from_volume(const Volume& volume, double g_max,
                                           const std::function<void(double)>& progress) {
  check_g_max(g_max);
  GradientVolume out;
  out.dims = volume.dims();
  out.g_max = g_max;
  out.texels = LargeArray<std::array<std::int16_t, 4>>(volume.voxel_count());  // every texel written below, in parallel
  const float inv = static_cast<float>(1.0 / g_max);
  std::array<std::int16_t, 4>* texels = out.texels.data();
  const std::size_t nx = out.dims[0];
  for_each_gradient_row(
      volume,
      [&](std::size_t row, std::span<const std::array<float, 3>> vectors) {
        std::array<std::int16_t, 4>* t = texels + nx * row;
        for (std::size_t x = 0; x < nx; ++x) t[x] = gradient_texel(vectors[x], inv);
      },
      progress);
  return out;
}

void GradientVolume::rows_of(const Volume& volume, double g_max, std::size_t row_begin, std::size_t row_end,
                             std::array<std::int16_t, 4>* out) {
  check_g_max(g_max);
  const float inv = static_cast<float>(1.0 / g_max);
  const std::size_t nx = volume.dims()[0];
  for_each_gradient_row(volume, row_begin, row_end, [&](std::size_t row, std::span<const std::array<float, 3>> vectors) {
    std::array<std::int16_t, 4>* t = out + nx * (row - row_begin);
    for (std::size_t x = 0; x < nx; ++x) t[x] = gradient_texel(vectors[x], inv);
  });
}

PreintegrationTexture PreintegrationTexture::from_table(const PreintegrationTable& table, bool with_indirect) {
  return {table.size, 1, table.length, table.rgba, table.depth,
          with_indirect ? table.indirect_rgba() : std::vector<float>{}};
}

PreintegrationTexture PreintegrationTexture::from_integrals(const PreintegrationIntegrals& integrals) {
  return from_integrals(integrals, PreintegrationTexture{});
}

PreintegrationTexture PreintegrationTexture::from_integrals(const PreintegrationIntegrals& integrals,
                                                            PreintegrationTexture&& recycled) {
  PreintegrationTexture t = std::move(recycled);
  t.size = integrals.size;
  t.gradient_bins = integrals.rows;
  t.segment_length_mm = 0.0;
  t.rgba.assign(integrals.rgba.begin(), integrals.rgba.end());
  t.depth = {};
  t.indirect_rgba.assign(integrals.indirect.begin(), integrals.indirect.end());
  t.integrals = true;
  t.l0_mm = integrals.l0;
  return t;
}

PreintegrationTexture PreintegrationTexture::from_table(const PreintegrationTable3D& table, bool with_indirect) {
  return from_table(table, with_indirect, PreintegrationTexture{});
}

PreintegrationTexture PreintegrationTexture::from_table(const PreintegrationTable3D& table, bool with_indirect,
                                                        PreintegrationTexture&& recycled) {
  PreintegrationTexture t = std::move(recycled);
  t.integrals = false;  // whatever the recycled texture held
  t.l0_mm = 0.0;
  t.size = table.size;
  t.gradient_bins = table.gradient_bins();
  t.segment_length_mm = table.slices.empty() ? 0.0 : table.slices.front().length;
  table.rgba(t.rgba);
  table.depth(t.depth);
  if (with_indirect)
    table.indirect_rgba(t.indirect_rgba);
  else
    t.indirect_rgba = {};
  return t;
}

}  // namespace tfwb
