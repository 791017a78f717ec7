#pragma once
// The 1D histogram's value bins as one rule (histogram.h): a data value's code is its bin
// 0..N-1, or one of three codes past them for values below the window, above it, and non-finite
// values. The histograms and the contour spectrum bin through it, so that they agree voxel for
// voxel.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "classify/volume.h"

namespace tfwb {

class ValueBinner {
 public:
  ValueBinner(const ValueWindow& window, std::size_t bins)
      : lo_(window.lo), hi_(window.hi), bins_(bins), n_(static_cast<double>(bins)),
        width_(window.hi > window.lo ? window.hi - window.lo : 1.0) {}

  // bin = floor((v - lo) N / (hi - lo)), dividing last: exact whenever (v - lo) N is (the
  // quotient of two moderate integers is never within a rounding step below an integer).
  std::uint16_t code(double v) const {
    if (!std::isfinite(v)) return nonfinite();
    if (v < lo_) return below();
    if (v > hi_) return above();
    return static_cast<std::uint16_t>(std::min(static_cast<std::size_t>((v - lo_) * n_ / width_), bins_ - 1));
  }
  std::uint16_t below() const { return static_cast<std::uint16_t>(bins_); }
  std::uint16_t above() const { return static_cast<std::uint16_t>(bins_ + 1); }
  std::uint16_t nonfinite() const { return static_cast<std::uint16_t>(bins_ + 2); }
  std::size_t codes() const { return bins_ + 3; }

 private:
  double lo_, hi_;
  std::size_t bins_;
  double n_, width_;  // a degenerate window gets width 1: its one value lands in bin 0
};

}  // namespace tfwb
