#include "classify/preintegration/preintegration_update.h"

#include <algorithm>
#include <string>

#include "classify/error.h"
#include "classify/preintegration/detail/preintegration_methods.h"

namespace tfwb {

PreintegrationUpdate update_preintegration(PreintegrationTable& table, const TfTable1D& before, const TfTable1D& after,
                                           preint::ExactSlabCache* slabs) {
  preint::check_tf(after);
  const std::size_t n = after.size();
  if (before.size() != n || before.l0 != after.l0 || table.size != n || table.l0 != after.l0 ||
      table.rgba.size() != 4 * n * n || table.indirect.size() != 3 * n * n) {
    if (slabs) slabs->valid = false;
    table = build_preintegration_table(after, table.length, table.method);
    return {.rebuilt = true, .tables_updated = 1};
  }
  const std::optional<preint::NodeRange> nodes = preint::changed_nodes(before, after);
  if (!nodes) return {};
  // Bins first-1 .. last changed (the TF is linear between nodes), and the changed nodes' own
  // single-value entries (see the header).
  preint::EntrySelection sel;
  sel.node_lo = nodes->first;
  sel.node_hi = nodes->last;
  sel.bin_lo = nodes->first == 0 ? 0 : nodes->first - 1;
  sel.bin_hi = std::min(nodes->last, n - 2);
  // The table holds `before`'s entries: zero indirect opacities where `before` has none.
  sel.indirect = preint::has_indirect(before) || preint::has_indirect(after);
  preint::fill(table, after, sel, slabs);
  return {.rebuilt = false, .tables_updated = 1};
}

PreintegrationUpdate update_preintegration(PreintegrationTable3D& table, const TfTable2D& before, const TfTable2D& after,
                                           std::stop_token stop) {
  const std::size_t g = table.gradient_bins();
  if (g < 2)
    throw Error("pre-integration", "update",
                "the 2D TF's table has " + std::to_string(g) + " gradient nodes; build it with build_preintegration_table_2d first");
  const PreintegrationTable& front = table.slices.front();
  if (before.value_bins != after.value_bins || before.gradient_bins != after.gradient_bins ||
      before.entries.size() != after.entries.size() || before.l0 != after.l0 || table.size != after.value_bins ||
      front.l0 != after.l0) {
    std::optional<PreintegrationTable3D> rebuilt = build_preintegration_table_2d(after, front.length, g, stop, front.method);
    if (!rebuilt) return {.rebuilt = true, .stopped = true};
    table = std::move(*rebuilt);
    return {.rebuilt = true, .tables_updated = g};
  }
  PreintegrationUpdate update;
  for (std::size_t j = 0; j < g; ++j) {
    if (stop.stop_requested()) {
      update.stopped = true;
      return update;
    }
    const double g_j = static_cast<double>(j) / static_cast<double>(g - 1);
    if (update_preintegration(table.slices[j], gradient_slice(before, g_j), gradient_slice(after, g_j)).tables_updated > 0)
      ++update.tables_updated;
  }
  return update;
}

const PreintegrationTable& PreintegrationCache::table(const TfTable1D& tf, double length, PreintegrationMethod method) {
  try {
    if (!tf_1d_ || length != length_ || method != method_) {
      tf_2d_.reset();
      table_2d_ = {};
      slabs_.valid = false;  // the first update fills it
      table_1d_ = build_preintegration_table(tf, length, method);
      last_ = {.rebuilt = true, .tables_updated = 1};
    } else {
      last_ = update_preintegration(table_1d_, *tf_1d_, tf, &slabs_);
    }
  } catch (...) {
    tf_1d_.reset();  // the table may not match any TF now: the next call rebuilds
    throw;
  }
  // Unchanged pre-integrated channels: the TF held stands for this one (no copy needed).
  if (last_.rebuilt || last_.tables_updated > 0) tf_1d_ = tf;
  length_ = length;
  method_ = method;
  return table_1d_;
}

const PreintegrationTable3D& PreintegrationCache::table(const TfTable2D& tf, double length, std::size_t gradient_bins,
                                                        PreintegrationMethod method) {
  return *table(tf, length, gradient_bins, std::stop_token{}, method);  // never stops
}

const PreintegrationTable3D* PreintegrationCache::table(const TfTable2D& tf, double length, std::size_t gradient_bins,
                                                        std::stop_token stop, PreintegrationMethod method) {
  try {
    if (!tf_2d_ || length != length_ || method != method_ || gradient_bins != table_2d_.gradient_bins()) {
      tf_1d_.reset();
      table_1d_ = {};
      slabs_ = {};
      tf_2d_.reset();
      std::optional<PreintegrationTable3D> built = build_preintegration_table_2d(tf, length, gradient_bins, stop, method);
      if (!built) {
        table_2d_ = {};
        last_ = {.rebuilt = true, .stopped = true};
        return nullptr;
      }
      table_2d_ = std::move(*built);
      last_ = {.rebuilt = true, .tables_updated = gradient_bins};
    } else {
      last_ = update_preintegration(table_2d_, *tf_2d_, tf, stop);
      if (last_.stopped) {
        tf_2d_.reset();  // partly updated: the next call rebuilds
        table_2d_ = {};
        return nullptr;
      }
    }
  } catch (...) {
    tf_2d_.reset();
    throw;
  }
  if (last_.rebuilt || last_.tables_updated > 0) tf_2d_ = tf;
  length_ = length;
  method_ = method;
  return &table_2d_;
}

const PreintegrationIntegrals& PreintegrationCache::integrals(const TfTable2D& tf, bool indirect,
                                                              std::size_t subdivision) {
  if (!integrals_tf_ || integrals_.subdivision != (subdivision == kAutomaticIntegralSubdivision
                                                       ? integral_subdivision(tf.value_bins)
                                                       : subdivision) ||
      integrals_tf_->value_bins != tf.value_bins ||
      integrals_tf_->gradient_bins != tf.gradient_bins || integrals_tf_->l0 != tf.l0 ||
      integrals_.indirect.empty() == indirect) {
    integrals_tf_.reset();
    integrals_ = build_preintegration_integrals(tf, indirect, subdivision);
    last_ = {.rebuilt = true, .tables_updated = tf.gradient_bins};
  } else {
    try {
      const std::size_t rows = update_preintegration_integrals(integrals_, *integrals_tf_, tf, indirect);
      last_ = {.rebuilt = false, .tables_updated = rows};
      if (rows == 0) return integrals_;
    } catch (...) {
      integrals_tf_.reset();  // the integrals may be partly updated: the next call rebuilds
      throw;
    }
  }
  integrals_tf_ = tf;
  return integrals_;
}

const PreintegrationIntegrals& PreintegrationCache::integrals(const TfTable1D& tf, bool indirect,
                                                              std::size_t subdivision) {
  integrals_tf_.reset();
  integrals_ = build_preintegration_integrals(tf, indirect, subdivision);
  last_ = {.rebuilt = true, .tables_updated = 1};
  return integrals_;
}

}  // namespace tfwb
