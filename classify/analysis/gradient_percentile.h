#pragma once
// A percentile of the gradient magnitudes streamed from the volume, without keeping a magnitude
// per voxel: the same number GradientField::percentile gives, bit for bit, from two passes over
// for_each_gradient_magnitude_row. Pass 1 counts the finite magnitudes by the top 16 bits of
// their float bit pattern (monotonic in the value for floats >= 0); pass 2 counts, inside the
// one or two buckets that hold the order statistics the rule needs, the low 16 bits. A float is
// its 32 bits, so both statistics are then known exactly. Memory: a few 65536-entry count arrays
// per thread, whatever the volume's size (a magnitudes field is 4 bytes per voxel).
#include <functional>

#include "classify/volume.h"

namespace tfwb {

// GradientField::percentile(p) of the volume's gradient (its rule: type 7 between order
// statistics of the finite magnitudes, 0 when there is none). `progress` goes 0..1 over both
// passes. Throws std::invalid_argument unless 0 <= p <= 100.
double streamed_gradient_percentile(const Volume& volume, double p, const std::function<void(double)>& progress = {});

}  // namespace tfwb
