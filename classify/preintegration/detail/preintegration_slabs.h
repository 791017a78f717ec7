#pragma once
// Internal to pre-integration: the Exact method's composites of bin slabs, and the slabs it
// keeps between the build of a 1D table and the updates after it (PreintegrationCache holds
// one ExactSlabCache per 1D table). Diagonal k of the table composes bin slabs at length D / k;
// an edit changes only its bins' slabs, so with every bin's slab at every diagonal's length kept,
// an update evaluates the changed bins' slabs alone. Not part of the renderer's API.
#include <cstddef>
#include <vector>

namespace tfwb::preint {

// A composite of consecutive bin slabs, kept for both traversal directions.
struct SlabComposite {
  double transmittance;  // product of the slabs' transmittances (either order)
  double forward[3];     // associated colour seen from the low-s end
  double backward[3];    // associated colour seen from the high-s end
  double alpha[4];       // direct opacity (apart from 1 - transmittance, for accuracy); indirect R, G, B depths
  double depth;          // direct optical depth, summed (-ln transmittance without a log per window)
};

// The slabs of every bin at every diagonal's length for one table (its bin count and D) and
// the TF the table was last filled from. Kept only up to kMaxBytes (tables of up to 590
// nodes); a larger table evaluates its slabs on every update.
struct ExactSlabCache {
  static constexpr std::size_t kMaxBytes = std::size_t{32} << 20;
  static bool fits(std::size_t bins) { return bins * bins * sizeof(SlabComposite) <= kMaxBytes; }

  bool valid = false;      // slabs hold the TF of the table's last fill
  std::size_t bins = 0;    // N - 1
  double length = 0.0;     // the table's D
  std::vector<SlabComposite> slabs;  // diagonal k (1 .. bins), bin m at (k - 1) bins + m

  SlabComposite* diagonal(std::size_t k) { return &slabs[(k - 1) * bins]; }
};

}  // namespace tfwb::preint
