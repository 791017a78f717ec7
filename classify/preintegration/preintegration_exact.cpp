// Exact pre-integration in O(N^2) (seed eqs. 19.1 and 19.3, attenuation inside the segment kept).
//
// The segment from node i to node i + k (k > 0) runs linearly through bins i .. i+k-1, spending
// length L = D / k in each, so entry (i, i+k) is the front-to-back composite of the k bin slabs
// at length L, and entry (i+k, i) the composite of the same bins traversed backward (Lum, Wilson
// and Ma 2004 compose along diagonals). On diagonal k every entry is a window of k consecutive
// slabs. The windows are composed without subtraction or division, so nothing cancels or
// overflows: the bins are cut into blocks of k; each block gets its suffix composites (bin m to
// the block's end) and prefix composites (block start to bin m), and window [i, i+k) is
// suffix(i) over prefix(i+k-1) (just suffix(i) when i starts a block). That is per diagonal
// N-1 slab evaluations, <= 2 (N-1) compositions for the blocks and one per window and
// direction: O(N^2) in total, about 3 N^2 compositions and N^2 slab evaluations for the table.
// The over operator is associative, so the blocking changes only rounding (<= 1e-15), and it is
// the same blocking in a local update, which therefore reproduces a full build bitwise. Given
// the slabs kept from the last fill (ExactSlabCache), an update evaluates only the changed bins'
// slabs; opacities are composed as A_low + T_low A_high, so windows need no exp of their own,
// and the indirect channels' optical depths are summed, one exp per window for both directions.
#include <algorithm>
#include <cmath>
#include <vector>

#include "classify/parallel.h"
#include "classify/preintegration/detail/preintegration_methods.h"
#include "classify/preintegration/detail/preintegration_slabs.h"
#include "classify/preintegration/preintegration_bins.h"

namespace tfwb::preint {
namespace {

SlabComposite bin_piece(const BinSlab& bin, double length) {
  const SlabWeights w = slab_weights(bin, length);
  SlabComposite p;
  p.transmittance = w.transmittance;
  for (int c = 0; c < 3; ++c) {
    // Forward: front node c0 weighs A - R_f, back node c1 weighs R_f (and the mirror image).
    p.forward[c] = bin.c0[c] * w.alpha + (bin.c1[c] - bin.c0[c]) * w.r_forward;
    p.backward[c] = bin.c1[c] * w.alpha + (bin.c0[c] - bin.c1[c]) * w.r_backward;
    p.alpha[1 + c] = bin.tau_indirect[c] * length;  // the indirect channels' optical depth
  }
  p.alpha[0] = w.alpha;
  p.depth = bin.tau * length;
  return p;
}

// `low` covers lower bins than `high`. Forward the low piece is in front, backward the high one:
// C = C_front + T_front C_back (premultiplied front-to-back over). The indirect channels carry
// optical depths, which add (their opacity is formed once per window, write_window); without
// kIndirect they are left zero (the TF has none).
template <bool kIndirect>
SlabComposite join(const SlabComposite& low, const SlabComposite& high) {
  SlabComposite r;
  r.transmittance = low.transmittance * high.transmittance;
  r.depth = low.depth + high.depth;
  for (int c = 0; c < 3; ++c) {
    r.forward[c] = low.forward[c] + low.transmittance * high.forward[c];
    r.backward[c] = high.backward[c] + high.transmittance * low.backward[c];
  }
  // Opacities compose as 1 - T_low T_high = A_low + T_low A_high: a sum of non-negative terms,
  // so a thin window's opacity keeps its relative precision (no 1 - T cancellation).
  r.alpha[0] = low.alpha[0] + low.transmittance * high.alpha[0];
  for (int c = 1; c < 4; ++c) r.alpha[c] = kIndirect ? low.alpha[c] + high.alpha[c] : 0.0;
  return r;
}

struct Scratch {
  std::vector<SlabComposite> slab, suffix, prefix;
  explicit Scratch(std::size_t bins) : slab(bins), suffix(bins), prefix(bins) {}
};

// Without indirect channels: both entries' colour, opacity and depth.
void write_window(PreintegrationTable& table, std::size_t i, std::size_t k, const SlabComposite& w) {
  // The depth, kept where the opacity rounds to 1.
  store_direct(table, i, i + k, w.forward, w.alpha[0], w.depth);
  store_direct(table, i + k, i, w.backward, w.alpha[0], w.depth);
}

// With them: the values the two entries share (opacity, depth, indirect opacities) converted
// once, as store() converts them, `deepest` being max_depth(table).
void write_window(PreintegrationTable& table, double deepest, std::size_t i, std::size_t k, const SlabComposite& w) {
  const std::size_t forward = table.index(i, i + k), backward = table.index(i + k, i);
  const double alpha = std::clamp(w.alpha[0], 0.0, 1.0);
  float* f = &table.rgba[4 * forward];
  float* b = &table.rgba[4 * backward];
  for (int c = 0; c < 3; ++c) {
    f[c] = static_cast<float>(std::clamp(w.forward[c], 0.0, alpha));
    b[c] = static_cast<float>(std::clamp(w.backward[c], 0.0, alpha));
  }
  f[3] = b[3] = static_cast<float>(alpha);
  table.depth[forward] = table.depth[backward] = stored_depth(deepest, w.depth);
  // One exp per channel for both directions (the inline one: the window's depth is a sum
  // already); grey attenuation (equal depths) needs one.
  float indirect[3];
  double opacity = 0.0;
  for (int c = 0; c < 3; ++c) {
    if (c == 0 || w.alpha[1 + c] != w.alpha[c]) opacity = std::clamp(opacity_from_depth_fast(w.alpha[1 + c]), 0.0, 1.0);
    indirect[c] = static_cast<float>(opacity);
  }
  std::copy(indirect, indirect + 3, &table.indirect[3 * forward]);
  std::copy(indirect, indirect + 3, &table.indirect[3 * backward]);
}

template <bool kIndirect>
void write_window(PreintegrationTable& table, [[maybe_unused]] double deepest, std::size_t i, std::size_t k,
                  const SlabComposite& w) {
  if constexpr (kIndirect)
    write_window(table, deepest, i, k, w);
  else
    write_window(table, i, k, w);
}

// Windows i in [w_lo, w_hi] of diagonal k, from the bin slabs at its length (`slab`, by bin).
// A window starting inside a block is the block's suffix over the next block's prefix, so the
// first block's prefixes and its suffixes below w_lo are never read.
template <bool kIndirect>
void diagonal(const SlabComposite* slab, std::size_t k, std::size_t w_lo, std::size_t w_hi, Scratch& s,
              PreintegrationTable& table) {
  const std::size_t first = w_lo / k * k, end = w_hi + k;  // bins [first, end)
  for (std::size_t start = first; start < end; start += k) {
    const std::size_t stop = std::min(start + k, end);
    if (start != first) {
      s.prefix[start] = slab[start];
      for (std::size_t m = start + 1; m < stop; ++m) s.prefix[m] = join<kIndirect>(s.prefix[m - 1], slab[m]);
    }
    if (start > w_hi) continue;  // no window starts here: only its prefixes are needed
    s.suffix[stop - 1] = slab[stop - 1];
    for (std::size_t m = stop - 1, low = std::max(start, w_lo); m-- > low;) s.suffix[m] = join<kIndirect>(slab[m], s.suffix[m + 1]);
  }
  const double deepest = kIndirect ? max_depth(table) : 0.0;
  // `offset` is i mod k, counted rather than divided.
  for (std::size_t i = w_lo, offset = w_lo - first; i <= w_hi; ++i) {
    if (offset == 0)
      write_window<kIndirect>(table, deepest, i, k, s.suffix[i]);
    else
      write_window<kIndirect>(table, deepest, i, k, join<kIndirect>(s.suffix[i], s.prefix[i + k - 1]));
    if (++offset == k) offset = 0;
  }
}

}  // namespace

void fill_exact(PreintegrationTable& table, const TfTable1D& tf, const EntrySelection& sel, ExactSlabCache* cache) {
  if (sel.bin_lo > sel.bin_hi) return;
  const std::size_t nb = table.size - 1;
  if (cache && !ExactSlabCache::fits(nb)) cache = nullptr;
  // The cache holds the slabs of the TF before this edit: those of the bins outside the
  // selection are this TF's too. Otherwise it is filled anew, every bin at every length.
  const bool reuse = cache && cache->valid && cache->bins == nb && cache->length == table.length;
  const std::vector<BinSlab> bins = reuse ? make_bin_slabs(tf, table.length, sel.bin_lo, sel.bin_hi) : make_bin_slabs(tf, table.length);
  if (cache) {
    cache->valid = false;  // until this fill is complete
    if (!reuse) {
      cache->bins = nb;
      cache->length = table.length;
      cache->slabs.resize(nb * nb);
    }
  }
  const auto run = [&](std::size_t k, Scratch& s) {
    // Windows [i, i+k) that contain a selected bin; they read bins [first, end).
    const std::size_t w_lo = sel.bin_lo + 1 > k ? sel.bin_lo + 1 - k : 0;
    const std::size_t w_hi = std::min(nb - k, sel.bin_hi);
    const double length = table.length / static_cast<double>(k);  // k = 1: exactly D
    SlabComposite* slab = cache ? cache->diagonal(k) : s.slab.data();
    std::size_t lo = w_lo / k * k, hi = w_hi + k;
    if (reuse) {
      lo = sel.bin_lo;
      hi = sel.bin_hi + 1;
    } else if (cache) {
      lo = 0;
      hi = nb;
    }
    if (w_lo > w_hi && !cache) return;
    for (std::size_t m = lo; m < hi; ++m) slab[m] = bin_piece(bins[m], length);
    if (w_lo > w_hi) return;
    if (sel.indirect)
      diagonal<true>(slab, k, w_lo, w_hi, s, table);
    else
      diagonal<false>(slab, k, w_lo, w_hi, s, table);
  };
  // Diagonals k and N - k together hold N entries: equal work per index.
  parallel_for(0, (nb + 1) / 2, [&](std::size_t lo, std::size_t hi) {
    Scratch s(nb);
    for (std::size_t p = lo; p < hi; ++p) {
      run(p + 1, s);
      if (nb - p != p + 1) run(nb - p, s);
    }
  });
  if (cache) cache->valid = true;
}

}  // namespace tfwb::preint
