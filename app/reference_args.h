#pragma once
// The CPU reference's options of `tfwb render` (docs/rendering.md "The reference integrator"):
// --reference [voxels|analytic] (the image is the reference), --error-vs-reference
// [voxels|analytic] (the frame measured against it), --reference-step and --reference-tolerance,
// and the ReferenceOptions they make.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

#include "render/reference/reference_integrator.h"

namespace tfwb::app {

// Below 1/1024 voxel a reference ray of a 256^3 volume takes over 10^6 steps (and steps under
// about 1e-300 voxel round the count to nothing): a range that ends.
inline constexpr double kMinReferenceStepVoxels = 1.0 / 1024.0;

struct ReferenceArgs {
  bool reference = false;           // --reference given: the image is the reference
  bool error_vs_reference = false;  // --error-vs-reference given
  std::string field = "voxels";     // what it integrates: the voxels (with the frame's filter) or the analytic field
  double step = 1.0 / 16.0;         // voxels
  double tolerance = 1e-6;          // per pixel, premultiplied; 0: fixed steps

  bool analytic() const { return field == "analytic"; }
  // Throws tfwb::Error naming the option and what is wrong.
  void check() const;
  // The options for an image of the volume `volume_spec` (its analytic field where asked for,
  // through `window`), reporting progress to `progress`.
  ReferenceOptions options(const std::string& volume_spec, const ValueWindow& window,
                           std::function<void(double)> progress = nullptr) const;
};

// Adds --reference, --error-vs-reference, --reference-step and --reference-tolerance.
void add_reference_options(CLI::App& command, ReferenceArgs& args);
// Records which were given (call from the command's callback).
void note_given_reference_options(const CLI::App& command, ReferenceArgs& args);

// The reference image (render_reference_estimated) with one line on stdout of its own error
// estimate where it made one.
RgbaImage integrate_reference(const SceneData& scene, const FrameSettings& settings, const ReferenceOptions& options);

}  // namespace tfwb::app
