// tfwb preset validate | convert | bake: check a preset, move it between tfwb's format and
// ParaView's, and rasterize it into its lookup tables for inspection.
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <cmath>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "app/commands.h"
#include "app/preset_input.h"
#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/output_batch.h"
#include "classify/render_mode.h"
#include "classify/tf/optical_model.h"
#include "scene/paraview_script.h"
#include "scene/paraview_state.h"
#include "widgets/paraview_preset.h"
#include "widgets/preset_json.h"
#include "widgets/rasterize.h"

namespace tfwb::app {
namespace {

std::optional<ValueWindow> parse_window(const std::string& text) {
  if (text.empty()) return std::nullopt;
  std::stringstream in(text);
  double lo = 0.0, hi = 0.0;
  char comma = 0;
  if (!(in >> lo >> comma >> hi) || comma != ',' || !(in >> std::ws).eof() || !(hi > lo) || !std::isfinite(lo) ||
      !std::isfinite(hi))
    throw Error("", "", "--window expects LO,HI in data units with HI > LO, got '" + text + "'");
  return ValueWindow{lo, hi};
}

std::string summary(const Preset& p) {
  const TfDocument& d = p.document;
  std::ostringstream out;
  out << "  name: " << p.name << "\n";
  out << "  description: " << p.description << "\n";
  if (d.window) out << "  window: " << d.window->lo << " .. " << d.window->hi << " (data units)\n";
  else out << "  window: the volume's min .. max\n";
  out << "  1D channels:";
  for (Channel c : kAllChannels) out << " " << channel_name(c) << " " << d.channels.points(c).size();
  out << " points\n";
  std::map<std::string, int> kinds;
  for (const Widget& w : d.widgets) ++kinds[shape_name(w.shape)];
  out << "  widgets: " << d.widgets.size();
  if (!kinds.empty()) {
    out << " (";
    bool first = true;
    for (const auto& [k, n] : kinds) out << (first ? "" : ", ") << n << " " << k, first = false;
    out << ")";
  }
  out << "\n";
  if (d.paint.empty()) out << "  paint layer: none\n";
  else out << "  paint layer: " << d.paint.width << " x " << d.paint.height << "\n";
  out << "  tables: 1D " << d.resolution.entries_1d << ", 2D " << d.resolution.value_bins << " x "
      << d.resolution.gradient_bins << "; faux shading " << (d.faux_shading ? "on" : "off") << "\n";
  out << "  render: " << mode_name(d.render.mode) << ", " << d.render.slices_per_voxel
      << " slices per voxel, shading " << (d.render.shading ? "on" : "off")
      << (d.render.shading && !d.render.surface_scalar ? " without the surface scalar" : "") << ", lighting "
      << lighting_name(d.render.lighting) << "\n";
  return out.str();
}

// ---- validate -----------------------------------------------------------------------------
void validate(const std::string& path) {
  const std::string text = read_text(path);
  if (detect_format(text, path) == PresetFormat::Tfwb) {
    const Preset p = preset_from_json(text, path);
    std::cout << path << ": valid tfwb preset (version " << kPresetVersion << ")\n" << summary(p);
    return;
  }
  // A ParaView file: every preset in it must import.
  ParaViewImportOptions options;
  const ParaViewImport first = import_paraview_preset(text, path, options);
  std::cout << path << ": valid ParaView preset file with " << first.available.size() << " preset"
            << (first.available.size() == 1 ? "" : "s") << "\n";
  for (std::size_t i = 0; i < first.available.size(); ++i) {
    options.name = first.available[i];
    const ParaViewImport one = i == 0 ? first : import_paraview_preset(text, path, options);
    const TfDocument& d = one.preset.document;
    std::cout << "  '" << one.available[i] << "': range " << d.window->lo << " .. " << d.window->hi << ", "
              << d.channels.color.size() << " colour and " << d.channels.opacity.size()
              << " opacity points as tfwb channels\n";
  }
}

// ---- convert ------------------------------------------------------------------------------
struct ConvertArgs {
  std::string input, output, to, name, volume, window, array = "scalars";
  bool rescale = false;
  double unit_distance_mm = 1.0;
};

// The 2D part (2D widgets or paint) goes beside the preset as OUT's name with .pvsm.
bool has_2d_part(const TfDocument& doc) {
  return !doc.paint.empty() || std::any_of(doc.widgets.begin(), doc.widgets.end(), [](const Widget& w) { return !is_1d(w.shape); });
}

std::string paraview_state_path(const std::string& output) {
  std::filesystem::path state(output);
  state.replace_extension(".pvsm");
  if (state == std::filesystem::path(output)) throw Error(output, "", "the ParaView preset is JSON: name it .json, not .pvsm");
  return state.string();
}

// ParaView's state for the document's 2D table: the exported preset's 1D functions, and the
// table as the boxes `tfwb export paraview` draws, their opacity at ParaView's unit distance,
// over the gradient axis that export's render.py sets (a quarter of the data range per voxel
// of the mean spacing, where VTK's GPU mapper stops looking the 2D table up).
ParaViewTfState paraview_2d_state(const TfDocument& doc, const nlohmann::json& preset_1d, const VolumeFacts& vol,
                                  const ConvertArgs& a) {
  const ValueWindow window = doc.window ? *doc.window : vol.window.value_or(ValueWindow{0.0, 1.0});
  const TfTable2D table = rasterize_2d(doc, doc.resolution.value_bins, doc.resolution.gradient_bins, vol.l0_mm);
  ParaViewBoxes boxes = paraview_boxes(table, window, vol.gradient_max > 0.0 ? vol.gradient_max : 1.0);
  print_notes(boxes.notes);
  for (std::size_t k = 7; k < boxes.values.size(); k += 8)
    boxes.values[k] = corrected_alpha(boxes.values[k], vol.l0_mm, a.unit_distance_mm);
  ParaViewTfState state;
  state.array = a.array;
  state.rgb_points = preset_1d.at("RGBPoints").get<std::vector<double>>();
  state.opacity_points = preset_1d.at("Points").get<std::vector<double>>();
  state.boxes = std::move(boxes.values);
  const ValueWindow data = vol.window.value_or(window);
  state.range = {window.lo, window.hi, 0.0, 0.25 * (data.hi - data.lo) / vol.mean_spacing_mm};
  return state;
}

void convert(const ConvertArgs& a) {
  const std::string text = read_text(a.input);
  const PresetFormat from = detect_format(text, a.input);
  PresetFormat to = from == PresetFormat::Tfwb ? PresetFormat::Paraview : PresetFormat::Tfwb;
  if (!a.to.empty()) to = a.to == "paraview" ? PresetFormat::Paraview : PresetFormat::Tfwb;
  const std::optional<ValueWindow> window = parse_window(a.window);
  if (!a.name.empty() && from != PresetFormat::Paraview)
    throw Error(a.input, "", "--name picks a preset from a ParaView file; this is a tfwb preset");
  const VolumeFacts vol = volume_facts(a.volume);

  Preset preset;
  if (from == PresetFormat::Tfwb) {
    preset = preset_from_json(text, a.input);
  } else {
    ParaViewImportOptions o;
    o.name = a.name;
    o.window = window;
    o.rescale = a.rescale;
    if (a.rescale && !o.window) o.window = vol.window;
    if (a.rescale && !o.window) throw Error("", "", "--rescale needs --window LO,HI or --volume");
    o.l0_mm = vol.l0_mm;
    o.unit_distance_mm = a.unit_distance_mm;
    ParaViewImport imported = import_paraview_preset(text, a.input, o);
    std::cerr << "tfwb: imported ParaView preset '" << imported.available[imported.index] << "' ("
              << imported.index + 1 << " of " << imported.available.size() << " in " << a.input << ")\n";
    print_notes(imported.notes);
    preset = std::move(imported.preset);
  }

  if (to == PresetFormat::Tfwb) {
    if (window && from == PresetFormat::Tfwb) preset.document.window = window;
    save_preset(a.output, preset);
    std::cerr << "tfwb: wrote tfwb preset " << a.output << "\n";
    return;
  }
  ParaViewExportOptions o;
  o.window = window ? window : vol.window;
  if (window) preset.document.window = window;
  o.l0_mm = vol.l0_mm;
  o.unit_distance_mm = a.unit_distance_mm;
  const ParaViewExport exported = export_paraview_preset(preset, o);
  print_notes(exported.notes);
  OutputBatch batch;  // the preset and its 2D state together, or neither
  batch.stage(a.output, exported.text);
  const bool has_2d = has_2d_part(preset.document);
  const std::string state_path = has_2d ? paraview_state_path(a.output) : std::string();
  if (has_2d && a.volume.empty())
    print_notes({"the 2D part needs --volume (ParaView's 2D TF is over the volume's gradient magnitude, in its data "
                 "units per mm): no " + state_path + " written"});
  else if (has_2d)
    print_notes({"the JSON preset holds the 1D part; the 2D part goes into " + state_path});
  std::size_t boxes = 0;
  if (has_2d && !a.volume.empty()) {
    const ParaViewTfState state = paraview_2d_state(preset.document, nlohmann::json::parse(exported.text).at(0),
                                                    volume_facts(a.volume, true), a);
    boxes = state.boxes.size() / 8;
    batch.stage(state_path, paraview_tf_state_text(state));
  }
  batch.commit();
  std::cerr << "tfwb: wrote ParaView preset " << a.output << "\n";
  if (has_2d && !a.volume.empty())
    std::cerr << "tfwb: wrote ParaView state " << state_path << " (the 2D TF as " << boxes
              << " TransferFunction2D boxes for the array '" << a.array << "'; File > Load State, then colour by '"
              << a.array << "', Volume, Scalar Opacity Unit Distance " << a.unit_distance_mm << ")\n";
}

// ---- bake ---------------------------------------------------------------------------------
struct BakeArgs {
  std::string input, image, csv, volume, name;
};

std::uint8_t to_byte(double v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0, 1.0) * 255.0 + 0.5); }

// Colour composited over a grey checkerboard by its opacity (for l0), so that both show.
cv::Vec3b over_checker(const TfSample& e, int x, int y) {
  const double checker = ((x / 8 + y / 8) % 2) ? 0.55 : 0.8;
  const double a = std::clamp<double>(e.alpha, 0.0, 1.0);
  // OpenCV stores BGR.
  return {to_byte(e.color[2] * a + checker * (1 - a)), to_byte(e.color[1] * a + checker * (1 - a)),
          to_byte(e.color[0] * a + checker * (1 - a))};
}

// Left: the 2D table as colour over a checkerboard; right: its opacity as grey; g grows upwards.
// Below them the 1D table the same way. Every table cell is `zoom` pixels.
cv::Mat tables_image(const TfTable1D& t1, const TfTable2D& t2) {
  const int zoom = std::max(1, 512 / static_cast<int>(std::max(t2.value_bins, t1.size())));
  const int w2 = static_cast<int>(t2.value_bins) * zoom, h2 = static_cast<int>(t2.gradient_bins) * zoom;
  const int w1 = static_cast<int>(t1.size()) * zoom, h1 = 48, gap = 8;
  const int width = 2 * std::max(w1, w2) + gap, height = h2 + gap + h1;
  cv::Mat image(height, width, CV_8UC3, cv::Scalar(40, 40, 40));
  for (int y = 0; y < h2; ++y)
    for (int x = 0; x < w2; ++x) {
      const TfSample& e = t2.at(static_cast<std::size_t>(x / zoom), t2.gradient_bins - 1 - static_cast<std::size_t>(y / zoom));
      image.at<cv::Vec3b>(y, x) = over_checker(e, x, y);
      const std::uint8_t a = to_byte(e.alpha);
      image.at<cv::Vec3b>(y, x + std::max(w1, w2) + gap) = {a, a, a};
    }
  for (int y = 0; y < h1; ++y)
    for (int x = 0; x < w1; ++x) {
      const TfSample& e = t1.entries[static_cast<std::size_t>(x / zoom)];
      image.at<cv::Vec3b>(h2 + gap + y, x) = over_checker(e, x, y);
      const std::uint8_t a = to_byte(e.alpha);
      image.at<cv::Vec3b>(h2 + gap + y, x + std::max(w1, w2) + gap) = {a, a, a};
    }
  return image;
}

std::string tables_csv(const TfTable1D& t1, const TfTable2D& t2, const std::optional<ValueWindow>& window) {
  std::string out = "table,i,j,s,value,g,red,green,blue,alpha,indirect_red,indirect_green,indirect_blue,shading\n";
  char line[512];
  auto row = [&](const char* table, std::size_t i, const std::string& j, double s, const std::string& g, const TfSample& e) {
    std::string value;
    if (window) {
      char v[64];
      std::snprintf(v, sizeof v, "%.9g", window->lo + s * (window->hi - window->lo));
      value = v;
    }
    std::snprintf(line, sizeof line, "%s,%zu,%s,%.9g,%s,%s,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", table, i,
                  j.c_str(), s, value.c_str(), g.c_str(), e.color[0], e.color[1], e.color[2], e.alpha, e.indirect[0],
                  e.indirect[1], e.indirect[2], e.shading);
    out += line;
  };
  for (std::size_t i = 0; i < t1.size(); ++i) row("1d", i, "", double(i) / double(t1.size() - 1), "", t1.entries[i]);
  for (std::size_t j = 0; j < t2.gradient_bins; ++j) {
    char g[64];
    std::snprintf(g, sizeof g, "%.9g", double(j) / double(t2.gradient_bins - 1));
    for (std::size_t i = 0; i < t2.value_bins; ++i)
      row("2d", i, std::to_string(j), double(i) / double(t2.value_bins - 1), g, t2.at(i, j));
  }
  return out;
}

void bake(const BakeArgs& a) {
  if (a.image.size() < 4 || a.image.substr(a.image.size() - 4) != ".png")
    throw Error(a.image, "", "the tables image must be a .png file");
  std::vector<OutputPath> outputs{{"-o", a.image}};
  if (!a.csv.empty()) outputs.push_back({"--csv", a.csv});
  check_output_paths(outputs);  // before anything is written, so that a bad --csv leaves -o's file alone
  const VolumeFacts vol = volume_facts(a.volume);
  ParaViewImportOptions o;
  o.name = a.name;
  o.l0_mm = vol.l0_mm;
  const Preset preset = read_any_preset(a.input, o);
  const TfDocument& doc = preset.document;
  const std::optional<ValueWindow> window = doc.window ? doc.window : vol.window;
  const TfTable1D t1 = rasterize_1d(doc, doc.resolution.entries_1d, vol.l0_mm);
  const TfTable2D t2 = rasterize_2d(doc, doc.resolution.value_bins, doc.resolution.gradient_bins, vol.l0_mm);
  // Everything is encoded before anything is written.
  std::vector<std::uint8_t> png;
  if (!cv::imencode(".png", tables_image(t1, t2), png)) throw Error(a.image, "", "PNG encoding failed");
  const std::string csv = a.csv.empty() ? std::string() : tables_csv(t1, t2, window);
  OutputBatch batch;  // -o and --csv together, or neither (an existing -o file is kept)
  batch.stage(a.image, std::span(reinterpret_cast<const std::byte*>(png.data()), png.size()));
  if (!a.csv.empty()) batch.stage(a.csv, csv);
  batch.commit();
  std::cerr << "tfwb: wrote " << a.image << (a.csv.empty() ? "" : " and " + a.csv) << " (1D " << t1.size()
            << " entries, 2D " << t2.value_bins << " x " << t2.gradient_bins << ", l0 " << vol.l0_mm << " mm)\n";
}

}  // namespace

void add_preset_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("preset", "Validate, convert (tfwb <-> ParaView) and bake transfer-function presets");
  cmd->require_subcommand(1);

  auto path = std::make_shared<std::string>();
  auto* v = cmd->add_subcommand("validate", "Check a preset (tfwb or ParaView) and print a summary; non-zero exit if invalid");
  v->add_option("FILE", *path, "Preset file")->required();
  v->callback([path] { validate(*path); });

  auto c = std::make_shared<ConvertArgs>();
  auto* conv = cmd->add_subcommand("convert", "Convert between tfwb presets and ParaView colour-map presets "
                                              "(the input format is detected from its content)");
  conv->add_option("IN", c->input, "Input preset file")->required();
  conv->add_option("OUT", c->output, "Output file (written only when everything succeeded)")->required();
  conv->add_option("--to", c->to, "Output format (default: the other one)")->check(CLI::IsMember({"paraview", "tfwb"}));
  conv->add_option("--name", c->name, "Preset to take from a ParaView file holding several (default: the first)");
  conv->add_option("--volume", c->volume, "Volume whose smallest spacing is tfwb's l0 for the opacity mapping "
                                          "(and whose min..max is the window where one is needed)");
  conv->add_option("--window", c->window, "Value window LO,HI in data units for the converted preset");
  conv->add_flag("--rescale", c->rescale, "ParaView import: stretch the preset's range onto the window "
                                          "(--window or the volume's min..max), as ParaView does when applying it");
  conv->add_option("--unit-distance", c->unit_distance_mm, "ParaView's ScalarOpacityUnitDistance in mm (default 1)")
      ->check(CLI::PositiveNumber);
  conv->add_option("--array", c->array, "ParaView export of a 2D TF (with --volume): the point-data array its "
                                        "functions are registered for in OUT.pvsm (default: scalars, the array of the "
                                        ".vti files tfwb writes)");
  conv->callback([c] { convert(*c); });

  auto b = std::make_shared<BakeArgs>();
  auto* bk = cmd->add_subcommand("bake", "Rasterize a preset's 1D and 2D tables into an image (colour over a "
                                         "checkerboard | opacity) and optionally a CSV of every entry");
  bk->add_option("FILE", b->input, "Preset file (tfwb or ParaView)")->required();
  bk->add_option("-o,--output", b->image, "Tables image (.png)")->required();
  bk->add_option("--csv", b->csv, "CSV of every table entry");
  bk->add_option("--volume", b->volume, "Volume giving l0 (smallest spacing) and the window when the preset has none");
  bk->add_option("--name", b->name, "Preset to take from a ParaView file holding several");
  bk->callback([b] { bake(*b); });
}

}  // namespace tfwb::app
