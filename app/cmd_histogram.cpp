// tfwb histogram VOLUME -o hist.png: the 1D histogram (seed Fig. 17.4a) or, with --2d, the
// joint value / gradient-magnitude histogram (Fig. 17.4b) as a PNG, or with --y-volume the joint
// histogram of the value and a second volume's value (docs/multivariate.md), optionally its counts
// as CSV and, with --spectrum, the contour spectrum over the 1D histogram's bins as CSV.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/volume_args.h"
#include "app/y_volume_args.h"
#include "classify/analysis/contour_spectrum.h"
#include "classify/analysis/histogram_image.h"
#include "classify/analysis/magnitude_source.h"
#include "classify/analysis/volume_analysis.h"
#include "classify/io/byte_io.h"
#include "classify/io/output_batch.h"
#include "scene/progress.h"

namespace tfwb::app {
namespace {

struct HistogramArgs {
  VolumeArgs volume;
  YVolumeArgs y_volume;
  std::size_t bins = kDefaultHistogramBins;
  std::size_t gradient_bins = kDefaultGradientHistogramBins;
  bool two_d = false;
  bool log_only = false;
  std::string window;  // "lo,hi"
  double gradient_percentile = kDefaultGradientPercentile;
  std::string output, csv, spectrum;
};

std::string number(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

std::optional<ValueWindow> parse_window(const std::string& text) {
  if (text.empty()) return std::nullopt;
  std::stringstream in(text);
  ValueWindow w;
  char comma = 0;
  if (!(in >> w.lo >> comma >> w.hi) || comma != ',' || !(in >> std::ws).eof() || !std::isfinite(w.lo) ||
      !std::isfinite(w.hi) || w.hi < w.lo)
    throw CLI::ValidationError("--window", "expects LO,HI with finite LO <= HI, got '" + text + "'");
  return w;
}

// Computes the contour spectrum over the 1D histogram of `params`, stages its CSV and returns the
// summary's line about it: the value of the largest isosurface.
std::string stage_spectrum(VolumeAnalysis& analysis, const Histogram1DParams& params, const std::string& path,
                           OutputBatch& batch) {
  if (holds_magnitudes(analysis.volume())) {  // else the spectrum computes them as it reads them
    ProgressLine progress("computing gradients");
    analysis.gradient_magnitudes(progress.callback());
  }
  const ContourSpectrum* s = nullptr;
  {
    ProgressLine progress("contour spectrum");
    s = &analysis.contour_spectrum(params);
  }
  batch.stage_with(path, [&](const std::filesystem::path& p) { write_contour_spectrum_csv(p, *s); });
  std::size_t top = 0;
  for (std::size_t i = 1; i < s->bins(); ++i)
    if (s->area_mm2[i] > s->area_mm2[top]) top = i;
  if (!(s->area_mm2[top] > 0.0)) return "  contour spectrum: no isosurface area in the window\n";
  return "  contour spectrum: the largest isosurface lies at v = " + number(s->bin_centre(top)) + " (bin " +
         std::to_string(top) + "), " + number(s->area_mm2[top]) + " mm^2\n";
}

std::string joint_summary(const std::string& name, const std::string& y_name, const Histogram2D& h,
                          std::size_t voxels) {
  return "2D histogram of " + name + " x " + y_name + ": " + std::to_string(h.value_bins) + " value bins over [" +
         number(h.window.lo) + ", " + number(h.window.hi) + "] x " + std::to_string(h.gradient_bins) + " y bins of " +
         y_name + " over [" + number(h.y_range->lo) + ", " + number(h.y_range->hi) + "]\n  " +
         std::to_string(voxels) + " voxels: " + std::to_string(static_cast<std::size_t>(h.binned())) + " binned, " +
         std::to_string(h.outside_window) + " outside the window, " + std::to_string(h.nonfinite_value) +
         " non-finite values, " + std::to_string(h.nonfinite_gradient) + " non-finite y values\n";
}

void run_histogram(const HistogramArgs& args) {
  std::vector<OutputPath> outputs{{"-o", args.output}};
  if (!args.csv.empty()) outputs.push_back({"--csv", args.csv});
  if (!args.spectrum.empty()) outputs.push_back({"--spectrum", args.spectrum});
  check_output_paths(outputs);  // before any work: a failing command writes nothing
  if (args.y_volume.given() && !args.two_d)
    throw CLI::ValidationError("--y-volume", "needs --2d: the y volume is the 2D histogram's second axis");
  if (args.two_d && args.bins > kMaxHistogram2DBins)
    throw CLI::ValidationError("--bins", "a 2D histogram takes at most " + std::to_string(kMaxHistogram2DBins) +
                                             " value bins, got " + std::to_string(args.bins));
  const std::optional<ValueWindow> window = parse_window(args.window);
  VolumeAnalysis analysis(args.volume.load());
  const Volume& volume = analysis.volume();
  const std::string name = volume.source().empty() ? args.volume.spec : volume.source();
  cv::Mat image;
  std::string summary;
  OutputBatch batch;  // -o, --csv and --spectrum together, or none
  if (!args.two_d) {
    const Histogram1D* h = nullptr;
    {
      ProgressLine progress("1D histogram");
      h = &analysis.histogram_1d({.bins = args.bins, .window = window});
    }
    image = histogram_1d_image(*h, args.log_only ? Histogram1DView::Log : Histogram1DView::LinearAndLog);
    if (!args.csv.empty())
      batch.stage_with(args.csv, [&](const std::filesystem::path& p) { write_histogram_csv(p, *h); });
    summary = "1D histogram of " + name + ": " + std::to_string(h->bins()) + " bins over [" + number(h->window.lo) +
              ", " + number(h->window.hi) + "]\n  " + std::to_string(volume.voxel_count()) + " voxels: " +
              std::to_string(static_cast<std::size_t>(h->binned())) + " binned, " + std::to_string(h->below) +
              " below, " + std::to_string(h->above) + " above, " + std::to_string(h->nonfinite) + " non-finite\n";
  } else if (args.y_volume.given()) {
    analysis.set_y_volume(args.y_volume.load(volume));
    const Histogram2D* h = nullptr;
    {
      ProgressLine progress("joint histogram");
      h = &analysis.joint_histogram({.value_bins = args.bins, .gradient_bins = args.gradient_bins, .window = window});
    }
    image = histogram_2d_image(*h, CountScale::Log);
    if (!args.csv.empty())
      batch.stage_with(args.csv, [&](const std::filesystem::path& p) { write_histogram_csv(p, *h); });
    summary = joint_summary(name, args.y_volume.name(), *h, volume.voxel_count());
  } else {
    if (holds_magnitudes(volume)) {  // read twice (g_max, the histogram); larger volumes stream both
      ProgressLine progress("computing gradients");
      analysis.gradient_magnitudes(progress.callback());
    }
    double g_max = 0.0;
    {
      ProgressLine progress("finding g_max");
      g_max = analysis.gradient_max(args.gradient_percentile);
    }
    const Histogram2D* h = nullptr;
    {
      ProgressLine progress("2D histogram");
      h = &analysis.histogram_2d(
          {.value_bins = args.bins, .gradient_bins = args.gradient_bins, .window = window, .gradient_max = g_max});
    }
    image = histogram_2d_image(*h, CountScale::Log);
    if (!args.csv.empty())
      batch.stage_with(args.csv, [&](const std::filesystem::path& p) { write_histogram_csv(p, *h); });
    summary = "2D histogram of " + name + ": " + std::to_string(h->value_bins) + " value bins over [" +
              number(h->window.lo) + ", " + number(h->window.hi) + "] x " + std::to_string(h->gradient_bins) +
              " gradient bins over g in [0, 1], g_max " + number(g_max) + " per mm (" +
              number(args.gradient_percentile) + "th percentile)\n  " + std::to_string(volume.voxel_count()) +
              " voxels: " + std::to_string(static_cast<std::size_t>(h->binned())) + " binned, " +
              std::to_string(h->outside_window) + " outside the window, " + std::to_string(h->nonfinite_value) +
              " non-finite values, " + std::to_string(h->nonfinite_gradient) + " non-finite gradients\n";
  }
  if (!args.spectrum.empty()) summary += stage_spectrum(analysis, {.bins = args.bins, .window = window}, args.spectrum, batch);
  batch.stage_with(args.output, [&](const std::filesystem::path& p) { write_png(p, image); });
  batch.commit();
  std::cout << summary << "wrote " << args.output << " (" << image.cols << " x " << image.rows << ")\n";
  if (!args.csv.empty()) std::cout << "wrote " << args.csv << "\n";
  if (!args.spectrum.empty()) std::cout << "wrote " << args.spectrum << "\n";
}

}  // namespace

void add_histogram_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("histogram", "Write the 1D or 2D histogram as an image (and CSV)");
  auto args = std::make_shared<HistogramArgs>();
  args->volume.add_to(*cmd);
  args->y_volume.add_to(*cmd);
  cmd->add_option("-o,--output", args->output, "PNG file to write")->required();
  cmd->add_option("--csv", args->csv, "Also write the counts as CSV to this file");
  cmd->add_option("--spectrum", args->spectrum,
                  "Also write the contour spectrum as CSV to this file: per value bin (--bins, --window) the "
                  "isosurface area (mm^2), the volume where f >= the bin's low end (mm^3) and the mean gradient "
                  "magnitude (per mm)");
  cmd->add_option("--bins", args->bins, "Value bins (1D: 1..65533, 2D: 1..1024)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, kMaxHistogram1DBins));
  auto* two_d = cmd->add_flag("--2d", args->two_d, "The joint value / gradient-magnitude histogram (log-scaled)");
  cmd->add_option("--gradient-bins", args->gradient_bins, "2D: gradient-magnitude (or --y-volume: y) bins (1..1024)")
      ->capture_default_str()
      ->check(CLI::Range(std::size_t{1}, kMaxHistogram2DBins))
      ->needs(two_d);
  cmd->add_option("--gradient-percentile", args->gradient_percentile, "2D: g_max as this percentile of |grad f|")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 100.0))
      ->needs(two_d);
  cmd->add_flag("--log", args->log_only,
                "1D: log-scaled counts only (default: linear counts in black over log counts in grey); "
                "2D images are always log-scaled");
  cmd->add_option("--window", args->window, "Value window LO,HI in data units (default: the volume's min,max)");
  cmd->callback([args] { run_histogram(*args); });
}

}  // namespace tfwb::app
