#pragma once
// A 1D TF's colour and opacity for samples of ONE length D, the opacity already corrected
// (alpha_D = 1 - (1 - alpha)^(D / l0), optical_model.h), on a grid fine enough that reading it
// stays within a tolerance of the optical model, which interpolates alpha and colour between
// the TF's nodes and corrects the opacity. A renderer whose slabs all have length D
// (orthographic interior slabs) then needs no log and exp per sample. Two ways to read it:
//
// Linear (interpolating between the two entries around s). Correction is not linear in alpha,
// so interpolating corrected node opacities is not correcting the interpolated opacity. On one
// bin alpha(w) is linear in w, and linear interpolation of f(alpha(w)) over a sub-bin of R errs
// by at most
//   (d alpha / R)^2 / 8 * max |f''|,   f''(a) = -r (r - 1) (1 - a)^(r - 2),  r = D / l0,
// where d alpha is the bin's opacity step and |f''| is monotone in a, so largest at one end of
// the bin. The colours interpolate exactly. Toward the clamp 1 - 1e-6 |f''| grows as
// (1 - a)^(r - 2), so an opacity ramp into it with r < 2 needs a very fine grid.
//
// Nearest (the entry nearest s: one texel fetch instead of two, on llvmpipe 17 % of a post
// frame). A sample lies within half a sub-bin of its entry, an opacity interval of
// d alpha / 2R. f(a) = 1 - (1 - a)^r is monotone with a monotone slope, so it changes most over
// an interval of given width at the bin's steeper end (its larger opacity for r < 1, its smaller
// for r > 1), and R keeps that change within the tolerance. The colour, exact at the entries,
// errs by at most its step / 2R per channel, which a sample carries premultiplied by at most the
// bin's larger corrected opacity: R keeps that product within the tolerance too. The error is
// first order in the grid (for the same tolerance about ten times the entries of Linear), and
// an opacity ramp into the clamp with r < 1, where f's slope grows as (1 - a)^(r - 1), needs a
// very fine grid.
//
// Either way R is the same for every bin, the smallest that keeps every bin within the
// tolerance; constant opacities and colours need R = 1.
#include <cstddef>
#include <optional>
#include <vector>

#include "classify/tf/tf_table.h"

namespace tfwb {

enum class TableRead { Linear, Nearest };

struct CorrectedTfTable {
  std::size_t subdivisions = 1;  // R: table entries per TF bin
  double length = 0.0;           // D, in the TF's l0 units (mm)
  TableRead read = TableRead::Linear;
  // (R (N - 1) + 1) entries at s_j = j / (R (N - 1)): the TF's colour (non-associated) and
  // alpha_D, 4 floats each. Entry j R is TF node j. Nearest reads entry round(s (size - 1)).
  std::vector<float> rgba;

  std::size_t size() const { return rgba.size() / 4; }
};

// The table for `tf` (at least 2 entries) and samples of `length` (> 0), read as `read` says,
// within `max_error` (> 0) of the model's opacity at every s, its colour exact (Linear) or
// within max_error / (the bin's largest alpha_D) of the model's (Nearest: the premultiplied
// sample within 2 max_error for colours in [0, 1]); nullopt when that needs more than
// `max_entries` entries. Throws std::invalid_argument for arguments outside those ranges.
std::optional<CorrectedTfTable> corrected_tf_table(const TfTable1D& tf, double length, double max_error,
                                                   std::size_t max_entries, TableRead read = TableRead::Linear);

// The renderer's table for interior slabs of `length` (its choice, here so that it can be
// measured without GL): read at the entry nearest s where one of at most 16384 entries (the
// smallest largest 1D texture GL 4.5 allows) keeps every sample within
// 1e-3 min(1, (D / l0)^3) of the model. The tolerance falls as the midpoint rule's error per
// sample does, so the table's share of a ray's error shrinks as D^2 like the rule's and refining
// the rate still converges. Otherwise interpolated within 1e-5, in at most 4096 entries (16 per
// bin of a 256-entry TF); nullopt when neither fits (the renderer then corrects per fragment).
// At the rates where tfwb meets VTK's error the nearest read moved the RMSE of the engine,
// phantom and Marschner-Lobb scenes against their references by 0.0003-0.005 % (docs/speed.md).
std::optional<CorrectedTfTable> slab_corrected_tf_table(const TfTable1D& tf, double length);

}  // namespace tfwb
