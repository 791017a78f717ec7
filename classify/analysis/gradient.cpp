#include "classify/analysis/gradient.h"

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cmath>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "classify/analysis/float_percentile.h"
#include "classify/analysis/magnitude_source.h"
#include "classify/parallel.h"

namespace tfwb {
namespace {

// Differences are taken in float where float holds every stored value exactly (8/16-bit
// integers, f32), in double for 32-bit integers and f64.
template <class T>
using DiffType = std::conditional_t<(sizeof(T) <= 2 || std::is_same_v<T, float>), float, double>;

// The neighbours and the factor of one axis at index i of n: f'(i) = (f(plus) - f(minus)) * factor.
struct Stencil {
  std::size_t minus, plus;
  double factor;  // data scale / distance in mm
};

Stencil stencil(std::size_t i, std::size_t n, double spacing_mm, double scale) {
  if (n == 1) return {0, 0, 0.0};
  if (i == 0) return {0, 1, scale / spacing_mm};
  if (i == n - 1) return {n - 2, n - 1, scale / spacing_mm};
  return {i - 1, i + 1, scale / (2.0 * spacing_mm)};
}

// The gradient of rows [row_begin, row_end) (row = y + ny z), handed voxel by voxel to
// emit(row, x, gx, gy, gz) in the difference type.
template <class T, class Emit>
void gradient_rows(const T* voxels, const Dims& d, const Vec3d& h, double scale, std::size_t row_begin,
                   std::size_t row_end, Emit&& emit_voxel, std::atomic<std::size_t>* rows_done,
                   const std::function<void(double)>& progress) {
  using A = DiffType<T>;
  const std::size_t nx = d[0], ny = d[1], nz = d[2];
  const A fx_inside = static_cast<A>(scale / (2.0 * h[0]));
  const A fx_border = static_cast<A>(scale / h[0]);
  for (std::size_t row = row_begin; row < row_end; ++row) {
    const std::size_t y = row % ny, z = row / ny;
    const Stencil sy = stencil(y, ny, h[1], scale), sz = stencil(z, nz, h[2], scale);
    const T* f = voxels + nx * (y + ny * z);
    const T* fym = voxels + nx * (sy.minus + ny * z);
    const T* fyp = voxels + nx * (sy.plus + ny * z);
    const T* fzm = voxels + nx * (y + ny * sz.minus);
    const T* fzp = voxels + nx * (y + ny * sz.plus);
    const A fy = static_cast<A>(sy.factor), fz = static_cast<A>(sz.factor);

    auto emit = [&](std::size_t x, A gx) {
      A gy = (static_cast<A>(fyp[x]) - static_cast<A>(fym[x])) * fy;
      A gz = (static_cast<A>(fzp[x]) - static_cast<A>(fzm[x])) * fz;
      if constexpr (std::is_floating_point_v<T>) {
        // A non-finite voxel gets a NaN gradient even where its own stencil skips it:
        // v - v is 0 for finite v and NaN for NaN and +-Inf.
        const A own = static_cast<A>(f[x]) - static_cast<A>(f[x]);
        gx += own, gy += own, gz += own;
      }
      emit_voxel(row, x, gx, gy, gz);
    };
    if (nx == 1) {
      emit(0, (static_cast<A>(f[0]) - static_cast<A>(f[0])) * A(0));
    } else {
      emit(0, (static_cast<A>(f[1]) - static_cast<A>(f[0])) * fx_border);
      for (std::size_t x = 1; x + 1 < nx; ++x) emit(x, (static_cast<A>(f[x + 1]) - static_cast<A>(f[x - 1])) * fx_inside);
      emit(nx - 1, (static_cast<A>(f[nx - 1]) - static_cast<A>(f[nx - 2])) * fx_border);
    }
    if (progress) {
      const std::size_t done = rows_done->fetch_add(1) + 1;
      if (done % 64 == 0) progress(static_cast<double>(done) / static_cast<double>(ny * nz));
    }
  }
}

std::size_t rows_per_chunk(const Dims& d) { return std::max<std::size_t>(1, 4096 / d[0]); }

}  // namespace

GradientField GradientField::compute(const Volume& volume, GradientParts parts,
                                     const std::function<void(double)>& progress) {
  GradientField field;
  field.dims_ = volume.dims();
  const std::size_t n = volume.voxel_count();
  const bool with_vectors = parts == GradientParts::VectorsAndMagnitudes;
  if (with_vectors) field.vectors_ = LargeArray<std::array<float, 3>>(n);  // every element written below
  field.magnitudes_ = LargeArray<float>(n);
  const std::size_t nx = field.dims_[0], rows = field.dims_[1] * field.dims_[2];
  std::array<float, 3>* vectors = field.vectors_.data();
  float* magnitudes = field.magnitudes_.data();
  std::atomic<std::size_t> rows_done{0};
  visit_scalar(volume.type(), [&](auto tag) {
    using T = decltype(tag);
    const T* voxels = volume.voxels<T>().data();
    auto rows_of = [&](auto with) {
      constexpr bool kVectors = decltype(with)::value;
      return [&](std::size_t r0, std::size_t r1) {
        gradient_rows(voxels, field.dims_, volume.spacing_mm(), volume.scale(), r0, r1,
                      [&](std::size_t row, std::size_t x, auto gx, auto gy, auto gz) {
                        const std::size_t i = nx * row + x;
                        if constexpr (kVectors)
                          vectors[i] = {static_cast<float>(gx), static_cast<float>(gy), static_cast<float>(gz)};
                        magnitudes[i] = static_cast<float>(std::sqrt(gx * gx + gy * gy + gz * gz));
                      },
                      &rows_done, progress);
      };
    };
    if (with_vectors) parallel_for(0, rows, rows_of(std::true_type{}), rows_per_chunk(field.dims_));
    else parallel_for(0, rows, rows_of(std::false_type{}), rows_per_chunk(field.dims_));
  });
  if (progress) progress(1.0);
  return field;
}

namespace {

// Rows [row_begin, row_end) to `sink`, in parallel; progress over every row of the volume.
void gradient_row_range(const Volume& volume, std::size_t row_begin, std::size_t row_end, const GradientRowSink& sink,
                        std::atomic<std::size_t>* rows_done, const std::function<void(double)>& progress) {
  const Dims& d = volume.dims();
  const std::size_t nx = d[0];
  row_end = std::min(row_end, d[1] * d[2]);
  visit_scalar(volume.type(), [&](auto tag) {
    using T = decltype(tag);
    const T* voxels = volume.voxels<T>().data();
    parallel_for(
        row_begin, row_end,
        [&](std::size_t r0, std::size_t r1) {
          std::vector<std::array<float, 3>> row_vectors(nx);
          for (std::size_t row = r0; row < r1; ++row) {
            gradient_rows(voxels, d, volume.spacing_mm(), volume.scale(), row, row + 1,
                          [&](std::size_t, std::size_t x, auto gx, auto gy, auto gz) {
                            row_vectors[x] = {static_cast<float>(gx), static_cast<float>(gy), static_cast<float>(gz)};
                          },
                          rows_done, progress);
            sink(row, row_vectors);
          }
        },
        rows_per_chunk(d));
  });
}

// The magnitudes of every row to `sink`, in parallel, computed as GradientField::compute
// computes them (in the difference type, then rounded to float).
void magnitude_rows(const Volume& volume, const GradientMagnitudeRowSink& sink, const std::function<void(double)>& progress) {
  const Dims& d = volume.dims();
  const std::size_t nx = d[0];
  std::atomic<std::size_t> rows_done{0};
  visit_scalar(volume.type(), [&](auto tag) {
    using T = decltype(tag);
    const T* voxels = volume.voxels<T>().data();
    parallel_for(
        0, d[1] * d[2],
        [&](std::size_t r0, std::size_t r1) {
          std::vector<float> row_magnitudes(nx);
          for (std::size_t row = r0; row < r1; ++row) {
            gradient_rows(voxels, d, volume.spacing_mm(), volume.scale(), row, row + 1,
                          [&](std::size_t, std::size_t x, auto gx, auto gy, auto gz) {
                            row_magnitudes[x] = static_cast<float>(std::sqrt(gx * gx + gy * gy + gz * gz));
                          },
                          &rows_done, progress);
            sink(row, row_magnitudes);
          }
        },
        rows_per_chunk(d));
  });
}

}  // namespace

void gradient_magnitudes_of(const Volume& volume, std::size_t first, std::size_t count, float* out) {
  if (count == 0) return;
  if (first > volume.voxel_count() || count > volume.voxel_count() - first)
    throw std::out_of_range("gradient_magnitudes_of: voxels past the volume");
  const Dims& d = volume.dims();
  const std::size_t nx = d[0], end = first + count;
  visit_scalar(volume.type(), [&](auto tag) {
    using T = decltype(tag);
    std::vector<float> row_magnitudes(nx);
    // Whole rows (the x stencil's borders are a row's ends), of which the range keeps its part.
    for (std::size_t row = first / nx; row * nx < end; ++row) {
      gradient_rows(volume.voxels<T>().data(), d, volume.spacing_mm(), volume.scale(), row, row + 1,
                    [&](std::size_t, std::size_t x, auto gx, auto gy, auto gz) {
                      row_magnitudes[x] = static_cast<float>(std::sqrt(gx * gx + gy * gy + gz * gz));
                    },
                    nullptr, {});
      const std::size_t lo = std::max(first, row * nx), hi = std::min(end, (row + 1) * nx);
      std::copy(row_magnitudes.begin() + (lo - row * nx), row_magnitudes.begin() + (hi - row * nx), out + (lo - first));
    }
  });
}

void for_each_gradient_row(const Volume& volume, const GradientRowSink& sink,
                           const std::function<void(double)>& progress) {
  std::atomic<std::size_t> rows_done{0};
  gradient_row_range(volume, 0, volume.dims()[1] * volume.dims()[2], sink, &rows_done, progress);
  if (progress) progress(1.0);
}

void for_each_gradient_row(const Volume& volume, std::size_t row_begin, std::size_t row_end,
                           const GradientRowSink& sink) {
  gradient_row_range(volume, row_begin, row_end, sink, nullptr, {});
}

void for_each_gradient_magnitude_row(const Volume& volume, const GradientMagnitudeRowSink& sink,
                                     const std::function<void(double)>& progress) {
  magnitude_rows(volume, sink, progress);
  if (progress) progress(1.0);
}

double GradientField::percentile(double p) const {
  const std::size_t n = magnitudes_.size();
  const float* m = magnitudes_.data();
  constexpr std::size_t kMinChunk = 1 << 16;
  return two_pass_percentile(
      [&](const FloatChunkSink& sink, int) {
        parallel_for(0, n, [&](std::size_t i0, std::size_t i1) { sink({m + i0, i1 - i0}); }, kMinChunk);
      },
      p);
}

}  // namespace tfwb
