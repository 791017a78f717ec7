#include "app/reference_args.h"

#include <cmath>
#include <iostream>
#include <sstream>

#include "classify/error.h"
#include "scene/analytic_field.h"

namespace tfwb::app {

void ReferenceArgs::check() const {
  if (!(step >= kMinReferenceStepVoxels && step <= 1.0))
    throw Error("", "--reference-step",
                "--reference-step must be in [1/1024, 1] voxels (0.0009765625 to 1), got " + (std::ostringstream() << step).str());
  if (!(tolerance >= 0.0 && tolerance <= 1e-2))
    throw Error("", "--reference-tolerance",
                "--reference-tolerance must be in [0, 0.01] (0: fixed steps), got " + (std::ostringstream() << tolerance).str());
  if (field != "voxels" && field != "analytic")
    throw Error("", "--reference", "--reference and --error-vs-reference take voxels or analytic, got '" + field + "'");
}

ReferenceOptions ReferenceArgs::options(const std::string& volume_spec, const ValueWindow& window,
                                        std::function<void(double)> progress) const {
  ReferenceOptions o{.step_voxels = step, .tolerance = tolerance, .progress = std::move(progress)};
  if (analytic()) o.analytic = analytic_s(volume_spec, window);
  return o;
}

void add_reference_options(CLI::App& command, ReferenceArgs& args) {
  command
      .add_option("--reference", args.field,
                  "Render with the CPU reference integrator instead of OpenGL: of the voxels (default), or of a "
                  "synthetic volume's analytic field (the truth the filters approach)")
      ->expected(0, 1)
      ->default_str("voxels");
  command
      .add_option("--error-vs-reference", args.field,
                  "Print RMSE, max abs error and PSNR against the reference (voxels | analytic), and the GPU frame time")
      ->expected(0, 1)
      ->default_str("voxels");
  command.add_option("--reference-step", args.step, "Reference sub-step in voxels, 1/1024 to 1 (the largest, with a tolerance)")
      ->capture_default_str();
  command
      .add_option("--reference-tolerance", args.tolerance,
                  "The reference's error per pixel it refines its sub-steps to (post, preint, preclass); 0: fixed sub-steps")
      ->capture_default_str();
}

void note_given_reference_options(const CLI::App& command, ReferenceArgs& args) {
  args.reference = command.count("--reference") > 0;
  args.error_vs_reference = command.count("--error-vs-reference") > 0;
}

RgbaImage integrate_reference(const SceneData& scene, const FrameSettings& settings, const ReferenceOptions& options) {
  ReferenceResult result = render_reference_estimated(scene, settings, options);
  if (result.max_error > 0.0)
    std::cout << "reference error estimate: max " << result.max_error << ", RMS " << result.rms_error << " (tolerance "
              << options.tolerance << ", " << result.mean_segments << " sub-steps per ray)\n";
  return std::move(result.image);
}

}  // namespace tfwb::app
