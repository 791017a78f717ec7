#include "classify/analysis/histogram.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <mutex>
#include <numeric>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "classify/analysis/value_binner.h"
#include "classify/large_array.h"
#include "classify/parallel.h"

// How the counting works. cv::calcHist counts 8/16-bit images fastest, so nothing is counted in
// floating point:
// - 8- and 16-bit volumes, 1D: calcHist counts the stored values themselves (256 or 65536 bins),
//   then each stored value's count moves to the bin of its data value (a rebinning that is exact,
//   since every stored value has one data value).
// - other volumes, 1D: each voxel becomes a 16-bit code (bin, or below / above / non-finite)
//   that calcHist counts.
// - 2D: g becomes a bin code; the value is the stored 8-bit value (rebinned as above) or a
//   16-bit value code, and calcHist counts the pairs.
// The volume is split into pieces of at most 2^24 voxels: calcHist returns float counts, exact
// only up to 2^24, so each piece gets its own calcHist call and the pieces add up in double.
// Pieces run in parallel.

namespace tfwb {
namespace {

constexpr std::size_t kMaxPieceVoxels = std::size_t{1} << 24;
constexpr std::size_t kMinPieceVoxels = std::size_t{1} << 20;

// Pieces large enough that calcHist's per-call work on the histogram itself stays small.
std::size_t piece_voxels(std::size_t histogram_size) {
  return std::clamp<std::size_t>(4 * histogram_size, kMinPieceVoxels, kMaxPieceVoxels);
}

struct NoScratch {
  explicit NoScratch(std::size_t) {}
};

// Sums body(begin, end, local, scratch) over pieces of [0, n). Each worker counts into its own
// local counts of `size` entries, merged at the end, and reuses one Scratch(piece) for its pieces.
template <class Scratch, class Body>
std::vector<double> count_pieces(std::size_t n, std::size_t size, std::size_t piece, Body&& body) {
  std::vector<double> total(size, 0.0);
  std::mutex merge;
  const std::size_t pieces = (n + piece - 1) / piece;
  parallel_for(0, pieces, [&](std::size_t p0, std::size_t p1) {
    std::vector<double> local(size, 0.0);
    Scratch scratch(std::min(n, piece));
    for (std::size_t p = p0; p < p1; ++p) body(p * piece, std::min(n, (p + 1) * piece), local, scratch);
    std::lock_guard lock(merge);
    for (std::size_t i = 0; i < size; ++i) total[i] += local[i];
  });
  return total;
}

// Per-worker code images for the pieces.
// A piece's magnitudes where the source computes them (made on first use).
struct MagnitudeScratch {
  std::vector<float> computed;
  float* magnitudes(std::size_t n) {
    if (computed.size() < n) computed.resize(n);
    return computed.data();
  }
};
template <class Code>
struct CodeScratch : MagnitudeScratch {
  explicit CodeScratch(std::size_t piece) : codes(piece) {}
  LargeArray<Code> codes;
};
template <class Code>
struct PairScratch : MagnitudeScratch {
  explicit PairScratch(std::size_t piece) : g(piece), value(piece) {}
  LargeArray<Code> g, value;
};

// Adds cv::calcHist of `images` (channels 0..images.size()-1, each counted over [0, sizes[c])
// with one bin per code) to `counts`, row-major by the first image.
void add_calc_hist(const std::vector<cv::Mat>& images, const std::vector<int>& sizes, const cv::Mat& mask,
                   std::vector<double>& counts) {
  const int dims = static_cast<int>(images.size());
  std::vector<int> channels(images.size());
  std::iota(channels.begin(), channels.end(), 0);
  std::vector<std::array<float, 2>> range_values(images.size());
  std::vector<const float*> ranges(images.size());
  for (std::size_t c = 0; c < images.size(); ++c) {
    range_values[c] = {0.0f, static_cast<float>(sizes[c])};
    ranges[c] = range_values[c].data();
  }
  cv::Mat hist;
  cv::calcHist(images.data(), dims, channels.data(), mask, hist, dims, sizes.data(), ranges.data(), true, false);
  const float* h = hist.ptr<float>();
  const std::size_t total = hist.total();
  for (std::size_t i = 0; i < total; ++i) counts[i] += h[i];
}

template <class T>
cv::Mat wrap(const T* data, std::size_t n) {
  static_assert(sizeof(T) <= 2);
  return cv::Mat(1, static_cast<int>(n), sizeof(T) == 1 ? CV_8U : CV_16U, const_cast<T*>(data));
}

// The code of a normalized gradient magnitude g: 0..bins-1 its bin, bins for NaN.
inline std::uint16_t gradient_code(float g, std::size_t bins) {
  if (std::isnan(g)) return static_cast<std::uint16_t>(bins);
  if (!(g > 0.0f)) return 0;
  if (g >= 1.0f) return static_cast<std::uint16_t>(bins - 1);
  // g M in double is exact (24-bit mantissa times a bin count below 2^11), so is its floor.
  return static_cast<std::uint16_t>(
      std::min(static_cast<std::size_t>(static_cast<double>(g) * static_cast<double>(bins)), bins - 1));
}

template <class T>
constexpr bool kCountsStoredValues = std::is_integral_v<T> && sizeof(T) <= 2;

template <class T>
using Bits = std::conditional_t<sizeof(T) == 1, std::uint8_t, std::uint16_t>;

// code_of_bits[b]: the value code of the stored value whose bit pattern is b.
template <class T>
std::vector<std::uint16_t> value_code_table(const Volume& volume, const ValueBinner& binner) {
  std::vector<std::uint16_t> table(std::size_t{1} << (8 * sizeof(T)));
  for (std::size_t b = 0; b < table.size(); ++b) {
    const T stored = std::bit_cast<T>(static_cast<Bits<T>>(b));
    table[b] = binner.code(static_cast<double>(stored) * volume.scale() + volume.offset());
  }
  return table;
}

void check_bins(std::size_t bins, std::size_t max_bins, const char* what) {
  if (bins < 1 || bins > max_bins)
    throw std::invalid_argument(std::string(what) + " must lie in [1, " + std::to_string(max_bins) + "], got " +
                                std::to_string(bins));
}

void check_window(const ValueWindow& w) {
  if (!std::isfinite(w.lo) || !std::isfinite(w.hi) || w.hi < w.lo)
    throw std::invalid_argument("histogram value window must be finite with lo <= hi, got [" + std::to_string(w.lo) +
                                ", " + std::to_string(w.hi) + "]");
}

template <class T>
Histogram1D histogram_1d(const Volume& volume, std::size_t bins, const ValueWindow& window) {
  const ValueBinner binner(window, bins);
  const T* voxels = volume.voxels<T>().data();
  const std::size_t n = volume.voxel_count();
  std::vector<double> codes;  // counts per value code
  if constexpr (kCountsStoredValues<T>) {
    const std::size_t stored_values = std::size_t{1} << (8 * sizeof(T));
    const std::vector<double> per_stored =
        count_pieces<NoScratch>(n, stored_values, piece_voxels(stored_values),
                                [&](std::size_t i0, std::size_t i1, auto& local, auto&) {
          add_calc_hist({wrap(reinterpret_cast<const Bits<T>*>(voxels) + i0, i1 - i0)}, {static_cast<int>(stored_values)},
                        cv::Mat(), local);
        });
    const auto table = value_code_table<T>(volume, binner);
    codes.assign(binner.codes(), 0.0);
    for (std::size_t b = 0; b < stored_values; ++b) codes[table[b]] += per_stored[b];
  } else {
    const double scale = volume.scale(), offset = volume.offset();
    codes = count_pieces<CodeScratch<std::uint16_t>>(
        n, binner.codes(), piece_voxels(binner.codes()), [&](std::size_t i0, std::size_t i1, auto& local, auto& scratch) {
          std::uint16_t* code = scratch.codes.data();
          for (std::size_t i = i0; i < i1; ++i) code[i - i0] = binner.code(static_cast<double>(voxels[i]) * scale + offset);
          add_calc_hist({wrap(code, i1 - i0)}, {static_cast<int>(binner.codes())}, cv::Mat(), local);
        });
  }
  Histogram1D h;
  h.window = window;
  h.counts.assign(codes.begin(), codes.begin() + static_cast<std::ptrdiff_t>(bins));
  h.below = static_cast<std::size_t>(codes[binner.below()]);
  h.above = static_cast<std::size_t>(codes[binner.above()]);
  h.nonfinite = static_cast<std::size_t>(codes[binner.nonfinite()]);
  return h;
}

// Adds a count to the 2D histogram or to its excluded counts, by value code and gradient code.
struct Histogram2DSink {
  Histogram2D& h;
  const ValueBinner& binner;
  double outside = 0.0, nonfinite_value = 0.0, nonfinite_gradient = 0.0;

  void add(std::size_t value_code, std::size_t g_code, double count) {
    if (count == 0.0) return;
    if (value_code == binner.nonfinite()) nonfinite_value += count;
    else if (value_code >= h.value_bins) outside += count;
    else if (g_code >= h.gradient_bins) nonfinite_gradient += count;
    else h.counts[g_code * h.value_bins + value_code] += count;
  }
};

// 8-bit volumes with at most 256 gradient bins: calcHist counts (g code, stored value) pairs of
// two 8-bit images; voxels with a NaN g are masked out and tallied here.
template <class T>
void histogram_2d_stored_8bit(const Volume& volume, const MagnitudeSource& source, const GradientNormalizer& normalize,
                              const ValueBinner& binner, Histogram2DSink& sink) {
  const auto* bits = reinterpret_cast<const std::uint8_t*>(volume.voxels<T>().data());
  const std::size_t n = volume.voxel_count(), gbins = sink.h.gradient_bins;
  const auto table = value_code_table<T>(volume, binner);
  const std::size_t pairs = gbins * 256;
  // Tail slots of the local counts: the NaN-g voxels by their value code.
  const std::vector<double> counts =
      count_pieces<CodeScratch<std::uint8_t>>(n, pairs + binner.codes(), piece_voxels(pairs), [&](std::size_t i0, std::size_t i1,
                                                                                             auto& local, auto& scratch) {
        std::uint8_t* code = scratch.codes.data();
        const float* magnitudes = source.read(i0, i1 - i0, scratch.magnitudes(i1 - i0));  // voxel i at i - i0
        bool any_nan = false;
        for (std::size_t i = i0; i < i1; ++i) {
          const std::uint16_t c = gradient_code(normalize(magnitudes[i - i0]), gbins);
          any_nan |= c == gbins;
          code[i - i0] = static_cast<std::uint8_t>(c);
        }
        cv::Mat mask;
        if (any_nan) {
          mask.create(1, static_cast<int>(i1 - i0), CV_8U);
          for (std::size_t i = i0; i < i1; ++i) {
            const bool nan = std::isnan(magnitudes[i - i0]);
            mask.data[i - i0] = nan ? 0 : 255;
            if (nan) local[pairs + table[bits[i]]] += 1.0;
          }
        }
        add_calc_hist({wrap(code, i1 - i0), wrap(bits + i0, i1 - i0)}, {static_cast<int>(gbins), 256}, mask, local);
      });
  for (std::size_t gc = 0; gc < gbins; ++gc)
    for (std::size_t b = 0; b < 256; ++b) sink.add(table[b], gc, counts[gc * 256 + b]);
  for (std::size_t vc = 0; vc < binner.codes(); ++vc) sink.add(vc, gbins, counts[pairs + vc]);
}

// Any volume: calcHist counts (g code, value code) pairs of two 16-bit code images.
template <class T>
void histogram_2d_codes(const Volume& volume, const MagnitudeSource& source, const GradientNormalizer& normalize,
                        const ValueBinner& binner, Histogram2DSink& sink) {
  const T* voxels = volume.voxels<T>().data();
  const std::size_t n = volume.voxel_count(), gbins = sink.h.gradient_bins;
  std::vector<std::uint16_t> table;
  if constexpr (kCountsStoredValues<T>) table = value_code_table<T>(volume, binner);
  const double scale = volume.scale(), offset = volume.offset();
  const std::size_t gcodes = gbins + 1, vcodes = binner.codes();
  const std::vector<double> counts =
      count_pieces<PairScratch<std::uint16_t>>(n, gcodes * vcodes, piece_voxels(gcodes * vcodes),
                                               [&](std::size_t i0, std::size_t i1, auto& local, auto& scratch) {
        std::uint16_t* gcode = scratch.g.data();
        std::uint16_t* vcode = scratch.value.data();
        const float* magnitudes = source.read(i0, i1 - i0, scratch.magnitudes(i1 - i0));  // voxel i at i - i0
        for (std::size_t i = i0; i < i1; ++i) {
          gcode[i - i0] = gradient_code(normalize(magnitudes[i - i0]), gbins);
          if constexpr (kCountsStoredValues<T>)
            vcode[i - i0] = table[std::bit_cast<Bits<T>>(voxels[i])];
          else
            vcode[i - i0] = binner.code(static_cast<double>(voxels[i]) * scale + offset);
        }
        add_calc_hist({wrap(gcode, i1 - i0), wrap(vcode, i1 - i0)},
                      {static_cast<int>(gcodes), static_cast<int>(vcodes)}, cv::Mat(), local);
      });
  for (std::size_t gc = 0; gc < gcodes; ++gc)
    for (std::size_t vc = 0; vc < vcodes; ++vc) sink.add(vc, gc, counts[gc * vcodes + vc]);
}

double sum(const std::vector<double>& v) { return std::accumulate(v.begin(), v.end(), 0.0); }
double max_of(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::max_element(v.begin(), v.end()); }

std::vector<float> display_all(const std::vector<double>& counts, CountScale scale) {
  const double max_count = max_of(counts);
  std::vector<float> out(counts.size());
  for (std::size_t i = 0; i < counts.size(); ++i) out[i] = display_count(counts[i], max_count, scale);
  return out;
}

}  // namespace

float display_count(double count, double max_count, CountScale scale) {
  if (!(max_count > 0.0) || !(count > 0.0)) return 0.0f;
  const double shown = scale == CountScale::Linear ? count / max_count : std::log1p(count) / std::log1p(max_count);
  return static_cast<float>(std::min(shown, 1.0));
}

double Histogram1D::bin_lo(std::size_t i) const {
  return window.lo + (window.hi - window.lo) * static_cast<double>(i) / static_cast<double>(bins());
}
double Histogram1D::bin_hi(std::size_t i) const { return i + 1 == bins() ? window.hi : bin_lo(i + 1); }
double Histogram1D::max_count() const { return max_of(counts); }
double Histogram1D::binned() const { return sum(counts); }
std::size_t Histogram1D::total() const { return static_cast<std::size_t>(binned()) + below + above + nonfinite; }
std::vector<float> Histogram1D::display(CountScale scale) const { return display_all(counts, scale); }

double Histogram2D::max_count() const { return max_of(counts); }
double Histogram2D::binned() const { return sum(counts); }
std::size_t Histogram2D::total() const {
  return static_cast<std::size_t>(binned()) + outside_window + nonfinite_value + nonfinite_gradient;
}
std::vector<float> Histogram2D::display(CountScale scale) const { return display_all(counts, scale); }

Histogram1D compute_histogram_1d(const Volume& volume, std::size_t bins, const ValueWindow& window) {
  check_bins(bins, kMaxHistogram1DBins, "1D histogram bins");
  check_window(window);
  return visit_scalar(volume.type(), [&](auto tag) { return histogram_1d<decltype(tag)>(volume, bins, window); });
}

Histogram2D compute_histogram_2d(const Volume& volume, const MagnitudeSource& gradient_magnitudes, double g_max,
                                 std::size_t value_bins, std::size_t gradient_bins, const ValueWindow& window) {
  check_bins(value_bins, kMaxHistogram2DBins, "2D histogram value bins");
  check_bins(gradient_bins, kMaxHistogram2DBins, "2D histogram gradient bins");
  check_window(window);
  if (gradient_magnitudes.size() != volume.voxel_count())
    throw std::invalid_argument("2D histogram: " + std::to_string(gradient_magnitudes.size()) +
                                " gradient magnitudes for " + std::to_string(volume.voxel_count()) + " voxels");
  if (!(std::isfinite(g_max) && g_max >= 0.0))
    throw std::invalid_argument("g_max must be finite and >= 0, got " + std::to_string(g_max));
  Histogram2D h;
  h.window = window;
  h.gradient_max = g_max;
  h.value_bins = value_bins;
  h.gradient_bins = gradient_bins;
  h.counts.assign(value_bins * gradient_bins, 0.0);
  const ValueBinner binner(window, value_bins);
  const GradientNormalizer normalize(g_max);
  Histogram2DSink sink{h, binner};
  visit_scalar(volume.type(), [&](auto tag) {
    using T = decltype(tag);
    if constexpr (std::is_integral_v<T> && sizeof(T) == 1) {
      if (gradient_bins <= 256) return histogram_2d_stored_8bit<T>(volume, gradient_magnitudes, normalize, binner, sink);
    }
    histogram_2d_codes<T>(volume, gradient_magnitudes, normalize, binner, sink);
  });
  h.outside_window = static_cast<std::size_t>(sink.outside);
  h.nonfinite_value = static_cast<std::size_t>(sink.nonfinite_value);
  h.nonfinite_gradient = static_cast<std::size_t>(sink.nonfinite_gradient);
  return h;
}

}  // namespace tfwb
