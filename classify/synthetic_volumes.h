#pragma once
// Synthetic volumes for demos, tests and benchmarks, by name:
//   synthetic:phantom[:N]         CT-like phantom (the built-in default volume)
//   synthetic:marschner-lobb[:N]  the Marschner-Lobb reconstruction test signal
//   synthetic:sphere[:N]          a smooth sphere (distance field)
//   synthetic:legendre[:N]        a spherical-harmonic field
// N is the edge length in voxels.
#include <string>
#include <string_view>
#include <vector>

#include "classify/volume.h"

namespace tfwb {

inline constexpr const char* kDefaultVolume = "synthetic:phantom";

Volume make_synthetic(std::string_view spec);
std::vector<std::string> synthetic_names();

}  // namespace tfwb
