// Approximate pre-integration with integral functions (seed eqs. 19.4-19.6), O(N^2).
//
// T(s) = int_0^s tau and K(s) = int_0^s tau c are tabulated once at the nodes (exactly: per bin
// int tau = psi / l0 and int tau c = tau (c0 int phi + c1 int (1 - phi)), see
// preintegration_bins.h), then every entry is
//   alpha = 1 - exp(-D (T(s_b) - T(s_f)) / (s_b - s_f))            (19.4, exact)
//   C     = alpha (K(s_b) - K(s_f)) / (T(s_b) - T(s_f))            (19.6, attenuation ignored)
// i.e. the tau-weighted mean colour of the segment times its opacity. The seed's literal 19.6,
// C = D (K(s_b) - K(s_f)) / (s_b - s_f), is the same to first order in the optical depth but
// exceeds alpha (and 1) for thick segments; scaling the mean colour by alpha keeps C <= alpha.
// The error against the exact slab is bounded by alpha^2 (max c - min c) over the segment (see
// docs/preintegration.md). Prefix sums are kept in long double so the differences of nearby
// nodes do not cancel; a one-bin segment uses the bin's own values (no difference at all).
#include <algorithm>
#include <cmath>
#include <vector>

#include "classify/parallel.h"
#include "classify/preintegration/detail/preintegration_methods.h"
#include "classify/preintegration/preintegration_bins.h"

namespace tfwb::preint {

void fill_approximate(PreintegrationTable& table, const TfTable1D& tf, const EntrySelection& sel) {
  if (sel.bin_lo > sel.bin_hi) return;
  const std::vector<BinSlab> bins = make_bin_slabs(tf, 0.0);  // moments only, never thick
  const std::size_t n = table.size;
  // Channel 0: tau; 1..3: tau c (R, G, B); 4..6: indirect tau. prefix[ch][i] = sum over bins < i.
  constexpr int kChannels = 7;
  std::vector<long double> prefix(kChannels * n, 0.0L);
  std::vector<double> bin_value(kChannels * (n - 1));
  for (std::size_t m = 0; m + 1 < n; ++m) {
    const BinSlab& b = bins[m];
    double* v = &bin_value[kChannels * m];
    v[0] = b.tau;
    for (int c = 0; c < 3; ++c) {
      // Per-bin mean colour weighted by tau: c0 int phi + c1 int (1 - phi) (fwd[0], bwd[0] are n = 1).
      v[1 + c] = b.c0[c] * b.bwd[0] + b.c1[c] * b.fwd[0];
      v[4 + c] = b.tau_indirect[c];
    }
    for (int ch = 0; ch < kChannels; ++ch) {
      const long double add = ch >= 1 && ch <= 3 ? static_cast<long double>(b.tau) * v[ch] : v[ch];
      prefix[ch * n + m + 1] = prefix[ch * n + m] + add;
    }
  }
  const auto diff = [&](int ch, std::size_t lo, std::size_t hi) {
    return static_cast<double>(prefix[ch * n + hi] - prefix[ch * n + lo]);
  };

  // The approximation is the same for both directions: one evaluation per unordered pair.
  const auto entry = [&](std::size_t lo, std::size_t hi) {
    const std::size_t k = hi - lo;
    const double length = table.length / static_cast<double>(k);
    double tau, color[3], indirect[3];
    if (k == 1) {
      const double* v = &bin_value[kChannels * lo];
      tau = v[0];
      for (int c = 0; c < 3; ++c) {
        color[c] = v[1 + c];
        indirect[c] = v[4 + c];
      }
    } else {
      tau = diff(0, lo, hi);
      for (int c = 0; c < 3; ++c) {
        color[c] = tau > 0.0 ? std::clamp(diff(1 + c, lo, hi) / tau, 0.0, 1.0) : 0.0;
        indirect[c] = diff(4 + c, lo, hi);
      }
    }
    const double alpha = opacity_from_depth(tau * length);
    for (int c = 0; c < 3; ++c) {
      color[c] *= alpha;
      indirect[c] = opacity_from_depth(indirect[c] * length);
    }
    store(table, lo, hi, color, alpha, tau * length, indirect);
    store(table, hi, lo, color, alpha, tau * length, indirect);
  };
  // Rows hi and n - 1 - hi together hold n - 1 pairs: equal work per index.
  const auto row = [&](std::size_t hi) {
    for (std::size_t lo = 0; lo < hi; ++lo)
      if (sel.segment(lo, hi)) entry(lo, hi);
  };
  parallel_for(0, n / 2, [&](std::size_t p_lo, std::size_t p_hi) {
    for (std::size_t p = p_lo; p < p_hi; ++p) {
      row(p);
      row(n - 1 - p);
    }
  });
  if (n % 2 == 1) row(n / 2);
}

}  // namespace tfwb::preint
