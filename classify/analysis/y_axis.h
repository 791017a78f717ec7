#pragma once
// The second axis of a multivariate 2D transfer function (Kniss et al. 2002): instead of the
// gradient magnitude g, the TF's y coordinate is a second volume's value at the same voxel. The
// y volume lies on the primary's grid (same dims; spacing and origin equal within
// kYAxisGridTolerance of the smallest spacing, index axes' direction cosines within
// kYAxisGridTolerance); its data values map onto y in [0, 1] through a range [lo, hi], by
// default its own min..max, as |grad f| maps onto g through [0, g_max]; values outside the
// range are clamped onto the axis' ends (as g above g_max is), non-finite values give NaN.
#include <cstddef>
#include <string>

#include "classify/analysis/histogram.h"
#include "classify/large_array.h"
#include "classify/volume.h"

namespace tfwb {

// Spacing and origin may differ by this much, relative to the primary's spacing.
inline constexpr double kYAxisGridTolerance = 1e-3;

// Throws Error naming `y_file` when `y` is not on `primary`'s grid: the message names both
// dims (or both spacings, both origins, both directions of an index axis).
void check_y_volume_grid(const Volume& primary, const Volume& y, const std::string& y_file);

// The default range of y: the y volume's min..max over its finite values.
ValueWindow default_y_range(const Volume& y);

// y per voxel: range.normalize(value), NaN where the value is not finite.
LargeArray<float> normalized_y(const Volume& y, const ValueWindow& range);

// The joint histogram of (value of `volume`, value of `y`): value bins as compute_histogram_2d's,
// y bins as the value bins' rule (classify/analysis/value_binner.h) over `y_range`, y outside it
// counted in the first or last bin; voxels whose y is not finite count as nonfinite_gradient.
// The result's y_range is set and its gradient_max is 0. Throws std::invalid_argument as
// compute_histogram_2d does, or for a y volume of another voxel count or a non-finite range.
Histogram2D compute_joint_histogram(const Volume& volume, const Volume& y, const ValueWindow& y_range,
                                    std::size_t value_bins, std::size_t y_bins, const ValueWindow& window);

}  // namespace tfwb
