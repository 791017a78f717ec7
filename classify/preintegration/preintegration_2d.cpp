#include "classify/preintegration/preintegration_2d.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "classify/error.h"

namespace tfwb {
namespace {

void check_2d(const TfTable2D& tf) {
  if (tf.value_bins < 2 || tf.gradient_bins < 2 || tf.entries.size() != tf.value_bins * tf.gradient_bins)
    throw Error("2D transfer function", "",
                "has " + std::to_string(tf.entries.size()) + " entries for " + std::to_string(tf.value_bins) + " x " +
                    std::to_string(tf.gradient_bins) + " bins; pre-integration needs at least 2 x 2 and a full table");
}

void interleave(const PreintegrationTable3D& t, bool indirect, std::vector<float>& out) {
  const std::size_t per_slice = 4 * t.size * t.size;
  out.resize(per_slice * t.slices.size());  // every element is overwritten below
  for (std::size_t j = 0; j < t.slices.size(); ++j) {
    const auto at = out.begin() + static_cast<std::ptrdiff_t>(per_slice * j);
    if (indirect) {
      const std::vector<float> slice = t.slices[j].indirect_rgba();
      std::copy(slice.begin(), slice.end(), at);
    } else {
      std::copy(t.slices[j].rgba.begin(), t.slices[j].rgba.end(), at);  // no copy of the slice first
    }
  }
}

}  // namespace

void PreintegrationTable3D::rgba(std::vector<float>& out) const { interleave(*this, false, out); }
void PreintegrationTable3D::depth(std::vector<float>& out) const {
  const std::size_t per_slice = size * size;
  out.resize(per_slice * slices.size());  // every element is overwritten below
  for (std::size_t j = 0; j < slices.size(); ++j)
    std::copy(slices[j].depth.begin(), slices[j].depth.end(), out.begin() + static_cast<std::ptrdiff_t>(per_slice * j));
}
void PreintegrationTable3D::indirect_rgba(std::vector<float>& out) const { interleave(*this, true, out); }
std::vector<float> PreintegrationTable3D::rgba() const {
  std::vector<float> out;
  rgba(out);
  return out;
}
std::vector<float> PreintegrationTable3D::indirect_rgba() const {
  std::vector<float> out;
  indirect_rgba(out);
  return out;
}

TfTable1D gradient_slice(const TfTable2D& tf, double g) {
  check_2d(tf);
  const double x = (std::isnan(g) ? 0.0 : std::clamp(g, 0.0, 1.0)) * static_cast<double>(tf.gradient_bins - 1);
  const double row = std::round(x);
  TfTable1D slice;
  slice.l0 = tf.l0;
  slice.entries.resize(tf.value_bins);
  if (std::abs(x - row) < 1e-9) {  // on a row: the row itself, bit for bit
    for (std::size_t i = 0; i < tf.value_bins; ++i) slice.entries[i] = tf.at(i, static_cast<std::size_t>(row));
    return slice;
  }
  const std::size_t j = std::min(static_cast<std::size_t>(x), tf.gradient_bins - 2);
  const float t = static_cast<float>(x - static_cast<double>(j));
  for (std::size_t i = 0; i < tf.value_bins; ++i) slice.entries[i] = mix(tf.at(i, j), tf.at(i, j + 1), t);
  return slice;
}

PreintegrationTable3D build_preintegration_table_2d(const TfTable2D& tf, double length, std::size_t gradient_bins,
                                                    PreintegrationMethod method) {
  return *build_preintegration_table_2d(tf, length, gradient_bins, std::stop_token{}, method);  // never stops
}

std::optional<PreintegrationTable3D> build_preintegration_table_2d(const TfTable2D& tf, double length,
                                                                   std::size_t gradient_bins, std::stop_token stop,
                                                                   PreintegrationMethod method) {
  check_2d(tf);
  if (gradient_bins < 2)
    throw Error("pre-integration", "gradient bins",
                "is " + std::to_string(gradient_bins) + "; a 3D table needs at least 2 gradient nodes");
  PreintegrationTable3D table;
  table.size = tf.value_bins;
  table.slices.reserve(gradient_bins);
  for (std::size_t j = 0; j < gradient_bins; ++j) {
    if (stop.stop_requested()) return std::nullopt;
    const double g = static_cast<double>(j) / static_cast<double>(gradient_bins - 1);
    table.slices.push_back(build_preintegration_table(gradient_slice(tf, g), length, method));
  }
  return table;
}

}  // namespace tfwb
