// tfwb info VOLUME: what the volume is (dims, type, spacing, origin, the reader and what the file
// says beyond the voxels, how tfwb draws it in its space, value range, memory) and its gradient-magnitude scale g_max; for a DICOM
// folder of several series, the list of series to choose from.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "app/commands.h"
#include "app/volume_args.h"
#include "classify/analysis/magnitude_source.h"
#include "classify/analysis/volume_analysis.h"
#include "classify/io/dicom_series.h"
#include "classify/io/volume_readers.h"
#include "render/anatomical_view.h"
#include "scene/progress.h"

namespace tfwb::app {
namespace {

std::string number(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

std::string human_bytes(double bytes) {
  const char* units[] = {"B", "KiB", "MiB", "GiB", "TiB"};
  int u = 0;
  while (bytes >= 1024.0 && u < 4) bytes /= 1024.0, ++u;
  char text[64];
  std::snprintf(text, sizeof text, u == 0 ? "%.0f %s" : "%.1f %s", bytes, units[u]);
  return text;
}

std::string count_of(std::size_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

void line(const std::string& key, const std::string& value) {
  char label[32];
  std::snprintf(label, sizeof label, "%-13s", key.c_str());
  std::cout << label << value << "\n";
}

std::string vector_text(const Vec3d& v) {
  const auto n = [](double x) { return number(x == 0.0 ? 0.0 : x); };  // no "-0"
  return "(" + n(v[0]) + ", " + n(v[1]) + ", " + n(v[2]) + ")";
}

// A DICOM folder of several series and no --series: the list to choose from, instead of a volume.
bool listed_series(const VolumeArgs& args) {
  if (!args.series.empty()) return false;
  const VolumeReader* reader = reader_recognising(args.spec);
  if (!reader || reader->name != "DICOM") return false;
  const DicomScan scan = scan_dicom(args.spec);
  if (scan.series.size() < 2) return false;
  line("volume", args.spec);
  line("reader", "DICOM");
  line("series", std::to_string(scan.series.size()) + "; open one with --series N or --series UID");
  for (std::size_t i = 0; i < scan.series.size(); ++i) std::cout << "  " << i + 1 << ". " << describe_series(scan.series[i]) << "\n";
  for (const std::string& note : scan.notes) line("note", note);
  return true;
}

void metadata_lines(const VolumeMetadata& m) {
  line("reader", m.reader);
  if (!m.space.empty()) {
    line("space", m.space + " (patient coordinates, mm)");
    line("orientation", orientation_letters(m) + ": index axes x " + vector_text(m.axes[0]) + ", y " +
                            vector_text(m.axes[1]) + ", z " + vector_text(m.axes[2]));
  } else if (m.axes != VolumeMetadata{}.axes) {
    line("orientation", "index axes x " + vector_text(m.axes[0]) + ", y " + vector_text(m.axes[1]) + ", z " +
                            vector_text(m.axes[2]) + " (no anatomical space)");
  }
  line("rendering", orientation_summary(box_orientation(m), m.space));
  if (!m.units.empty()) line("units", m.units);
  if (m.suggested_window)
    line("window", number(m.suggested_window->lo) + " .. " + number(m.suggested_window->hi) + "  (the file's own; centre " +
                       number(0.5 * (m.suggested_window->lo + m.suggested_window->hi)) + ", width " +
                       number(m.suggested_window->hi - m.suggested_window->lo) + ")");
  for (const std::string& note : m.notes) line("note", note);
}

void run_info(const VolumeArgs& args) {
  if (listed_series(args)) return;
  VolumeAnalysis analysis(args.load(false));
  const Volume& v = analysis.volume();
  const Dims& d = v.dims();
  const Vec3d& h = v.spacing_mm();
  const Vec3d& o = v.origin_mm();
  const ValueRange& range = v.range();

  double g_max = 0.0;
  if (holds_magnitudes(v)) {  // g_max from one pass over held magnitudes; larger volumes stream it
    ProgressLine progress("computing gradients");
    analysis.gradient_magnitudes(progress.callback());
  }
  {
    ProgressLine progress("finding g_max");
    g_max = analysis.gradient_max(kDefaultGradientPercentile);
  }

  line("volume", v.source().empty() ? args.spec : v.source());
  line("dims", std::to_string(d[0]) + " x " + std::to_string(d[1]) + " x " + std::to_string(d[2]) + "  (" +
                   std::to_string(v.voxel_count()) + " voxels)");
  line("type", std::string(scalar_name(v.type())));
  line("spacing", number(h[0]) + " x " + number(h[1]) + " x " + number(h[2]) + " mm");
  line("origin", number(o[0]) + ", " + number(o[1]) + ", " + number(o[2]) + " mm");
  metadata_lines(v.metadata());
  if (v.scale() != 1.0 || v.offset() != 0.0)
    line("value map", "data = stored * " + number(v.scale()) + " + " + number(v.offset()));
  line("value range", number(range.min) + " .. " + number(range.max));
  if (range.nonfinite_count > 0)
    line("non-finite", count_of(range.nonfinite_count, "voxel", "voxels") + " (NaN or Inf, not in the range)");
  line("memory", human_bytes(static_cast<double>(v.byte_size())) + "  (" +
                     count_of(scalar_size(v.type()), "byte", "bytes") + " per voxel)");
  line("g_max", number(g_max) + " per mm  (" + number(kDefaultGradientPercentile) + "th percentile of |grad f|)");
}

}  // namespace

void add_info_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Print dims, type, spacing, value range, memory size and g_max");
  auto args = std::make_shared<VolumeArgs>();
  args->add_to(*cmd);
  cmd->callback([args] { run_info(*args); });
}

}  // namespace tfwb::app
