#pragma once
// Pre-integration tables kept up to date across TF edits (seed 19.1): an edit recomputes only
// the entries it can change, with the code of a full build, so the table equals
// build_preintegration_table[_2d] of the edited TF bit for bit.
//
// What an edit can change: the TF is linear between nodes, so changing nodes first..last
// changes it on the bins first-1 .. last (bin m joins nodes m and m+1). Entry (i_f, i_b) with
// lo = min, hi = max integrates bins lo .. hi-1 only: it can change when lo <= last and
// hi >= first (its [lo, hi] meets the open node range (first-1, last+1)); a diagonal entry (i, i)
// when node i changed. Every other entry is left alone, not recomputed. The shading channel is
// not pre-integrated, so changing only it changes nothing.
//
//   PreintegrationCache cache;
//   const PreintegrationTable& t = cache.table(tf, length);   // the first call builds it
//   cache.table(edited_tf, length);                           // recomputes what the edit changed
//   cache.last_update()                                       // what that call did
#include <cstddef>
#include <optional>
#include <stop_token>

#include "classify/preintegration/detail/preintegration_slabs.h"
#include "classify/preintegration/preintegration_2d.h"
#include "classify/preintegration/preintegration_integrals.h"
#include "classify/preintegration/preintegration_table.h"
#include "classify/tf/tf_table.h"

namespace tfwb {

struct PreintegrationUpdate {
  bool rebuilt = false;            // built from scratch (first table; other size, l0, length, method or G)
  std::size_t tables_updated = 0;  // tables in which entries were recomputed (2D: gradient nodes)
  bool stopped = false;            // a stop was requested partway: the table matches neither TF
};

// `table` holds build_preintegration_table(before, table.length, table.method); afterwards it
// holds that of `after`. Only the entries the edit can change are recomputed; when `after`
// differs from `before` (or the table) in size or l0 the table is rebuilt. Throws tfwb::Error
// for a malformed `after`, leaving the table as it was.
// `slabs` (optional): the Exact method's slabs kept for this table (PreintegrationCache's), so
// that only the changed bins' slabs are evaluated; invalid ones are filled anew.
PreintegrationUpdate update_preintegration(PreintegrationTable& table, const TfTable1D& before, const TfTable1D& after,
                                           preint::ExactSlabCache* slabs = nullptr);

// The same for a table of build_preintegration_table_2d(before, length, G, method), per
// gradient node: a node whose slice TF (gradient_slice) did not change is left alone. `stop` is
// checked before each gradient node; once it is requested the update ends with `stopped` set.
// Throws tfwb::Error for a malformed `after`. After a stop or a throw the table may be partly
// updated (rebuild it).
PreintegrationUpdate update_preintegration(PreintegrationTable3D& table, const TfTable2D& before, const TfTable2D& after,
                                           std::stop_token stop = {});

// The last TF and its table; each call brings the table up to date with the TF it is given.
// Holds one table, 1D or 2D: asking for the other kind rebuilds.
class PreintegrationCache {
 public:
  const PreintegrationTable& table(const TfTable1D& tf, double length,
                                   PreintegrationMethod method = PreintegrationMethod::Exact);
  const PreintegrationTable3D& table(const TfTable2D& tf, double length, std::size_t gradient_bins,
                                     PreintegrationMethod method = PreintegrationMethod::Exact);
  // The same, stoppable between gradient nodes: nullptr once `stop` is requested, and the cache
  // then holds no table (the next call builds one).
  const PreintegrationTable3D* table(const TfTable2D& tf, double length, std::size_t gradient_bins, std::stop_token stop,
                                     PreintegrationMethod method = PreintegrationMethod::Exact);
  // A TF's integrals (preintegration_integrals.h), kept apart from the table: after an edit of a
  // 2D TF only the rows it changed are recomputed (tables_updated counts them); a 1D TF's one
  // row is always recomputed.
  const PreintegrationIntegrals& integrals(const TfTable2D& tf, bool indirect,
                                           std::size_t subdivision = kAutomaticIntegralSubdivision);
  const PreintegrationIntegrals& integrals(const TfTable1D& tf, bool indirect,
                                           std::size_t subdivision = kAutomaticIntegralSubdivision);
  // What the last call did.
  PreintegrationUpdate last_update() const { return last_; }

 private:
  std::optional<TfTable1D> tf_1d_;
  PreintegrationTable table_1d_;
  preint::ExactSlabCache slabs_;  // table_1d_'s bin slabs (Exact)
  std::optional<TfTable2D> tf_2d_;
  PreintegrationTable3D table_2d_;
  double length_ = 0.0;
  PreintegrationMethod method_ = PreintegrationMethod::Exact;
  std::optional<TfTable2D> integrals_tf_;  // the 2D TF integrals_ were made from
  PreintegrationIntegrals integrals_;
  PreintegrationUpdate last_;
};

}  // namespace tfwb
