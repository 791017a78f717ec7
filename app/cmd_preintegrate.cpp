// tfwb preintegrate: one pre-integration table (classify/preintegration/preintegration_table.h)
// of a preset or a named TF for one slab length, written as two PFMs (associated colour, and
// opacity) and optionally a CSV of every entry. The layout is docs/preintegration.md's.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "app/commands.h"
#include "app/named_tf.h"
#include "app/preset_input.h"
#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/output_batch.h"
#include "classify/preintegration/preintegration_2d.h"
#include "classify/preintegration/preintegration_table.h"
#include "render/image/image_io.h"
#include "widgets/rasterize.h"

namespace tfwb::app {
namespace {

constexpr long long kMaxSize = 4096;  // what a preset rasterizes to (widgets/tf_document.h)
constexpr double kMaxLengthOverL0 = 1e6;

struct PreintegrateArgs {
  std::string input;
  double step_mm = std::numeric_limits<double>::quiet_NaN();
  long long size = 0;  // 0: the TF's own
  std::string method = "exact";
  std::string output, csv, volume, name;
  double l0_mm = 0.0;  // 0: the volume's smallest spacing, else 1 mm
  std::optional<double> gradient;
};

std::string number(double v) { return (std::ostringstream() << v).str(); }

PreintegrationMethod parse_method(const std::string& text) {
  if (text == "exact") return PreintegrationMethod::Exact;
  if (text == "approx") return PreintegrationMethod::Approximate;
  if (text == "reference") return PreintegrationMethod::Reference;
  throw Error("", "--method", "--method expects exact, approx or reference, got '" + text + "'");
}

// The colour PFM's companion: table.pfm -> table_alpha.pfm.
std::string alpha_path(const std::string& output) {
  if (output.size() < 5 || output.substr(output.size() - 4) != ".pfm")
    throw Error(output, "-o", "-o must name a .pfm file (the opacity goes beside it as NAME_alpha.pfm)");
  return output.substr(0, output.size() - 4) + "_alpha.pfm";
}

// The options that need no file, in the order they are listed.
void check_options(const PreintegrateArgs& a) {
  if (!(std::isfinite(a.step_mm) && a.step_mm > 0.0))
    throw Error("", "--step", "--step expects the slab length in mm, positive and finite, got " + number(a.step_mm));
  if (a.size != 0 && (a.size < 2 || a.size > kMaxSize))
    throw Error("", "--size", "--size expects 2 to " + std::to_string(kMaxSize) + " nodes, got " + std::to_string(a.size));
  if (a.l0_mm != 0.0 && !(std::isfinite(a.l0_mm) && a.l0_mm > 0.0))
    throw Error("", "--l0", "--l0 expects a reference length in mm, positive and finite, got " + number(a.l0_mm));
  if (a.gradient && !(*a.gradient >= 0.0 && *a.gradient <= 1.0))
    throw Error("", "--gradient", "--gradient expects a normalized gradient magnitude in [0, 1], got " + number(*a.gradient));
  parse_method(a.method);
}

// The TF the table is made of: a named one or a preset's, at `size` nodes (0: its own), for l0.
std::variant<TfTable1D, TfTable2D> input_tf(const PreintegrateArgs& a, double l0_mm) {
  const std::size_t size = static_cast<std::size_t>(a.size);
  if (is_named_tf(a.input)) {
    if (!a.name.empty()) throw Error("", "--name", "--name picks a preset from a ParaView file, not a named TF");
    return named_tf(a.input, l0_mm, size);
  }
  ParaViewImportOptions options;
  options.name = a.name;
  options.l0_mm = l0_mm;
  const Preset preset = read_any_preset(a.input, options);
  const TfDocument& doc = preset.document;
  if (needs_2d_table(doc))
    return rasterize_2d(doc, size ? size : doc.resolution.value_bins, doc.resolution.gradient_bins, l0_mm);
  return rasterize_1d(doc, size ? size : doc.resolution.entries_1d, l0_mm);
}

// A 1D TF as it is; a 2D TF's slice at --gradient (the table the renderer's 2D pre-integration
// builds for that gradient node), or a refusal that says so.
TfTable1D table_tf(const PreintegrateArgs& a, std::variant<TfTable1D, TfTable2D> tf) {
  if (auto* one = std::get_if<TfTable1D>(&tf)) {
    if (a.gradient)
      throw Error("", "--gradient", "--gradient picks a slice of a 2D TF; " + a.input + " is a 1D TF");
    return std::move(*one);
  }
  const TfTable2D& two = std::get<TfTable2D>(tf);
  if (!a.gradient)
    throw Error(a.input, "",
                "is a 2D TF (" + std::to_string(two.value_bins) + " x " + std::to_string(two.gradient_bins) +
                    " nodes) and tfwb preintegrate writes 1D tables: give --gradient G (0 to 1) for the table of "
                    "its slice at gradient magnitude G, one of those the renderer stacks for a 2D TF");
  return gradient_slice(two, *a.gradient);
}

// Associated R, G, B as a colour PFM and alpha as a grey one; the file's first row is
// i_back = 0 (PFM rows run bottom to top), so both hold the table in its own order.
RgbaImage table_image(const PreintegrationTable& t) {
  const int n = static_cast<int>(t.size);
  RgbaImage image(n, n);
  for (int b = 0; b < n; ++b)
    for (int f = 0; f < n; ++f) {
      const float* e = &t.rgba[4 * t.index(static_cast<std::size_t>(f), static_cast<std::size_t>(b))];
      float* p = image.pixel(f, n - 1 - b);
      for (int c = 0; c < 4; ++c) p[c] = e[c];
    }
  return image;
}

std::string table_csv(const PreintegrationTable& t) {
  std::string out = "i_front,i_back,s_front,s_back,r,g,b,a\n";
  const double scale = static_cast<double>(t.size - 1);
  char line[256];
  for (std::size_t b = 0; b < t.size; ++b)
    for (std::size_t f = 0; f < t.size; ++f) {
      const float* e = &t.rgba[4 * t.index(f, b)];
      std::snprintf(line, sizeof line, "%zu,%zu,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", f, b, static_cast<double>(f) / scale,
                    static_cast<double>(b) / scale, e[0], e[1], e[2], e[3]);
      out += line;
    }
  return out;
}

void run_preintegrate(const PreintegrateArgs& a) {
  check_options(a);
  const std::string alpha = alpha_path(a.output);
  std::vector<OutputPath> outputs{{"-o", a.output}, {"-o", alpha}};
  if (!a.csv.empty()) outputs.push_back({"--csv", a.csv});
  check_output_paths(outputs);  // before any work, so that nothing is written on a bad one
  const double l0_mm = a.l0_mm != 0.0 ? a.l0_mm : volume_facts(a.volume).l0_mm;
  if (a.step_mm > kMaxLengthOverL0 * l0_mm)
    throw Error("", "--step", "--step is " + number(a.step_mm) + " mm; at most 1e6 times l0 (" + number(l0_mm) + " mm)");
  const PreintegrationMethod method = parse_method(a.method);
  const TfTable1D tf = table_tf(a, input_tf(a, l0_mm));

  const auto start = std::chrono::steady_clock::now();
  const PreintegrationTable table = build_preintegration_table(tf, a.step_mm, method);
  const double build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const RgbaImage image = table_image(table);
  OutputBatch batch;  // both PFMs and the CSV, or none
  batch.stage_with(a.output, [&](const std::filesystem::path& p) { write_pfm(p, image); });
  batch.stage_with(alpha, [&](const std::filesystem::path& p) { write_pfm_alpha(p, image); });
  if (!a.csv.empty()) batch.stage(a.csv, table_csv(table));
  batch.commit();
  std::cout << "wrote " << a.output << " (associated colour) and " << alpha << " (opacity)"
            << (a.csv.empty() ? "" : " and " + a.csv) << ": " << table.size << " x " << table.size << " " << a.method
            << " table, slab " << a.step_mm << " mm, l0 " << l0_mm << " mm"
            << (a.gradient ? ", gradient slice " + number(*a.gradient) : "") << ", built in " << build_ms << " ms\n";
}

}  // namespace

void add_preintegrate_command(CLI::App& app) {
  auto a = std::make_shared<PreintegrateArgs>();
  auto* cmd = app.add_subcommand("preintegrate", "Write a pre-integration table of a preset or a named TF for one "
                                                 "slab length (colour and opacity PFMs, optionally a CSV)");
  cmd->add_option("PRESET_OR_TF", a->input,
                  std::string("A preset file (tfwb or ParaView JSON) or a named TF: ") + kNamedTfs)
      ->required();
  cmd->add_option("--step", a->step_mm, "Slab length D in mm (the renderer's: smallest voxel spacing / slices per voxel)")
      ->required();
  cmd->add_option("--size", a->size, "Table nodes N along s (default: the TF's own; 2 to 4096)");
  cmd->add_option("--method", a->method, "exact | approx | reference (reference is O(N^3): small N)")->capture_default_str();
  cmd->add_option("-o,--output", a->output, "Colour PFM (associated RGB); the opacity goes to NAME_alpha.pfm")->required();
  cmd->add_option("--csv", a->csv, "CSV of every entry: i_front, i_back, s_front, s_back, r, g, b, a");
  auto* volume = cmd->add_option("--volume", a->volume, "Volume whose smallest spacing is l0 (default l0: 1 mm)");
  cmd->add_option("--l0", a->l0_mm, "The TF's reference length l0 in mm instead (default 1)")->excludes(volume);
  cmd->add_option("--gradient", a->gradient, "2D TFs: the table of the slice at this gradient magnitude (0 to 1)");
  cmd->add_option("--name", a->name, "Preset to take from a ParaView file holding several");
  cmd->callback([a] { run_preintegrate(*a); });
}

}  // namespace tfwb::app
