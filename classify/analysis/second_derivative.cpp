#include "classify/analysis/second_derivative.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "classify/analysis/float_percentile.h"
#include "classify/parallel.h"

namespace tfwb {
namespace {

// The gradient's stencil along one axis (gradient.h): f'(i) = (f(plus) - f(minus)) * factor.
struct FirstStencil {
  std::size_t minus = 0, plus = 0;
  double factor = 0.0;  // 1 / distance in mm
};
FirstStencil first_stencil(std::size_t i, std::size_t n, double h) {
  if (n == 1) return {0, 0, 0.0};
  if (i == 0) return {0, 1, 1.0 / h};
  if (i == n - 1) return {n - 2, n - 1, 1.0 / h};
  return {i - 1, i + 1, 1.0 / (2.0 * h)};
}

// The second difference along one axis: f''(i) = (f(c + 1) - 2 f(c) + f(c - 1)) * factor, the
// centre c clamped inside; factor 0 (and c = 1 never read) when the axis has fewer than 3 voxels.
struct SecondStencil {
  std::size_t centre = 0;
  double factor = 0.0;  // 1 / h^2
};
SecondStencil second_stencil(std::size_t i, std::size_t n, double h) {
  if (n < 3) return {0, 0.0};
  return {std::clamp<std::size_t>(i, 1, n - 2), 1.0 / (h * h)};
}

template <class T>
void second_derivative_row(const T* voxels, const Dims& d, const Vec3d& h, double scale, std::size_t row,
                           std::vector<FirstStencil>& sx, std::vector<SecondStencil>& cx, float* out) {
  const std::size_t nx = d[0], ny = d[1], nz = d[2];
  const std::size_t y = row % ny, z = row / ny;
  const FirstStencil sy = first_stencil(y, ny, h[1]), sz = first_stencil(z, nz, h[2]);
  const SecondStencil cy = second_stencil(y, ny, h[1]), cz = second_stencil(z, nz, h[2]);
  auto f = [&](std::size_t x, std::size_t yy, std::size_t zz) { return static_cast<double>(voxels[x + nx * (yy + ny * zz)]); };
  auto second = [&](const SecondStencil& c, auto&& at) {
    if (c.factor == 0.0) return 0.0;
    return (at(c.centre + 1) - 2.0 * at(c.centre) + at(c.centre - 1)) * c.factor;
  };
  for (std::size_t x = 0; x < nx; ++x) {
    const double own = f(x, y, z);
    if (!std::isfinite(own)) {
      out[x] = std::numeric_limits<float>::quiet_NaN();
      continue;
    }
    const FirstStencil& a = sx[x];
    const double gx = (f(a.plus, y, z) - f(a.minus, y, z)) * a.factor;
    const double gy = (f(x, sy.plus, z) - f(x, sy.minus, z)) * sy.factor;
    const double gz = (f(x, y, sz.plus) - f(x, y, sz.minus)) * sz.factor;
    const double g2 = gx * gx + gy * gy + gz * gz;
    if (g2 == 0.0) {
      out[x] = 0.0f;
      continue;
    }
    const double hxx = second(cx[x], [&](std::size_t i) { return f(i, y, z); });
    const double hyy = second(cy, [&](std::size_t i) { return f(x, i, z); });
    const double hzz = second(cz, [&](std::size_t i) { return f(x, y, i); });
    const double hxy = (f(a.plus, sy.plus, z) - f(a.plus, sy.minus, z) - f(a.minus, sy.plus, z) +
                        f(a.minus, sy.minus, z)) * a.factor * sy.factor;
    const double hxz = (f(a.plus, y, sz.plus) - f(a.plus, y, sz.minus) - f(a.minus, y, sz.plus) +
                        f(a.minus, y, sz.minus)) * a.factor * sz.factor;
    const double hyz = (f(x, sy.plus, sz.plus) - f(x, sy.plus, sz.minus) - f(x, sy.minus, sz.plus) +
                        f(x, sy.minus, sz.minus)) * sy.factor * sz.factor;
    const double quadratic = gx * gx * hxx + gy * gy * hyy + gz * gz * hzz +
                             2.0 * (gx * gy * hxy + gx * gz * hxz + gy * gz * hyz);
    // Data values are stored * scale + offset: g scales by `scale`, H too, so f'' by `scale`.
    const double value = quadratic / g2 * scale;
    out[x] = std::isfinite(value) ? static_cast<float>(value) : std::numeric_limits<float>::quiet_NaN();
  }
}

}  // namespace

void for_each_second_derivative_row(const Volume& volume, const SecondDerivativeRowSink& sink,
                                    const std::function<void(double)>& progress) {
  const Dims& d = volume.dims();
  const std::size_t nx = d[0], rows = d[1] * d[2];
  std::atomic<std::size_t> rows_done{0};
  visit_scalar(volume.type(), [&](auto tag) {
    using T = decltype(tag);
    const T* voxels = volume.voxels<T>().data();
    parallel_for(
        0, rows,
        [&](std::size_t r0, std::size_t r1) {
          std::vector<FirstStencil> sx(nx);
          std::vector<SecondStencil> cx(nx);
          for (std::size_t x = 0; x < nx; ++x)
            sx[x] = first_stencil(x, nx, volume.spacing_mm()[0]), cx[x] = second_stencil(x, nx, volume.spacing_mm()[0]);
          std::vector<float> values(nx);
          for (std::size_t row = r0; row < r1; ++row) {
            second_derivative_row(voxels, d, volume.spacing_mm(), volume.scale(), row, sx, cx, values.data());
            sink(row, values);
            if (progress) {
              const std::size_t done = rows_done.fetch_add(1) + 1;
              if (done % 64 == 0) progress(static_cast<double>(done) / static_cast<double>(rows));
            }
          }
        },
        std::max<std::size_t>(1, 4096 / nx));
  });
  if (progress) progress(1.0);
}

LargeArray<float> compute_second_derivative(const Volume& volume, const std::function<void(double)>& progress) {
  LargeArray<float> field(volume.voxel_count());
  float* out = field.data();
  const std::size_t nx = volume.dims()[0];
  for_each_second_derivative_row(
      volume,
      [&](std::size_t row, std::span<const float> values) { std::copy(values.begin(), values.end(), out + nx * row); },
      progress);
  return field;
}

double absolute_percentile(std::span<const float> values, double p) {
  if (!(p >= 0.0 && p <= 100.0)) throw std::invalid_argument("f'' percentile must lie in [0, 100]");
  // |f''| a chunk at a time into a small buffer per chunk, not a copy of the whole field.
  constexpr std::size_t kChunk = std::size_t{1} << 16;
  const FloatSource magnitudes = [&](const FloatChunkSink& sink, int) {
    parallel_for(0, values.size(), [&](std::size_t begin, std::size_t end) {
      std::vector<float> absolute(std::min(kChunk, end - begin));
      for (std::size_t start = begin; start < end; start += kChunk) {
        const std::span<const float> part = values.subspan(start, std::min(kChunk, end - start));
        std::transform(part.begin(), part.end(), absolute.begin(), [](float v) { return std::fabs(v); });
        sink({absolute.data(), part.size()});
      }
    }, kChunk);
  };
  return two_pass_percentile(magnitudes, p);
}

}  // namespace tfwb
