#pragma once
// Pre-integration from integral functions, evaluated per slab where the slab is drawn (the
// renderer's fragment shader; integral_slab below is its C++ mirror). Instead of an N x N table
// per gradient node, one row per gradient node holds the integrals of the TF along s,
//   T(s) = int_0^s psi'(s') ds',  K(s) = int_0^s psi'(s') c(s') ds',  psi' = -ln(1 - min(alpha, 1 - 1e-6))
// (psi' is the extinction times l0; alpha and c linear between the TF's nodes, DESIGN.md), and
// a slab whose scalar runs from s_f to s_b over a length D at gradient magnitude g is
//   alpha = 1 - exp(-(D / l0) (T(s_b) - T(s_f)) / (s_b - s_f))        (seed 19.4, exact)
//   C     = alpha (K(s_b) - K(s_f)) / (T(s_b) - T(s_f))               (19.6, attenuation inside ignored)
// as the Approximate table method computes its entries (docs/preintegration.md), but for any
// (s_f, s_b) and any slab length, from size x G values instead of size^2 x G. A TF edit then
// costs a few rows of integrals instead of seconds of table (a 256 x 128 TF: 0.5 MiB instead of
// 128 MiB), which is what a 2D TF's pre-integration needs to follow a drag.
//
// Where s_b - s_f is shorter than one node spacing h the quotient would cancel, so the interval
// is widened to h about its midpoint (kept inside [0, 1]): the slab then takes the TF's mean
// over that window, which is the TF itself wherever the TF is linear across the window. Rows
// are sampled `subdivision` times finer than the TF's nodes (h = 1 / ((N - 1) subdivision));
// by default as finely as a 256-entry TF subdivided twice (h <= 1 / 510), below which the
// window's smoothing measured nothing against the tables (docs/preintegration.md).
// Between nodes T and K are linear (the renderer's texture filtering), which is exact for the
// bins' mean extinction; g is constant over the slab (the mean of its ends) and linear between
// rows, as with the table per gradient node (preintegration_2d.h).
//
// GL layout: a 2D texture, x = the s node i / (size - 1), y = the row j / (G - 1) (one row for
// a 1D TF); rgba[4 (i + size j)] = (T, K_r, K_g, K_b), indirect[4 (i + size j)] = (T_indirect
// R, G, B, 0) of the TF's indirect attenuation (empty unless asked for).
#include <cstddef>
#include <vector>

#include "classify/preintegration/preintegration_table.h"
#include "classify/tf/tf_table.h"

namespace tfwb {

// The default subdivision for a TF of `nodes` nodes along s: ceil(510 / (nodes - 1)), 1 to 64.
std::size_t integral_subdivision(std::size_t nodes);
inline constexpr std::size_t kAutomaticIntegralSubdivision = 0;

// Whether a 1D TF is too sharp for a table per slab length: some node's extinction times l0,
// psi' = -ln(1 - min(alpha, 1 - 1e-6)), differs from its neighbour's by more than ln 10 (the
// opacity per l0 goes from 0 to 0.9 within one bin: a one-node spike, a hard step). The table's
// bilinear lookup between nodes blurs such a TF by an error that grows with the sampling rate (a
// one-node spike of opacity 0.999 on the nucleon: 5.9e-3, 1.1e-2, 2.9e-2 RMSE at 2, 4 and 8
// samples per voxel); its finely subdivided integrals follow it (docs/preintegration.md "Sharp 1D TFs").
bool is_sharp_for_a_table(const TfTable1D& tf);

// The subdivision of a sharp 1D TF's integrals: as fine as a row of kMaxSharpIntegralNodes
// texels allows (the texture width every OpenGL 4 device has), 64 at most.
inline constexpr std::size_t kMaxSharpIntegralNodes = 16384;
std::size_t sharp_integral_subdivision(std::size_t nodes);

struct PreintegrationIntegrals {
  std::size_t size = 0;           // nodes along s: (tf nodes - 1) * subdivision + 1
  std::size_t rows = 0;           // gradient nodes: 1 for a 1D TF, the 2D TF's gradient_bins
  std::size_t subdivision = kAutomaticIntegralSubdivision;  // fine bins per TF bin (once built)
  double l0 = 1.0;                // the TF's reference length
  std::vector<float> rgba;        // (T, K_r, K_g, K_b), layout above
  std::vector<float> indirect;    // (T_indirect R, G, B, 0), or empty
  // What each fine bin adds (its depth, depth times colour R, G, B, and the indirect depths when
  // kept), rows x (size - 1) bins: an edit recomputes only the bins it reaches and sums again.
  std::vector<double> contributions;

  double node_spacing() const { return 1.0 / static_cast<double>(size - 1); }
};

// Throws tfwb::Error for a TF pre-integration cannot take (fewer than 2 nodes along either
// axis, values outside [0, 1], l0 not positive, subdivision above 64).
// subdivision kAutomaticIntegralSubdivision: integral_subdivision(the TF's nodes along s), for a
// 1D TF that is_sharp_for_a_table sharp_integral_subdivision instead.
PreintegrationIntegrals build_preintegration_integrals(const TfTable1D& tf, bool indirect,
                                                       std::size_t subdivision = kAutomaticIntegralSubdivision);
PreintegrationIntegrals build_preintegration_integrals(const TfTable2D& tf, bool indirect,
                                                       std::size_t subdivision = kAutomaticIntegralSubdivision);

// `integrals` holds build_preintegration_integrals(before, ...); afterwards it holds that of
// `after` bit for bit, recomputing only the bins an edit reaches in the rows it reaches (all of
// them when the sizes, l0 or the indirect channels differ). Returns the number of rows
// recomputed. After a throw (a malformed `after`) the integrals may be partly updated.
std::size_t update_preintegration_integrals(PreintegrationIntegrals& integrals, const TfTable2D& before,
                                            const TfTable2D& after, bool indirect);

// The slab from s_front to s_back of `length` at gradient magnitude g (ignored with one row),
// from the integrals alone as the renderer evaluates them (float texture values, linear between
// nodes and rows).
PreintegratedSample integral_slab(const PreintegrationIntegrals& integrals, double s_front, double s_back, double g,
                                  double length);

// The slab as the renderer draws it, with the TF the integrals were built from at hand: a slab
// whose s spans less than one node spacing takes the TF at its mean s (the midpoint rule, whose
// error is second order in the span), a wider one integral_slab. Linear between their nodes, the
// integrals give a narrow slab the TF's mean over a whole node spacing: on a sharp 2D TF (the
// nucleon's boundaries, 8 samples per voxel) that held preint at 8.5e-4 RMSE from the reference
// whatever the rate (docs/preintegration.md "Integral functions").
PreintegratedSample preintegrated_slab(const PreintegrationIntegrals& integrals, const TfTable2D& tf, double s_front,
                                       double s_back, double g, double length);
PreintegratedSample preintegrated_slab(const PreintegrationIntegrals& integrals, const TfTable1D& tf, double s_front,
                                       double s_back, double length);

}  // namespace tfwb
