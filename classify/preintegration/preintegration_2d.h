#pragma once
// Pre-integration of 2D (value x gradient-magnitude) TFs: one pre-integrated table per
// gradient node g_j = j / (G - 1), built from the 1D TF slice at g_j.
//
// The approximation: the gradient magnitude is taken as constant over a slab, equal to the
// renderer's g = (g_front + g_back) / 2, so the slab integrates the slice TF(s, g) along s only.
// Between gradient nodes the renderer interpolates the pre-integrated tables linearly (texture
// filtering along r), which is not the pre-integral of the interpolated TF; with G equal to the
// TF's gradient_bins the slices are exactly the TF's rows.
//
// GL layout of rgba(): RGBA interleaved, index 4 * (i_front + N * (i_back + N * j)), front index
// fastest, then back, then gradient node: a 3D texture (x = s_front, y = s_back, z = g).
#include <cstddef>
#include <optional>
#include <stop_token>
#include <vector>

#include "classify/preintegration/preintegration_table.h"
#include "classify/tf/tf_table.h"

namespace tfwb {

struct PreintegrationTable3D {
  std::size_t size = 0;                     // N = the TF's value_bins
  std::vector<PreintegrationTable> slices;  // G tables, slice j at g_j = j / (G - 1)

  std::size_t gradient_bins() const { return slices.size(); }
  std::vector<float> rgba() const;           // associated RGB + alpha, layout above
  std::vector<float> indirect_rgba() const;  // indirect RGB + alpha, layout above
  // The same into `out`, reusing its memory: for a 256^2 x 128 table 128 MiB, which copied into
  // pages already mapped costs a fraction of a fresh allocation's page faults.
  void rgba(std::vector<float>& out) const;
  void indirect_rgba(std::vector<float>& out) const;
  // The slabs' optical depths (PreintegrationTable::depth), one per entry in rgba()'s order.
  void depth(std::vector<float>& out) const;
};

// The 1D TF at gradient magnitude g in [0, 1]: the value columns of `tf`, linear in g between
// rows (a row itself when g is on a row). Throws tfwb::Error when tf's sizes are inconsistent.
TfTable1D gradient_slice(const TfTable2D& tf, double g);

// G = gradient_bins >= 2 tables of tf's slices, each as build_preintegration_table would.
PreintegrationTable3D build_preintegration_table_2d(const TfTable2D& tf, double length, std::size_t gradient_bins,
                                                    PreintegrationMethod method = PreintegrationMethod::Exact);
// The same, checked against `stop` before each gradient node: nullopt once a stop is requested
// (a build on a worker thread whose TF went stale ends early); otherwise the identical table.
std::optional<PreintegrationTable3D> build_preintegration_table_2d(const TfTable2D& tf, double length,
                                                                   std::size_t gradient_bins, std::stop_token stop,
                                                                   PreintegrationMethod method = PreintegrationMethod::Exact);

}  // namespace tfwb
