// tfwb suggest VOLUME [-o preset.json] [--max-materials K]: the materials (peaks of the
// low-gradient value histogram) and the boundaries between them (arches of the 2D histogram)
// the volume holds, one line each, in s and in the volume's own units; with -o, a 2D TF of a
// Gaussian per material and an inverted triangle per boundary, written as an ordinary preset
// (widgets/material_suggest_tf.h).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "app/commands.h"
#include "app/volume_args.h"
#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/output_batch.h"
#include "scene/progress.h"
#include "widgets/material_suggest_tf.h"
#include "widgets/preset_json.h"

namespace tfwb::app {
namespace {

struct SuggestArgs {
  VolumeArgs volume;
  std::string output;
  long long max_materials = static_cast<long long>(SuggestOptions{}.max_materials);
};

std::string number(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

std::string two_decimals(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3f", v);
  return text;
}

void print_suggestion(const SuggestedTf& tf, const std::string& units) {
  const MaterialSuggestion& s = tf.suggestion;
  const std::string unit = units.empty() ? "" : " " + units;
  std::cout << s.materials.size() << " materials:\n";
  for (std::size_t i = 0; i < s.materials.size(); ++i) {
    const SuggestedMaterial& m = s.materials[i];
    const double span = s.window.hi - s.window.lo;
    std::cout << "  " << tf.names[i] << ": s " << two_decimals(m.s) << " +- " << two_decimals(m.spread_s) << ", value "
              << number(m.value) << " +- " << number(m.spread_s * span) << unit << ", " << number(m.voxels)
              << " voxels at low g" << (i == s.background ? " (background: opacity 0)" : "") << "\n";
  }
  std::cout << s.boundaries.size() << " boundaries:\n";
  for (std::size_t k = 0; k < s.boundaries.size(); ++k) {
    const SuggestedBoundary& b = s.boundaries[k];
    const double span = s.window.hi - s.window.lo;
    std::cout << "  " << tf.names[s.materials.size() + k] << ": midpoint s " << two_decimals(b.apex_s) << ", value "
              << number(s.window.lo + b.apex_s * span) << unit << ", arch top g " << two_decimals(b.top_g) << " ("
              << number(b.top_g * s.gradient_max) << unit << " per mm), ridge in " << b.ridge_segments << " of "
              << b.open_segments << " segments\n";
  }
}

void run_suggest(const SuggestArgs& args) {
  if (!args.output.empty()) check_output_paths({{"-o", args.output}});  // before any work: a failing command writes nothing
  SuggestOptions options;
  if (args.max_materials < 1 || args.max_materials > 32)
    throw Error("", "", "--max-materials expects a whole number in [1, 32], got " + std::to_string(args.max_materials));
  options.max_materials = static_cast<std::size_t>(args.max_materials);
  VolumeAnalysis analysis(args.volume.load());
  const Volume& volume = analysis.volume();
  {
    ProgressLine progress("computing gradients");
    analysis.gradient_magnitudes(progress.callback());
  }
  const SuggestedTf tf = suggest_transfer_function(analysis, options);
  const std::string name =
      std::filesystem::path(volume.source().empty() ? args.volume.spec : volume.source()).filename().string();
  std::cout << "suggested for " << name << " (" << volume.dims()[0] << " x " << volume.dims()[1] << " x "
            << volume.dims()[2] << "), value window [" << number(tf.suggestion.window.lo) << ", "
            << number(tf.suggestion.window.hi) << "], g_max " << number(tf.suggestion.gradient_max) << " per mm\n";
  print_suggestion(tf, volume.metadata().units);
  if (args.output.empty()) return;
  OutputBatch batch;
  batch.stage(args.output, preset_to_json(suggested_preset(tf, name), args.output));
  batch.commit();
  std::cout << "wrote " << args.output << " (" << tf.suggestion.materials.size() << " Gaussians, "
            << tf.suggestion.boundaries.size() << " triangles)\n";
}

}  // namespace

void add_suggest_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("suggest", "Find the materials and the boundaries between them in the 2D histogram, "
                                            "and write them as a 2D TF preset");
  auto args = std::make_shared<SuggestArgs>();
  args->volume.add_to(*cmd);
  cmd->add_option("-o,--output", args->output, "Preset file to write (tfwb JSON): a Gaussian per material, an "
                                               "inverted triangle per boundary");
  cmd->add_option("--max-materials", args->max_materials, "Keep at most this many materials, the most prominent")
      ->capture_default_str();
  cmd->callback([args] { run_suggest(*args); });
}

}  // namespace tfwb::app
