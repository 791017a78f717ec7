#pragma once
// NIfTI-1's two ways of placing voxels in the world (nifti1.h, methods 2 and 3), and tfwb's:
// a volume's axes (unit directions of the index axes) in its metadata().space, which NIfTI holds
// in RAS. The qform is a rotation, stored as the quaternion (b, c, d) with a = sqrt(1 - b² - c²
// - d²) >= 0, and qfac = pixdim[0] = -1 when the axes are left-handed (the third axis flipped).
#include <array>
#include <string_view>

#include "classify/volume.h"

namespace tfwb {

using Axes = std::array<Vec3d, 3>;  // axes[i]: world direction of index axis i

// A point or direction in tfwb's `space` ("LPS", "RAS", or "" taken as LPS, as the NRRD writer
// writes it) as NIfTI's RAS; the same negation of x and y turns RAS back into LPS.
Vec3d nifti_ras_of(const Vec3d& v, std::string_view space);

struct NiftiQuaternion {
  double b = 0.0, c = 0.0, d = 0.0;
  double qfac = 1.0;  // -1: the axes are left-handed
};

// The quaternion whose rotation (with qfac) is nearest to `axes`, by nifti1_io's method. Exact for
// orthonormal axes; for sheared ones the sform holds the exact frame.
NiftiQuaternion nifti_quaternion_of(const Axes& axes);

// (b, c, d) as the header's floats. Near a rotation by 180 degrees (a < 3e-4) the rounding to
// float leaves 1 - b² - c² - d² at noise whose square root is no longer near 0: there one
// component moves away from zero by an ulp or two until the sum reaches 1, which every reader
// takes as a = 0 (nifti1_io normalises (b, c, d) below 1e-7, VTK and nibabel above 1).
std::array<float, 3> nifti_stored_quaternion(const NiftiQuaternion& q);

// The axes that a qform's quaternion and qfac say (qfac 0 counts as 1, as nifti1.h says).
Axes nifti_axes_of(const NiftiQuaternion& q);

}  // namespace tfwb
