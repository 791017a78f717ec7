#pragma once
// MetaImage's TransformMatrix as a volume's index axes: NDims x NDims numbers, row i the world
// direction of index axis i (ITK's MetaImageIO reads it so; its world space is LPS).
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "classify/volume.h"

namespace tfwb {

// The unit axes (a 2-D image's z is (0, 0, 1)). Throws Error(source, "line N") when the count is
// not ndims^2, an axis of the first three is zero, or the axes are (nearly) linearly dependent.
std::array<Vec3d, 3> metaimage_axes(const std::vector<double>& matrix, int ndims, const std::string& source,
                                    std::size_t line);

}  // namespace tfwb
