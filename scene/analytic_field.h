#pragma once
// The truth to measure images against where a volume has one: a synthetic volume's continuous
// field (classify/io/synthetic_volumes.h SyntheticField) as s through a value window, at points
// of the box frame, which the CPU reference integrates instead of reconstructing the voxels
// (ReferenceOptions::analytic; `tfwb render --reference analytic`, `tfwb bench render --analytic`).
#include <glm/glm.hpp>

#include <functional>
#include <string>

#include "classify/volume.h"

namespace tfwb {

// s = window's normalisation of the field at box-frame point p (mm, centred at the origin), in
// double (no float rounding, no clamp to the voxels' range beyond the window's). Throws
// tfwb::Error naming `volume_spec` when it is not a synthetic volume (synthetic:NAME[:N]).
std::function<double(const glm::dvec3&)> analytic_s(const std::string& volume_spec, const ValueWindow& window);

// Whether `volume_spec` names a volume analytic_s knows the field of (a synthetic volume).
bool has_analytic_field(const std::string& volume_spec);

}  // namespace tfwb
