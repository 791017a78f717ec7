#pragma once
// Synthetic volumes for demos, tests and benchmarks, by name: synthetic:NAME[:N], N the edge
// length in voxels (2..1024). Coordinates p in [-1, 1]^3 span the volume, voxel centres at
// p = -1 + 2 (i + 0.5) / N; spacing is 1 mm.
//
//   phantom (default N 128, i16, Hounsfield-like units): a CT-like head. Air outside a soft-tissue
//     ellipsoid, a bone shell inside it, soft tissue inside the shell and a small contrast-filled
//     vessel. Every boundary is blurred by a Gaussian of kPhantomBlurVoxels, so the 2D histogram
//     shows arches between air, tissue, vessel and bone. The built-in default volume.
//   marschner-lobb (default N 41, f32 in [0, 1]): the Marschner-Lobb reconstruction test signal,
//     f_M = 6, alpha = 0.25 (Marschner and Lobb 1994).
//   sphere (default N 64, f32): the distance field 1 - |p|: 1 at the centre, 0 on the inscribed
//     sphere, negative outside; every iso-surface is a sphere, |grad| = 2/N per voxel (0.5 per
//     half-width) everywhere but the centre.
//   legendre (default N 16, f32 in [0, 1]): 0.5 + 0.5 (x^2 - y^2) z, a solid spherical harmonic of
//     degree 3 (order 2), like the seed's 16^3 pre-integration example (Fig. 21.5).
#include <string>
#include <string_view>
#include <vector>

#include "classify/volume.h"

namespace tfwb {

inline constexpr const char* kDefaultVolume = "synthetic:phantom";

// The phantom's materials (data values) and its geometry in p coordinates.
struct PhantomMaterials {
  static constexpr double air = -1000.0;
  static constexpr double soft_tissue = 40.0;
  static constexpr double vessel = 300.0;
  static constexpr double bone = 1000.0;
};
inline constexpr double kPhantomBlurVoxels = 1.5;          // Gaussian sigma of every boundary
inline constexpr double kPhantomSkinRadii[3] = {0.85, 0.75, 0.80};  // soft tissue ellipsoid
inline constexpr double kPhantomBoneOuter = 0.90;          // bone shell, as fractions of the skin radii
inline constexpr double kPhantomBoneInner = 0.70;
inline constexpr double kPhantomVesselCentre[3] = {0.25, 0.10, 0.0};
inline constexpr double kPhantomVesselRadius = 0.15;

Volume make_synthetic(std::string_view spec);

// The continuous field a synthetic volume samples at its voxel centres, for errors measured
// against the truth instead of a reconstruction of the voxels: f(p) at p in [-1, 1]^3 in the
// volume's data units (before its type's rounding: the phantom's i16 voxels are the field
// rounded to whole numbers). A point of the volume's box frame (mm, centred at the origin, 1 mm
// voxels) is at p = 2 mm / n.
struct SyntheticField {
  double (*field)(double x, double y, double z, std::size_t n) = nullptr;
  std::size_t n = 0;
  double operator()(double x, double y, double z) const;
};
// Throws tfwb::Error as make_synthetic for a name it does not know.
SyntheticField synthetic_field(std::string_view spec);
std::vector<std::string> synthetic_names();

}  // namespace tfwb
