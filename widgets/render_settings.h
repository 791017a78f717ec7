#pragma once
// Render settings a transfer function is designed for, as plain data: they travel with the TF
// document (and its presets) so that a TF looks the way it was made. The renderer reads them;
// the widgets layer only stores them.
#include <array>
#include <cstddef>
#include <vector>

#include "classify/reconstruction_filter.h"
#include "classify/render_mode.h"

namespace tfwb {

enum class Lighting {
  None,         // emission/absorption with optional local shading only
  Shadows,      // half-angle slicing with direct attenuation (seed 16.4)
  Translucent,  // shadows + blurred indirect attenuation (seed 16.5)
};

// "none", "shadows", "translucent": the preset and script word.
const char* lighting_name(Lighting lighting);

// A light of local shading besides the key light (light_direction): toward the light in eye
// space (unit) and its colour.
struct RenderLight {
  std::array<double, 3> direction{0.0, 0.0, 1.0};
  std::array<double, 3> color{1.0, 1.0, 1.0};
  bool operator==(const RenderLight&) const = default;
};
// The key light and at most this many more.
inline constexpr std::size_t kMaxRenderExtraLights = 3;

struct RenderSettings {
  RenderMode mode = RenderMode::Preint;
  double slices_per_voxel = 2.0;  // sampling rate along the view (samples per voxel), > 0
  bool shading = true;            // Blinn-Phong with the surface scalar (seed eq. 16.5-16.6)
  bool surface_scalar = true;     // shading weight times S = 1 - (1 - g)^2; off: the weight alone
  std::array<double, 3> light_direction{0.0, 0.0, 1.0};  // towards the light, eye space; unit length
  std::array<double, 3> light_color{1.0, 1.0, 1.0};
  std::vector<RenderLight> extra_lights{};  // at most kMaxRenderExtraLights, unshadowed (seed ch. 12)
  Lighting lighting = Lighting::None;
  double blur_angle_deg = 30.0;  // theta of the indirect-light blur cone (seed eq. 16.13), in [0, 90]
  double phase_g = 0.0;          // Henyey-Greenstein asymmetry of the phase function, in (-1, 1)
  std::array<double, 4> background{0.0, 0.0, 0.0, 1.0};  // linear RGBA
  double iso_value = 0.5;        // s of the isosurface in iso mode
  ReconstructionFilter filter = ReconstructionFilter::Trilinear;  // how s is reconstructed between voxels

  bool operator==(const RenderSettings&) const = default;
};

// Settings brought into range: light directions normalized, slices_per_voxel in [0.01, 64],
// colours in [0, 1], blur angle in [0, 90], phase_g in [-0.99, 0.99], iso_value in [0, 1].
// Throws std::invalid_argument for a non-finite number, a zero light direction or more than
// kMaxRenderExtraLights extra lights.
RenderSettings sanitized(const RenderSettings& settings);

}  // namespace tfwb
