// Approximate pre-integration with integral functions (seed eqs. 19.4-19.6), O(N^2).
//
// Per bin, int tau = psi / l0 and int tau c = tau (c0 int phi + c1 int (1 - phi)) in closed form
// (int (1 - phi) dw is the bin's normalized first moment of psi', preintegration_bins.h); over a
// segment they sum to T(s_b) - T(s_f) and K(s_b) - K(s_f), and every entry is
//   alpha = 1 - exp(-D (T(s_b) - T(s_f)) / (s_b - s_f))            (19.4, exact)
//   C     = alpha (K(s_b) - K(s_f)) / (T(s_b) - T(s_f))            (19.6, attenuation ignored)
// i.e. the tau-weighted mean colour of the segment times its opacity. The seed's literal 19.6,
// C = D (K(s_b) - K(s_f)) / (s_b - s_f), is the same to first order in the optical depth but
// exceeds alpha (and 1) for thick segments; scaling the mean colour by alpha keeps C <= alpha.
// The error against the exact slab is bounded by alpha^2 (max c - min c) over the segment (see
// docs/preintegration.md). The integrals of a segment are summed bin by bin along its row (no
// difference of prefix sums, which would cancel for nearby nodes); a one-bin segment uses the
// bin's own values.
#include <algorithm>
#include <cmath>
#include <vector>

#include "classify/parallel.h"
#include "classify/preintegration/detail/preintegration_methods.h"
#include "classify/preintegration/preintegration_bins.h"

namespace tfwb::preint {

namespace {

// What one bin adds to a segment: tau; tau times its tau-weighted mean colour (R, G, B); the
// indirect channels' tau (R, G, B). And the bin's mean colour itself, for one-bin segments.
constexpr int kChannels = 7;
struct BinSums {
  double add[kChannels];
  double color[3];
};

// The entries of the segments from node lo to every node above it that cross a selected bin,
// from running sums over the bins lo .. hi-1 (non-negative terms added in order: nothing cancels,
// and a local update forms exactly the sums of a full build).
void fill_row(PreintegrationTable& table, const std::vector<BinSums>& bins, const std::vector<double>& lengths,
              const EntrySelection& sel, std::size_t lo) {
  const std::size_t n = table.size;
  if (lo > sel.bin_hi) return;
  const double deepest = max_depth(table);
  double sum[kChannels] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  for (std::size_t hi = lo + 1; hi < n; ++hi) {
    const BinSums& b = bins[hi - 1];
    for (int ch = 0; ch < kChannels; ++ch) sum[ch] += b.add[ch];
    if (hi - 1 < sel.bin_lo) continue;
    const std::size_t k = hi - lo;
    const double length = lengths[k];
    // A one-bin segment uses the bin's own values: the single value's arithmetic for a constant bin.
    const double tau = k == 1 ? b.add[0] : sum[0];
    const double inverse_tau = tau > 0.0 ? 1.0 / tau : 0.0;
    // A one-bin segment takes the single value's own exp (a constant bin gives it bit for bit).
    const double alpha = k == 1 ? opacity_from_depth(tau * length) : opacity_from_depth_fast(tau * length);
    // alpha is in [0, 1] and the mean colour in [0, 1], so C in [0, alpha]: no clamping to store.
    float rgba[4];
    for (int c = 0; c < 3; ++c) {
      const double mean = std::clamp(k == 1 ? b.color[c] : sum[1 + c] * inverse_tau, 0.0, 1.0);
      rgba[c] = static_cast<float>(mean * alpha);
    }
    rgba[3] = static_cast<float>(alpha);
    std::copy(rgba, rgba + 4, &table.rgba[4 * table.index(lo, hi)]);
    std::copy(rgba, rgba + 4, &table.rgba[4 * table.index(hi, lo)]);
    table.depth[table.index(lo, hi)] = table.depth[table.index(hi, lo)] = stored_depth(deepest, tau * length);
    if (!sel.indirect) continue;
    float ind[3];
    double indirect = 0.0;
    for (int c = 0; c < 3; ++c) {
      // Grey indirect attenuation (equal channels, as the default TF's) costs one exp.
      if (c == 0 || sum[4 + c] != sum[3 + c]) {
        const double depth = sum[4 + c] * length;
        indirect = k == 1 ? opacity_from_depth(depth) : opacity_from_depth_fast(depth);
      }
      ind[c] = static_cast<float>(indirect);
    }
    std::copy(ind, ind + 3, &table.indirect[3 * table.index(lo, hi)]);
    std::copy(ind, ind + 3, &table.indirect[3 * table.index(hi, lo)]);
  }
}

}  // namespace

void fill_approximate(PreintegrationTable& table, const TfTable1D& tf, const EntrySelection& sel) {
  if (sel.bin_lo > sel.bin_hi) return;
  const std::size_t n = table.size;
  std::vector<BinSums> bins(n - 1);
  for (std::size_t m = 0; m + 1 < n; ++m) {
    const TfSample &a = tf.entries[m], &b = tf.entries[m + 1];
    const OpacityRamp ramp(a.alpha, b.alpha);
    const double psi = ramp.total();
    // The back node's colour weighs int (1 - phi) dw = (int w psi' dw) / psi, the bin's
    // normalized first moment (1/2 where alpha is constant); the front node's the rest.
    double back = 0.5;
    if (!ramp.constant() && psi > 0.0) back = std::clamp(depth_moments(ramp, 0.0, 1.0).first / psi, 0.0, 1.0);
    BinSums& v = bins[m];
    v.add[0] = psi / tf.l0;
    for (int c = 0; c < 3; ++c) {
      v.color[c] = a.color[c] * (1.0 - back) + b.color[c] * back;
      v.add[1 + c] = v.add[0] * v.color[c];
      v.add[4 + c] = OpacityRamp(a.indirect[c], b.indirect[c]).total() / tf.l0;
    }
  }
  std::vector<double> lengths(n);
  for (std::size_t k = 1; k < n; ++k) lengths[k] = table.length / static_cast<double>(k);
  // The approximation is the same for both directions: one evaluation per unordered pair. Rows
  // lo and n - 2 - lo together hold n pairs: equal work per index.
  const std::size_t rows = n - 1;
  parallel_for(0, (rows + 1) / 2, [&](std::size_t p_lo, std::size_t p_hi) {
    for (std::size_t p = p_lo; p < p_hi; ++p) {
      fill_row(table, bins, lengths, sel, p);
      if (rows - 1 - p != p) fill_row(table, bins, lengths, sel, rows - 1 - p);
    }
  });
}

}  // namespace tfwb::preint
