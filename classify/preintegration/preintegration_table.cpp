#include "classify/preintegration/preintegration_table.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "classify/error.h"
#include "classify/preintegration/detail/preintegration_methods.h"
#include "classify/tf/optical_model.h"

namespace tfwb {
namespace {

constexpr std::size_t kMaxTableSize = 8192;
constexpr double kMaxLengthOverL0 = 1e6;

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void check_unit(double v, std::size_t entry, const char* channel) {
  if (!(v >= 0.0 && v <= 1.0))  // also rejects NaN
    throw Error("transfer function", "entry " + std::to_string(entry),
                std::string(channel) + " is " + number(v) + "; it must lie in [0, 1]");
}

void check_length(double length, double l0) {
  if (!(std::isfinite(length) && length >= 0.0 && length <= kMaxLengthOverL0 * l0))
    throw Error("pre-integration", "slab length",
                "is " + number(length) + "; it must be finite, >= 0 and at most 1e6 times l0 (" + number(l0) + ")");
}

}  // namespace

PreintegratedSample PreintegrationTable::at(std::size_t i_front, std::size_t i_back) const {
  const std::size_t k = index(i_front, i_back);
  PreintegratedSample s;
  for (int c = 0; c < 3; ++c) {
    s.color[c] = rgba[4 * k + c];
    s.indirect[c] = indirect[3 * k + c];
  }
  s.alpha = rgba[4 * k + 3];
  s.depth = depth[k];
  return s;
}

std::vector<float> PreintegrationTable::indirect_rgba() const {
  std::vector<float> out(rgba.size());
  for (std::size_t k = 0; k < size * size; ++k) {
    for (int c = 0; c < 3; ++c) out[4 * k + c] = indirect[3 * k + c];
    out[4 * k + 3] = rgba[4 * k + 3];
  }
  return out;
}

PreintegrationTable build_preintegration_table(const TfTable1D& tf, double length, PreintegrationMethod method) {
  preint::check_tf(tf);
  check_length(length, tf.l0);
  PreintegrationTable table;
  table.size = tf.size();
  table.length = length;
  table.l0 = tf.l0;
  table.method = method;
  table.rgba.assign(4 * table.size * table.size, 0.0f);
  table.indirect.assign(3 * table.size * table.size, 0.0f);
  table.depth.assign(table.size * table.size, 0.0f);
  preint::EntrySelection all = preint::EntrySelection::all(table.size);
  all.indirect = preint::has_indirect(tf);  // the entries start at zero
  preint::fill(table, tf, all);
  return table;
}

void update_preintegration_table(PreintegrationTable& table, const TfTable1D& tf, double s_lo, double s_hi) {
  preint::check_tf(tf);
  if (tf.size() != table.size || tf.l0 != table.l0 || table.rgba.size() != 4 * table.size * table.size ||
      table.indirect.size() != 3 * table.size * table.size || table.depth.size() != table.size * table.size)
    throw Error("pre-integration", "update",
                "the table was built for a different TF size or l0 (or is empty); rebuild it instead");
  if (!(s_lo <= s_hi)) throw Error("pre-integration", "update", "value range [" + number(s_lo) + ", " + number(s_hi) + "] is empty");
  const std::size_t n = table.size;
  const double scale = static_cast<double>(n - 1);
  // Conservative: a bin or node touching the range is recomputed (recomputing an unchanged
  // entry reproduces it bitwise, so erring on the wide side costs time, never accuracy).
  const double u_lo = std::clamp(s_lo, 0.0, 1.0) * scale, u_hi = std::clamp(s_hi, 0.0, 1.0) * scale;
  // Bins [m, m+1] and nodes that touch [u_lo, u_hi]; the 1e-9 absorbs the rounding of s (N-1).
  const auto floor_index = [](double u) { return static_cast<std::size_t>(std::max(0.0, std::floor(u))); };
  const auto ceil_index = [](double u) { return static_cast<std::size_t>(std::max(0.0, std::ceil(u))); };
  preint::EntrySelection sel;
  sel.node_lo = ceil_index(u_lo - 1e-9);
  sel.node_hi = std::min(n - 1, floor_index(u_hi + 1e-9));
  sel.bin_lo = ceil_index(u_lo - 1.0 - 1e-9);
  sel.bin_hi = std::min(n - 2, floor_index(u_hi + 1e-9));
  preint::fill(table, tf, sel);
}

std::optional<ScalarInterval> changed_value_range(const TfTable1D& before, const TfTable1D& after) {
  if (before.size() != after.size() || before.size() < 2 || before.l0 != after.l0) return ScalarInterval{0.0, 1.0};
  const auto nodes = preint::changed_nodes(before, after);
  if (!nodes) return std::nullopt;
  const double scale = static_cast<double>(before.size() - 1);
  return ScalarInterval{static_cast<double>(nodes->first == 0 ? 0 : nodes->first - 1) / scale,
                        static_cast<double>(std::min(before.size() - 1, nodes->last + 1)) / scale};
}

PreintegratedSample preintegrate_segment_reference(const TfTable1D& tf, double s_front, double s_back,
                                                   double length) {
  preint::check_tf(tf);
  check_length(length, tf.l0);
  const double scale = static_cast<double>(tf.size() - 1);
  const auto u = [&](double s) { return (std::isnan(s) ? 0.0 : std::clamp(s, 0.0, 1.0)) * scale; };
  return preint::reference_segment(tf, u(s_front), u(s_back), length);
}

std::array<float, 4> reference_table_entry(const TfTable1D& tf, std::size_t i_front, std::size_t i_back,
                                           double length) {
  preint::check_tf(tf);
  check_length(length, tf.l0);
  if (i_front >= tf.size() || i_back >= tf.size())
    throw Error("pre-integration", "entry (" + std::to_string(i_front) + ", " + std::to_string(i_back) + ")",
                "lies outside the table of " + std::to_string(tf.size()) + " x " + std::to_string(tf.size()));
  // As fill_diagonal and fill_reference compute and store it.
  const PreintegratedSample v =
      i_front == i_back ? preint::single_value(tf.entries[i_front], tf.l0, length)
                        : preint::reference_segment(tf, static_cast<double>(i_front), static_cast<double>(i_back), length);
  std::array<float, 4> rgba{};
  preint::store_rgba(rgba.data(), v.color.data(), v.alpha);
  return rgba;
}

namespace preint {

void check_tf(const TfTable1D& tf) {
  if (tf.size() < 2)
    throw Error("transfer function", "", "has " + std::to_string(tf.size()) +
                                              " entries; pre-integration needs at least 2");
  if (tf.size() > kMaxTableSize)
    throw Error("transfer function", "", "has " + std::to_string(tf.size()) + " entries; pre-integration tables are limited to " +
                                              std::to_string(kMaxTableSize) + " (the table has N^2 entries)");
  if (!(std::isfinite(tf.l0) && tf.l0 > 0.0))
    throw Error("transfer function", "l0", "reference length is " + number(tf.l0) + "; it must be positive and finite");
  for (std::size_t i = 0; i < tf.size(); ++i) {
    const TfSample& e = tf.entries[i];
    check_unit(e.alpha, i, "alpha");
    for (int c = 0; c < 3; ++c) {
      check_unit(e.color[c], i, "colour");
      check_unit(e.indirect[c], i, "indirect attenuation");
    }
  }
}

PreintegratedSample single_value(const TfSample& sample, double l0, double length) {
  PreintegratedSample v;
  v.alpha = corrected_alpha(sample.alpha, l0, length);
  v.depth = extinction_from_alpha(sample.alpha, l0) * length;
  for (int c = 0; c < 3; ++c) {
    v.color[c] = sample.color[c] * v.alpha;
    v.indirect[c] = corrected_alpha(sample.indirect[c], l0, length);
  }
  return v;
}

bool has_indirect(const TfTable1D& tf) {
  return std::any_of(tf.entries.begin(), tf.entries.end(), [](const TfSample& e) {
    return e.indirect[0] != 0.f || e.indirect[1] != 0.f || e.indirect[2] != 0.f;
  });
}

std::optional<NodeRange> changed_nodes(const TfTable1D& before, const TfTable1D& after) {
  const auto same = [](const TfSample& a, const TfSample& b) {
    return a.color == b.color && a.alpha == b.alpha && a.indirect == b.indirect;
  };
  const std::size_t n = std::min(before.size(), after.size());
  std::size_t first = n, last = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (same(before.entries[i], after.entries[i])) continue;
    first = std::min(first, i);
    last = i;
  }
  if (first == n) return std::nullopt;
  return NodeRange{first, last};
}

void fill_diagonal(PreintegrationTable& table, const TfTable1D& tf, const EntrySelection& sel) {
  for (std::size_t i = sel.node_lo; i <= sel.node_hi && i < table.size; ++i)
    store(table, i, i, single_value(tf.entries[i], tf.l0, table.length));
}

void fill(PreintegrationTable& table, const TfTable1D& tf, const EntrySelection& sel, ExactSlabCache* slabs) {
  fill_diagonal(table, tf, sel);
  switch (table.method) {
    case PreintegrationMethod::Exact: fill_exact(table, tf, sel, slabs); break;
    case PreintegrationMethod::Approximate: fill_approximate(table, tf, sel); break;
    case PreintegrationMethod::Reference: fill_reference(table, tf, sel); break;
  }
}

}  // namespace preint
}  // namespace tfwb
