#include "classify/analysis/contour_spectrum.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>
#include <type_traits>

#include "classify/analysis/value_binner.h"
#include "classify/io/byte_io.h"
#include "classify/parallel.h"

namespace tfwb {
namespace {

// Per bin: the sum of the finite |grad f| and how many voxels gave one.
struct GradientSums {
  std::vector<double> sum, finite;
  explicit GradientSums(std::size_t bins) : sum(bins, 0.0), finite(bins, 0.0) {}
};

constexpr std::size_t kLanes = 4;
constexpr std::size_t kPiece = std::size_t{1} << 16;  // voxels whose magnitudes are read at once

template <class T>
using Bits = std::conditional_t<sizeof(T) == 1, std::uint8_t, std::uint16_t>;

// Sums |grad f| per value bin. Each worker sums its contiguous range into its own sums; they are
// added in the order of the ranges, so that one machine gives the same numbers on every run.
template <class T>
GradientSums gradient_sums(const Volume& volume, const MagnitudeSource& source, const ValueBinner& binner,
                           std::size_t bins) {
  const T* voxels = volume.voxels<T>().data();
  std::vector<std::uint16_t> table;  // stored bit pattern -> value code, for 8- and 16-bit integers
  if constexpr (std::is_integral_v<T> && sizeof(T) <= 2) {
    table.resize(std::size_t{1} << (8 * sizeof(T)));
    for (std::size_t b = 0; b < table.size(); ++b)
      table[b] = binner.code(static_cast<double>(std::bit_cast<T>(static_cast<Bits<T>>(b))) * volume.scale() +
                             volume.offset());
  }
  const double scale = volume.scale(), offset = volume.offset();
  std::map<std::size_t, GradientSums> parts;  // by the first voxel of the range
  std::mutex merge;
  parallel_for(
      0, volume.voxel_count(),
      [&](std::size_t i0, std::size_t i1) {
        // Four lanes of sums, voxel i adding to lane i % 4: runs of voxels in one bin (most of a
        // CT) then add into four chains instead of waiting on one.
        GradientSums lanes(kLanes * bins);
        std::vector<float> computed(source.held() ? 0 : std::min(i1 - i0, kPiece));
        for (std::size_t p0 = i0; p0 < i1; p0 += kPiece) {  // pieces: a computed source's scratch stays small
          const std::size_t p1 = std::min(i1, p0 + kPiece);
          const float* magnitudes = source.read(p0, p1 - p0, computed.data());  // voxel i at i - p0
          for (std::size_t i = p0; i < p1; ++i) {
            std::uint16_t code = 0;
            if constexpr (std::is_integral_v<T> && sizeof(T) <= 2)
              code = table[std::bit_cast<Bits<T>>(voxels[i])];
            else
              code = binner.code(static_cast<double>(voxels[i]) * scale + offset);
            const float m = magnitudes[i - p0];
            if (code < bins && std::isfinite(m)) {
              const std::size_t at = (i % kLanes) * bins + code;
              lanes.sum[at] += m;
              lanes.finite[at] += 1.0;
            }
          }
        }
        GradientSums local(bins);
        for (std::size_t lane = 0; lane < kLanes; ++lane)
          for (std::size_t b = 0; b < bins; ++b) {
            local.sum[b] += lanes.sum[lane * bins + b];
            local.finite[b] += lanes.finite[lane * bins + b];
          }
        std::lock_guard lock(merge);
        parts.emplace(i0, std::move(local));
      },
      1 << 16);
  GradientSums total(bins);
  for (const auto& [begin, part] : parts)
    for (std::size_t b = 0; b < bins; ++b) {
      total.sum[b] += part.sum[b];
      total.finite[b] += part.finite[b];
    }
  return total;
}

void append_number(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, result.ptr);
}

}  // namespace

ContourSpectrum compute_contour_spectrum(const Volume& volume, const MagnitudeSource& gradient_magnitudes,
                                         const Histogram1D& histogram) {
  if (gradient_magnitudes.size() != volume.voxel_count())
    throw std::invalid_argument("contour spectrum: " + std::to_string(gradient_magnitudes.size()) +
                                " gradient magnitudes for " + std::to_string(volume.voxel_count()) + " voxels");
  if (histogram.bins() == 0 || histogram.total() != volume.voxel_count())
    throw std::invalid_argument("contour spectrum: the histogram counts " + std::to_string(histogram.total()) +
                                " voxels of a volume of " + std::to_string(volume.voxel_count()));
  const std::size_t bins = histogram.bins();
  const ValueBinner binner(histogram.window, bins);
  const GradientSums sums = visit_scalar(volume.type(), [&](auto tag) {
    return gradient_sums<decltype(tag)>(volume, gradient_magnitudes, binner, bins);
  });

  ContourSpectrum s;
  s.histogram = histogram;
  const Vec3d& h = volume.spacing_mm();
  s.voxel_volume_mm3 = h[0] * h[1] * h[2];
  const double width = (histogram.window.hi - histogram.window.lo) / static_cast<double>(bins);
  s.area_mm2.resize(bins);
  s.enclosed_volume_mm3.resize(bins);
  s.mean_gradient.resize(bins);
  double at_or_above = static_cast<double>(histogram.above);  // voxels with f >= bin_lo(i), from the top
  for (std::size_t k = bins; k-- > 0;) {
    at_or_above += histogram.counts[k];
    s.enclosed_volume_mm3[k] = at_or_above * s.voxel_volume_mm3;
    s.area_mm2[k] = width > 0.0 ? sums.sum[k] * s.voxel_volume_mm3 / width : std::nan("");
    s.mean_gradient[k] = sums.finite[k] > 0.0 ? sums.sum[k] / sums.finite[k] : std::nan("");
    s.nonfinite_gradient += static_cast<std::size_t>(histogram.counts[k] - sums.finite[k]);
  }
  return s;
}

std::vector<float> normalized_curve(std::span<const double> values) {
  double top = 0.0;
  for (const double v : values)
    if (std::isfinite(v)) top = std::max(top, v);
  std::vector<float> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    if (std::isnan(v)) out[i] = std::nanf("");
    else out[i] = top > 0.0 && std::isfinite(v) ? static_cast<float>(std::clamp(v / top, 0.0, 1.0)) : 0.0f;
  }
  return out;
}

std::string contour_spectrum_csv(const ContourSpectrum& s) {
  std::string out = "bin_lo,bin_hi,value_centre,count,area_mm2,enclosed_volume_mm3,mean_gradient\n";
  for (std::size_t i = 0; i < s.bins(); ++i) {
    for (const double v : {s.bin_lo(i), s.bin_hi(i), s.bin_centre(i), s.histogram.counts[i], s.area_mm2[i],
                           s.enclosed_volume_mm3[i]}) {
      append_number(out, v);
      out += ',';
    }
    append_number(out, s.mean_gradient[i]);
    out += '\n';
  }
  return out;
}

void write_contour_spectrum_csv(const std::filesystem::path& path, const ContourSpectrum& spectrum) {
  write_file_atomic(path, contour_spectrum_csv(spectrum));
}

}  // namespace tfwb
