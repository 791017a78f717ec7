#pragma once
// Orientation test helpers: axis sets that exercise every branch of the quaternion conversion
// (rotations near 0 and 180 degrees, left-handed sets), and comparisons in LPS whatever space a
// reader reports.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "classify/volume.h"

namespace tfwb::test {

using AxisSet = std::array<Vec3d, 3>;

struct NamedAxes {
  std::string name;
  AxisSet axes;  // in LPS
};

inline std::vector<NamedAxes> oriented_axis_sets() {
  const double c = std::cos(0.5235987755982988), s = std::sin(0.5235987755982988);  // 30 degrees
  const double c2 = std::cos(0.3490658503988659), s2 = std::sin(0.3490658503988659);  // 20 degrees
  return {
      {"identity", {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}},
      {"rotated 30 degrees about z", {{{c, s, 0}, {-s, c, 0}, {0, 0, 1}}}},
      {"rotated about z, z flipped (left-handed)", {{{c, s, 0}, {-s, c, 0}, {0, 0, -1}}}},
      // Rx(20) * Rz(30): every component non-zero.
      {"rotated about z and x", {{{c, c2 * s, s2 * s}, {-s, c2 * c, s2 * c}, {0, -s2, c2}}}},
      {"y flipped (left-handed)", {{{1, 0, 0}, {0, -1, 0}, {0, 0, 1}}}},
      {"x and y swapped (left-handed)", {{{0, 1, 0}, {1, 0, 0}, {0, 0, 1}}}},
      {"RAS-like: x and y reversed", {{{-1, 0, 0}, {0, -1, 0}, {0, 0, 1}}}},
      {"axial to coronal", {{{1, 0, 0}, {0, 0, -1}, {0, 1, 0}}}},
  };
}

// A vector of `space` ("LPS", "RAS" or "" taken as LPS) as LPS.
inline Vec3d lps_of(const Vec3d& v, const std::string& space) {
  return space == "RAS" ? Vec3d{-v[0], -v[1], v[2]} : v;
}

inline void expect_near(const Vec3d& a, const Vec3d& b, double tolerance, const std::string& what) {
  for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(a[c], b[c], tolerance) << what << " component " << c;
}

// The volume's origin and axes, converted to LPS, are `origin` and `axes` within `tolerance`.
inline void expect_lps_frame(const Volume& v, const Vec3d& origin, const AxisSet& axes, double tolerance,
                             const std::string& what) {
  const std::string& space = v.metadata().space;
  expect_near(lps_of(v.origin_mm(), space), origin, tolerance * (1.0 + std::fabs(origin[0]) + std::fabs(origin[1]) +
                                                                 std::fabs(origin[2])),
              what + ": origin");
  for (std::size_t i = 0; i < 3; ++i)
    expect_near(lps_of(v.metadata().axes[i], space), axes[i], tolerance, what + ": axis " + std::to_string(i));
}

}  // namespace tfwb::test
