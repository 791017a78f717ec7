// NIfTI-1's quaternion (qform) to and from the direction cosines of a volume's axes, and the
// LPS / RAS conversion of the world frame.
#include "classify/io/nifti_orientation.h"

#include <cmath>

namespace tfwb {

Vec3d nifti_ras_of(const Vec3d& v, std::string_view space) {
  if (space == "RAS") return v;
  return {0.0 - v[0], 0.0 - v[1], v[2]};  // 0 - v: a zero stays +0
}

NiftiQuaternion nifti_quaternion_of(const Axes& axes) {
  // r[row][column]: the columns are the axes, each normalised.
  double r[3][3];
  for (int col = 0; col < 3; ++col) {
    const Vec3d& a = axes[static_cast<std::size_t>(col)];
    double length = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    if (!(length > 0.0)) length = 1.0;
    for (int row = 0; row < 3; ++row) r[row][col] = a[static_cast<std::size_t>(row)] / length;
  }
  NiftiQuaternion q;
  const double det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) -
                     r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) +
                     r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
  if (det < 0.0) {  // left-handed: flip the third axis into a rotation, and say so in qfac
    q.qfac = -1.0;
    for (int row = 0; row < 3; ++row) r[row][2] = -r[row][2];
  }
  // nifti_mat44_to_quatern: the largest of the four candidates keeps the division stable.
  double a = r[0][0] + r[1][1] + r[2][2] + 1.0, b = 0.0, c = 0.0, d = 0.0;
  if (a > 0.5) {
    a = 0.5 * std::sqrt(a);
    b = 0.25 * (r[2][1] - r[1][2]) / a;
    c = 0.25 * (r[0][2] - r[2][0]) / a;
    d = 0.25 * (r[1][0] - r[0][1]) / a;
  } else {
    const double xd = 1.0 + r[0][0] - (r[1][1] + r[2][2]);
    const double yd = 1.0 + r[1][1] - (r[0][0] + r[2][2]);
    const double zd = 1.0 + r[2][2] - (r[0][0] + r[1][1]);
    if (xd > 1.0) {
      b = 0.5 * std::sqrt(xd);
      c = 0.25 * (r[0][1] + r[1][0]) / b;
      d = 0.25 * (r[0][2] + r[2][0]) / b;
      a = 0.25 * (r[2][1] - r[1][2]) / b;
    } else if (yd > 1.0) {
      c = 0.5 * std::sqrt(yd);
      b = 0.25 * (r[0][1] + r[1][0]) / c;
      d = 0.25 * (r[1][2] + r[2][1]) / c;
      a = 0.25 * (r[0][2] - r[2][0]) / c;
    } else {
      d = 0.5 * std::sqrt(zd);
      b = 0.25 * (r[0][2] + r[2][0]) / d;
      c = 0.25 * (r[1][2] + r[2][1]) / d;
      a = 0.25 * (r[1][0] - r[0][1]) / d;
    }
    if (a < 0.0) b = -b, c = -c, d = -d;  // the stored quaternion has a >= 0
  }
  q.b = b, q.c = c, q.d = d;
  return q;
}

std::array<float, 3> nifti_stored_quaternion(const NiftiQuaternion& q) {
  std::array<float, 3> f{static_cast<float>(q.b), static_cast<float>(q.c), static_cast<float>(q.d)};
  const auto sum = [&] {
    double total = 0.0;
    for (float x : f) total += static_cast<double>(x) * x;
    return total;
  };
  if (1.0 - sum() >= 1e-7) return f;
  std::size_t largest = 0;
  for (std::size_t i = 1; i < 3; ++i)
    if (std::fabs(f[i]) > std::fabs(f[largest])) largest = i;
  const float away = f[largest] < 0.0f ? -2.0f : 2.0f;
  for (int step = 0; step < 8 && sum() < 1.0; ++step) f[largest] = std::nextafter(f[largest], away);
  return f;
}

Axes nifti_axes_of(const NiftiQuaternion& q) {
  double b = q.b, c = q.c, d = q.d, a = 0.0;
  const double sum = b * b + c * c + d * d;
  if (1.0 - sum < 1e-7) {
    // A rotation by (nearly) 180 degrees, as nifti1_io reads it: a = 0 and (b, c, d) a unit
    // vector, since float's b, c and d leave 1 - sum at rounding noise, whose root is not.
    const double scale = sum > 0.0 ? 1.0 / std::sqrt(sum) : 1.0;
    b *= scale, c *= scale, d *= scale;
  } else {
    a = std::sqrt(1.0 - sum);
  }
  const double flip = q.qfac < 0.0 ? -1.0 : 1.0;
  // nifti1.h: R = [a²+b²-c²-d², 2bc-2ad, 2bd+2ac; 2bc+2ad, a²+c²-b²-d², 2cd-2ab; 2bd-2ac, 2cd+2ab, a²+d²-c²-b²]
  Axes axes;
  axes[0] = {a * a + b * b - c * c - d * d, 2.0 * (b * c + a * d), 2.0 * (b * d - a * c)};
  axes[1] = {2.0 * (b * c - a * d), a * a + c * c - b * b - d * d, 2.0 * (c * d + a * b)};
  axes[2] = {flip * 2.0 * (b * d + a * c), flip * 2.0 * (c * d - a * b), flip * (a * a + d * d - c * c - b * b)};
  return axes;
}

}  // namespace tfwb
