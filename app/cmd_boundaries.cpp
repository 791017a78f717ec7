// tfwb boundaries VOLUME -o preset.json: a transfer function that shows the volume's boundaries,
// found from the first and second derivatives along the gradient (Kindlmann and Durkin 1998),
// written as an ordinary preset (a 2D paint layer, or with --1d the opacity channel). Prints
// sigma and the boundary values; --csv writes g(v), h(v) and p(v) per value bin.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "app/commands.h"
#include "app/volume_args.h"
#include "classify/analysis/derivative_analysis.h"
#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/output_batch.h"
#include "scene/progress.h"
#include "widgets/boundary_edit.h"
#include "widgets/preset_json.h"

namespace tfwb::app {
namespace {

struct BoundariesArgs {
  VolumeArgs volume;
  std::string output, csv;
  std::optional<double> width_mm;
  double height = BoundaryEmphasis{}.height;
  double offset_mm = 0.0;
  bool one_d = false;
};

std::string number(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

// The options' own checks, before the volume is read.
void check_emphasis_options(const BoundariesArgs& a) {
  if (a.width_mm && !(std::isfinite(*a.width_mm) && *a.width_mm > 0.0))
    throw Error("", "", "--width expects the emphasis width in mm, a number > 0, got " + number(*a.width_mm));
  if (!(std::isfinite(a.height) && a.height > 0.0 && a.height <= 1.0))
    throw Error("", "", "--height expects the emphasis opacity, a number in (0, 1], got " + number(a.height));
  if (!std::isfinite(a.offset_mm)) throw Error("", "", "--offset expects a finite distance in mm");
}

std::string profile_csv(const BoundaryProfile& p) {
  std::string out = "value,g,h,p\n";
  auto cell = [](double v) { return std::isfinite(v) ? number(v) : std::string(); };
  for (std::size_t i = 0; i < p.value.size(); ++i)
    out += number(p.value[i]) + "," + cell(p.mean_gradient[i]) + "," + cell(p.mean_second_derivative[i]) + "," +
           cell(p.position[i]) + "\n";
  return out;
}

void run_boundaries(const BoundariesArgs& args) {
  std::vector<OutputPath> outputs{{"-o", args.output}};
  if (!args.csv.empty()) outputs.push_back({"--csv", args.csv});
  check_output_paths(outputs);  // before any work: a failing command writes nothing
  check_emphasis_options(args);
  VolumeAnalysis analysis(args.volume.load());
  const auto start = std::chrono::steady_clock::now();  // the derivatives, histograms and TF, not the reading
  DerivativeAnalysis derivatives(analysis);
  const Volume& volume = analysis.volume();
  {
    ProgressLine progress("computing gradients");
    analysis.gradient_magnitudes(progress.callback());
  }
  {
    ProgressLine progress("computing f'' along the gradient");
    derivatives.second_derivative(progress.callback());
  }
  const TfDocument base = boundary_base_document();
  BoundaryProfile profile;
  {
    ProgressLine progress("histogram volume");
    profile = boundary_profile_for(base, derivatives);
  }
  BoundaryEmphasis emphasis{args.width_mm.value_or(kDefaultWidthSigmas * profile.sigma_mm), args.height, args.offset_mm};
  const BoundaryEdit edit =
      make_boundary_edit(base, derivatives, emphasis, args.one_d ? BoundaryForm::OneD : BoundaryForm::TwoD);
  const std::string name = std::filesystem::path(volume.source().empty() ? args.volume.spec : volume.source()).filename().string();
  const Preset preset{"boundaries of " + name,
                      "Kindlmann-Durkin boundary emphasis: sigma " + number(profile.sigma_mm) + " mm, width " +
                          number(emphasis.width_mm) + " mm, height " + number(emphasis.height) + ", offset " +
                          number(emphasis.offset_mm) + " mm",
                      boundary_document(edit)};
  OutputBatch batch;  // -o and --csv together, or neither
  batch.stage(args.output, preset_to_json(preset, args.output));
  if (!args.csv.empty()) batch.stage(args.csv, profile_csv(profile));
  batch.commit();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double h_min = std::min({volume.spacing_mm()[0], volume.spacing_mm()[1], volume.spacing_mm()[2]});
  std::cout << "boundaries of " << name << " (" << volume.dims()[0] << " x " << volume.dims()[1] << " x "
            << volume.dims()[2] << "), value window [" << number(profile.window.lo) << ", " << number(profile.window.hi)
            << "]\n  sigma " << number(profile.sigma_mm) << " mm (" << number(profile.sigma_mm / h_min)
            << " voxels of the smallest spacing)\n  boundary values (p crosses 0):";
  if (profile.boundary_values.empty()) std::cout << " none";
  for (double v : profile.boundary_values) std::cout << " " << number(v);
  // Over (value, g), the crossings with at least a tenth of the strongest's voxels: the
  // others are noise of a few bins (docs/guidance.md).
  double strongest = 0.0;
  for (const BoundaryCrossing& c : edit.crossings_2d) strongest = std::max(strongest, c.voxels);
  std::cout << "\n  boundary values over (value, g) (p(v, g) crosses 0; voxels):";
  if (edit.crossings_2d.empty()) std::cout << " none";
  for (const BoundaryCrossing& c : edit.crossings_2d)
    if (c.voxels >= strongest / 10.0) std::cout << " " << number(c.value) << " (" << number(c.voxels) << ")";
  std::cout << "\n  emphasis: width " << number(emphasis.width_mm) << " mm, height " << number(emphasis.height)
            << ", offset " << number(emphasis.offset_mm) << " mm\n  computed in " << number(seconds) << " s (after reading the volume)\n";
  std::cout << "wrote " << args.output << " (" << (args.one_d ? "1D opacity channel" : "2D paint layer") << ")\n";
  if (!args.csv.empty()) std::cout << "wrote " << args.csv << "\n";
}

}  // namespace

void add_boundaries_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("boundaries", "Write a preset emphasizing the volume's boundaries, found from the "
                                               "derivatives along the gradient (Kindlmann and Durkin 1998)");
  auto args = std::make_shared<BoundariesArgs>();
  args->volume.add_to(*cmd);
  cmd->add_option("-o,--output", args->output, "Preset file to write (tfwb JSON)")->required();
  cmd->add_option("--width", args->width_mm, "Width in mm of the emphasis tent's base (default: 2 sigma)");
  cmd->add_option("--height", args->height, "Opacity at the tent's peak, in (0, 1]")->capture_default_str();
  cmd->add_option("--offset", args->offset_mm,
                  "Distance in mm of the tent's peak from the boundary: > 0 toward the higher values, < 0 toward "
                  "the lower")
      ->capture_default_str();
  cmd->add_flag("--1d", args->one_d, "Write the opacity as the 1D TF's opacity channel instead of a 2D paint layer");
  cmd->add_option("--csv", args->csv, "Also write value, g(v), h(v), p(v) per value bin as CSV");
  cmd->callback([args] { run_boundaries(*args); });
}

}  // namespace tfwb::app
