#pragma once
// Pre-integrated classification tables (seed ch. 19-20): for every pair of front/back scalars
// (s_f, s_b) on the TF's own nodes, the slab value of DESIGN.md's optical model for one slab
// length D. No GL here; the renderer uploads `rgba` as an RGBA32F/RGBA16F 2D texture.
//
// Public API (with classify/preintegration/preintegration_2d.h for 2D TFs; preintegration_bins.h and
// preintegration_methods.h are internal):
//   PreintegrationTable t = build_preintegration_table(tf, length_D, PreintegrationMethod::Exact);
//   t.rgba            N*N*4 floats: associated (premultiplied) R, G, B and opacity A.
//   t.indirect        N*N*3 floats: indirect (shadow) opacity per channel; t.indirect_rgba() for GL.
//   t.depth           N*N floats: the slab's optical depth D int tau, alpha = 1 - exp(-depth), also
//                     where alpha rounds to 1 in float (above 16.6), for rescaling to other lengths.
//   Layout: entry (i_front, i_back) at index i_front + N * i_back (FRONT INDEX FASTEST), i.e.
//   texture x = s_front, y = s_back. Nodes s_i = i / (N - 1), N = tf.size(): texel centres are
//   the nodes, so sample at ((s (N - 1) + 0.5) / N) with linear filtering.
//   update_preintegration_table(t, edited_tf, s_lo, s_hi)   after an edit confined to [s_lo, s_hi]
//                                                             ([0, 1]: a full rebuild in place).
//   changed_value_range(before, after)                        the [s_lo, s_hi] of an edit.
//   (classify/preintegration/preintegration_update.h compares the TFs itself and recomputes exactly the
//   entries an edit can change; PreintegrationCache keeps the last TF and table.)
//   preintegrate_segment_reference(tf, s_f, s_b, D)           one segment, adaptive quadrature.
//
// The continuous TF: every channel (alpha, colour, indirect) is linear between nodes, exactly
// as TfTable1D::lookup (evaluated here in double precision); the extinction is
// tau(s) = -ln(1 - min(alpha(s), 1 - 1e-6)) / l0, so tau itself is not linear inside a bin.
// Slab value for s(w) = (1 - w) s_f + w s_b, w in [0, 1]:
//   alpha = 1 - exp(-D int tau),  C = D int tau c exp(-D int_0^w tau) dw,
//   indirect_c = 1 - exp(-D int tau_indirect_c)  with tau_indirect_c from TfSample::indirect.
// s_f == s_b gives the single-value result alpha = 1 - exp(-tau D), C = c alpha (bitwise).
// Values are in [0, 1], never NaN or Inf, C <= alpha, alpha symmetric in (s_f, s_b).
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

#include "classify/tf/tf_table.h"

namespace tfwb {

enum class PreintegrationMethod {
  Exact,        // attenuation inside the segment included; O(N^2) (diagonal composites), default
  Approximate,  // seed eqs. 19.4-19.6: integral functions, no attenuation inside a segment
  Reference,    // adaptive Gauss-Kronrod on the nested integral, double precision; slow (O(N^3))
};

// One pre-integrated entry, in double precision.
struct PreintegratedSample {
  std::array<double, 3> color{0.0, 0.0, 0.0};     // associated (premultiplied) colour
  double alpha = 0.0;                             // slab opacity
  double depth = 0.0;                             // slab optical depth: alpha = 1 - exp(-depth)
  std::array<double, 3> indirect{0.0, 0.0, 0.0};  // slab opacity of the indirect channels
};

struct PreintegrationTable {
  std::size_t size = 0;  // N, the number of TF nodes
  double length = 0.0;   // slab length D, same unit as the TF's l0
  double l0 = 1.0;       // the TF's reference length
  PreintegrationMethod method = PreintegrationMethod::Exact;
  std::vector<float> rgba;      // 4 per entry: associated R, G, B, alpha; front index fastest
  std::vector<float> indirect;  // 3 per entry: indirect opacity R, G, B; same order
  std::vector<float> depth;     // 1 per entry: the slab's optical depth (at most 13.8 D / l0); same order

  std::size_t index(std::size_t i_front, std::size_t i_back) const { return i_front + size * i_back; }
  PreintegratedSample at(std::size_t i_front, std::size_t i_back) const;
  // RGBA interleaved, front index fastest: indirect R, G, B and the slab opacity as A.
  std::vector<float> indirect_rgba() const;
};

// Builds the N x N table of `tf` (N = tf.size(), 2..8192) for slab length `length` (>= 0, in the
// unit of tf.l0, at most 1e6 l0). Throws tfwb::Error for a malformed TF (a channel outside
// [0, 1] or not finite, fewer than 2 entries, l0 not positive) or a bad length.
PreintegrationTable build_preintegration_table(const TfTable1D& tf, double length,
                                               PreintegrationMethod method = PreintegrationMethod::Exact);

// Recomputes, with the table's method and length, exactly the entries whose segment overlaps
// [s_lo, s_hi] (seed 19.1), where `tf` is the edited TF: the caller guarantees that the
// continuous TF changed only inside [s_lo, s_hi] (use changed_value_range). The result equals a
// full rebuild bitwise for every method (Approximate sums each segment's bins along its row, the
// same sums whichever entries are recomputed).
void update_preintegration_table(PreintegrationTable& table, const TfTable1D& tf, double s_lo, double s_hi);

// The value range in which two TFs of the same size differ as continuous functions:
// [s_(first changed node - 1), s_(last changed node + 1)]; nullopt when they are identical.
// (Not named ValueRange: classify/volume.h has that name for a volume's min and max.)
struct ScalarInterval {
  double lo = 0.0, hi = 1.0;
};
std::optional<ScalarInterval> changed_value_range(const TfTable1D& before, const TfTable1D& after);

// The slab value of one segment by adaptive quadrature in double precision (the Reference
// method), for any s_front, s_back in [0, 1] (clamped) and length >= 0.
PreintegratedSample preintegrate_segment_reference(const TfTable1D& tf, double s_front, double s_back,
                                                   double length);

// The RGBA floats a Reference table of `tf` for `length` holds at entry (i_front, i_back),
// computed alone, bit for bit: the truth where a whole reference table (O(N^3)) is too slow to
// build. Throws tfwb::Error as build_preintegration_table does, or for an index >= tf.size().
std::array<float, 4> reference_table_entry(const TfTable1D& tf, std::size_t i_front, std::size_t i_back,
                                           double length);

}  // namespace tfwb
