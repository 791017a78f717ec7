// MetaImage's TransformMatrix as index axes (classify/io/metaimage_orientation.h).
#include "classify/io/metaimage_orientation.h"

#include <cmath>

#include "classify/error.h"

namespace tfwb {

std::array<Vec3d, 3> metaimage_axes(const std::vector<double>& m, int ndims, const std::string& source,
                                    std::size_t line) {
  const std::size_t n = static_cast<std::size_t>(ndims);
  if (m.size() != n * n)
    throw Error(source, line_position(line),
                "TransformMatrix has " + std::to_string(m.size()) + " values but NDims " + std::to_string(n) +
                    " needs " + std::to_string(n * n) + " (one row per axis)");
  std::array<Vec3d, 3> axes{{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}};
  for (std::size_t i = 0; i < 3 && i < n; ++i) {
    Vec3d a{0.0, 0.0, 0.0};
    for (std::size_t c = 0; c < 3 && c < n; ++c) a[c] = m[i * n + c];
    const double length = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (!(length > 0.0))
      throw Error(source, line_position(line), "TransformMatrix row " + std::to_string(i) + " (index axis " +
                                                   std::to_string(i) + ") has no direction");
    for (double& c : a) c /= length;
    axes[i] = a;
  }
  const Vec3d &x = axes[0], &y = axes[1], &z = axes[2];
  const double det = x[0] * (y[1] * z[2] - y[2] * z[1]) - x[1] * (y[0] * z[2] - y[2] * z[0]) + x[2] * (y[0] * z[1] - y[1] * z[0]);
  if (!(std::abs(det) > 1e-6))
    throw Error(source, line_position(line), "TransformMatrix's axes are linearly dependent: they span no volume");
  return axes;
}

}  // namespace tfwb
