#pragma once
// A 1D TF's colour and opacity for samples of ONE length D, the opacity already corrected
// (alpha_D = 1 - (1 - alpha)^(D / l0), optical_model.h), on a grid fine enough that reading it
// with linear interpolation stays within a tolerance of the optical model, which interpolates
// alpha between the TF's nodes and corrects the result. A renderer whose slabs all have length
// D (orthographic interior slabs) then needs no log and exp per sample.
//
// Why a finer grid: correction is not linear in alpha, so interpolating corrected node
// opacities is not correcting the interpolated opacity. On one bin alpha(w) is linear in w, and
// linear interpolation of f(alpha(w)) over a sub-bin of R errs by at most
//   (d alpha / R)^2 / 8 * max |f''|,   f''(a) = -r (r - 1) (1 - a)^(r - 2),  r = D / l0,
// where d alpha is the bin's opacity step and |f''| is monotone in a, so largest at one end of
// the bin. The table takes the smallest R (the same for every bin) that keeps every bin within
// the tolerance. r = 1 and constant opacities need no subdivision; toward the clamp 1 - 1e-6
// |f''| grows as (1 - a)^(r - 2), so an opacity ramp into it with r < 2 needs a very fine grid,
// as a rule more entries than a renderer takes (it then corrects per sample instead).
#include <cstddef>
#include <optional>
#include <vector>

#include "classify/tf_table.h"

namespace tfwb {

struct CorrectedTfTable {
  std::size_t subdivisions = 1;  // R: table entries per TF bin
  double length = 0.0;           // D, in the TF's l0 units (mm)
  // (R (N - 1) + 1) entries at s_j = j / (R (N - 1)): the TF's colour (non-associated) and
  // alpha_D, 4 floats each. Entry j R is TF node j.
  std::vector<float> rgba;

  std::size_t size() const { return rgba.size() / 4; }
};

// The table for `tf` (at least 2 entries) and samples of `length` (> 0), within
// `max_alpha_error` (> 0) of the model at every s, or nullopt when that needs more than
// `max_entries` entries. Throws std::invalid_argument for arguments outside those ranges.
std::optional<CorrectedTfTable> corrected_tf_table(const TfTable1D& tf, double length, double max_alpha_error,
                                                   std::size_t max_entries);

}  // namespace tfwb
