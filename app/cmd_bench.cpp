// tfwb bench render: frame time against error for every scene of scene/bench_scenes.h, each mode
// (preclass, post, preint; shaded and not) and a range of slice rates. Writes the measurements as
// CSV, a log-log plot and a montage into the output folder. A measurement, not a test.
#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "app/cli_parse.h"
#include "app/commands.h"
#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/preintegration/preintegration_integrals.h"
#include "classify/preintegration/preintegration_table.h"
#include "classify/reconstruction_filter.h"
#include "classify/render_mode.h"
#include "render/gl/gl_context.h"
#include "render/reference/reference_integrator.h"
#include "render/slicer/slice_renderer.h"
#include "scene/analytic_field.h"
#include "scene/bench_report.h"
#include "scene/bench_scenes.h"
#include "scene/progress.h"
#include "scene/timed_frame.h"

namespace tfwb::app {
namespace {

struct BenchArgs {
  std::string scenes = "all";
  std::string modes = "preclass,post,preint";
  std::string shading = "both";
  std::string rates = "0.25,0.5,1,2,4,8";
  std::string filters = "trilinear";
  bool analytic = false;  // also measure against the image of a synthetic volume's analytic field
  int frames = 5;
  std::string size = "256x256";
  double reference_step = 1.0 / 16.0;
  double reference_tolerance = 1e-6;  // per pixel; 0: fixed sub-steps
  std::string data_dir;
  std::string presets_dir = TFWB_PRESETS_DIR;
  std::string output;
};

double elapsed_ms(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - since).count();
}

std::filesystem::path default_data_dir() {
  const char* env = std::getenv("TFWB_DATA_DIR");
  return env && *env ? env : TFWB_SHARED_DATA_DIR;
}

// What tfwb render's preint reads for the slabs of `settings` (scene/document_scene.h's default
// sources): a 1D TF's table for the sample spacing, a 2D TF's integrals.
PreintegrationTexture preintegration_for(const BenchScene& scene, const FrameSettings& settings) {
  if (scene.tf_2d) return PreintegrationTexture::from_integrals(build_preintegration_integrals(*scene.tf_2d, false));
  const double length = sample_spacing_mm(settings, scene.field.extent_mm(), scene.field.spacing_mm);
  return PreintegrationTexture::from_table(build_preintegration_table(*scene.tf_1d, length));
}

struct Plan {
  std::vector<std::string> scenes;
  std::vector<RenderMode> modes;
  std::vector<bool> shadings;
  std::vector<double> rates;
  std::vector<ReconstructionFilter> filters;
  int width = 0, height = 0;
};

Plan make_plan(const BenchArgs& a) {
  Plan p;
  if (a.scenes == "all")
    for (const auto& spec : bench_scene_specs()) p.scenes.push_back(spec.name);
  else
    p.scenes = split_list(a.scenes, "--scenes");
  const auto& specs = bench_scene_specs();
  for (const std::string& name : p.scenes)
    if (std::none_of(specs.begin(), specs.end(), [&](const BenchSceneSpec& s) { return s.name == name; }))
      load_bench_scene(name, {}, {});  // throws the error that lists the scenes
  for (const std::string& name : split_list(a.modes, "--modes")) {
    const auto mode = parse_mode(name);
    if (!mode || !classifies(*mode))
      throw Error("", "--modes", "--modes takes " + mode_names("and", classifies) + ", got '" + name + "'");
    p.modes.push_back(*mode);
  }
  if (a.shading == "both") p.shadings = {false, true};
  else if (a.shading == "off") p.shadings = {false};
  else if (a.shading == "on") p.shadings = {true};
  else throw Error("", "--shading", "--shading expects off, on or both, got '" + a.shading + "'");
  for (const std::string& name : split_list(a.filters, "--filters")) {
    const auto filter = parse_filter(name);
    if (!filter) throw Error("", "--filters", "--filters takes " + filter_list(", ") + ", got '" + name + "'");
    p.filters.push_back(*filter);
  }
  p.rates = parse_positive_numbers(a.rates, "--rates");
  for (double r : p.rates)
    if (r > 64.0) throw Error("", "--rates", "slice rates must be at most 64 per voxel");
  std::tie(p.width, p.height) = parse_size(a.size);
  if (a.frames < 1) throw Error("", "--frames", "--frames must be at least 1");
  if (!(a.reference_step > 0.0 && a.reference_step <= 1.0))
    throw Error("", "--reference-step", "--reference-step must be in (0, 1] voxels");
  if (!(a.reference_tolerance >= 0.0 && a.reference_tolerance <= 1e-2))
    throw Error("", "--reference-tolerance", "--reference-tolerance must be in [0, 0.01] (0: fixed sub-steps)");
  return p;
}

void print_row(const BenchRow& r) {
  std::printf("%-11s %-8s %-6s %-11s %5g %6d %9.2f %9.3g %9.3g %7.2f", r.scene.c_str(), r.mode.c_str(),
              r.shading ? "shaded" : "-", r.filter.c_str(), r.slices_per_voxel, r.slices, r.frame_ms, r.rmse, r.max_abs,
              r.psnr_db);
  if (r.rmse_analytic >= 0.0) std::printf(" %9.3g", r.rmse_analytic);
  std::printf("\n");
  std::fflush(stdout);
}

// What a frame is measured against: the trilinear reference of its shading, and the analytic
// field's image where there is one.
struct Truths {
  const RgbaImage& reference;
  double reference_ms = 0.0;
  const RgbaImage* analytic = nullptr;
};

// The frames of `s` (mode, shading, filter) at each of the plan's rates: timed, measured and
// printed; `keep(rate, image)` sees each rate's image.
template <class Keep>
void measure_rates(const BenchScene& scene, SliceRenderer& renderer, FrameSettings s, const Plan& plan, int frames,
                   const Truths& truth, std::vector<BenchRow>& rows, Keep keep) {
  SceneData data = scene.scene_data();
  std::optional<PreintegrationTexture> table;
  double table_ms = 0.0;
  if (s.mode == RenderMode::Preint) {  // load_scene needs a table; the right one comes per rate
    s.slices_per_voxel = plan.rates.front();
    const auto start = std::chrono::steady_clock::now();
    table = preintegration_for(scene, s);
    table_ms = elapsed_ms(start);
    data.preintegration = &*table;
  }
  load_scene(renderer, data, s);
  for (std::size_t ri = 0; ri < plan.rates.size(); ++ri) {
    s.slices_per_voxel = plan.rates[ri];
    if (s.mode == RenderMode::Preint && ri > 0) {
      const auto start = std::chrono::steady_clock::now();
      table = preintegration_for(scene, s);
      table_ms = elapsed_ms(start);
      renderer.set_preintegration(*table);
    }
    const TimedFrame timed = draw_timed(renderer, s, frames);  // the first draw compiles the variant, untimed
    const RgbaImage& image = timed.image;
    const ImageError e = compare_images(image, truth.reference);
    BenchRow r{.scene = scene.name, .mode = mode_name(s.mode), .shading = s.shading, .slices_per_voxel = s.slices_per_voxel,
               .slices = timed.info.slice_count, .frame_ms = timed.frame_ms, .frames = frames, .table_ms = table_ms,
               .filter = filter_name(s.filter), .rmse = e.rmse, .max_abs = e.max_abs, .psnr_db = e.psnr_db,
               .reference_ms = truth.reference_ms};
    if (truth.analytic) r.rmse_analytic = compare_images(image, *truth.analytic).rmse;
    print_row(r);
    rows.push_back(r);
    keep(s.slices_per_voxel, image);
  }
}

void run_bench(const BenchArgs& args) {
  const Plan plan = make_plan(args);
  const std::filesystem::path out_dir = args.output;
  const std::filesystem::path data_dir = args.data_dir.empty() ? default_data_dir() : std::filesystem::path(args.data_dir);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec || !std::filesystem::is_directory(out_dir))
    throw Error(out_dir.string(), "", "cannot create the output folder: " + ec.message());

  const auto context = create_osmesa_context();
  const GlContextInfo gl = context->info();
  std::cout << "tfwb bench render: " << plan.width << "x" << plan.height << ", median of " << args.frames
            << " frames (glFinish), reference step " << args.reference_step << " voxel, tolerance "
            << args.reference_tolerance << "; GL " << gl.renderer << "\n"
            << "scene       mode     shade  filter       rate slices  frame_ms      rmse   max_abs    psnr"
            << (args.analytic ? "  analytic" : "") << "\n";
  std::vector<BenchRow> rows;
  std::vector<MontageRow> montage;
  const double low_rate = *std::min_element(plan.rates.begin(), plan.rates.end());
  for (const std::string& name : plan.scenes) {
    std::unique_ptr<BenchScene> scene;
    try {
      ProgressLine progress("loading " + name);
      scene = load_bench_scene(name, data_dir, args.presets_dir);
    } catch (const Error& e) {
      if (args.scenes != "all") throw;
      std::cerr << "tfwb: note: skipping scene " << name << ": " << e.what() << "\n";
      continue;
    }
    FrameSettings base;
    base.camera = scene->camera;
    base.width = plan.width;
    base.height = plan.height;

    // The truth of each shading variant: the post-classified integral, converged.
    std::map<bool, RgbaImage> reference;
    std::map<bool, double> reference_ms;
    std::map<bool, RgbaImage> analytic;  // the analytic field's image, where the scene has one
    for (const bool shading : plan.shadings) {
      FrameSettings s = base;
      s.mode = RenderMode::Post;
      s.shading = shading;
      ProgressLine progress("reference " + name + (shading ? " shaded" : ""));
      const auto start = std::chrono::steady_clock::now();
      reference[shading] = render_reference(scene->scene_data(), s,
                                            {.step_voxels = args.reference_step, .tolerance = args.reference_tolerance,
                                             .progress = progress.callback()});
      reference_ms[shading] = elapsed_ms(start);
      if (args.analytic && has_analytic_field(scene->volume_name)) {
        ProgressLine analytic_progress("analytic image " + name + (shading ? " shaded" : ""));
        ReferenceOptions options{.step_voxels = args.reference_step, .tolerance = args.reference_tolerance,
                                 .progress = analytic_progress.callback()};
        options.analytic = analytic_s(scene->volume_name, scene->field.view_window);
        analytic[shading] = render_reference(scene->scene_data(), s, options);
      }
    }

    MontageRow row{.title = name + ": " + scene->description, .tiles = {}};
    const bool montage_shading = plan.shadings.front();
    row.tiles.push_back({"reference", reference[montage_shading]});
    if (analytic.count(montage_shading)) row.tiles.push_back({"analytic field", analytic[montage_shading]});
    std::map<std::tuple<ReconstructionFilter, RenderMode, double>, RgbaImage> montage_images;
    SliceRenderer renderer(*context);
    for (const ReconstructionFilter filter : plan.filters) {
      scene->with_filter(filter);
      for (const RenderMode mode : plan.modes)
        for (const bool shading : plan.shadings) {
          FrameSettings s = base;
          s.mode = mode;
          s.shading = shading;
          s.filter = filter;
          const Truths truth{reference[shading], reference_ms[shading], analytic.count(shading) ? &analytic[shading] : nullptr};
          measure_rates(*scene, renderer, s, plan, args.frames, truth, rows, [&](double rate, const RgbaImage& image) {
            if (shading == montage_shading && (rate == 1.0 || rate == low_rate)) montage_images[{filter, mode, rate}] = image;
          });
        }
    }
    std::vector<double> montage_rates{1.0};
    if (low_rate != 1.0) montage_rates.push_back(low_rate);
    for (const double rate : montage_rates)
      for (const ReconstructionFilter filter : plan.filters)
        for (const RenderMode mode : plan.modes) {
          const auto it = montage_images.find({filter, mode, rate});
          if (it == montage_images.end()) continue;
          char text[64];
          std::snprintf(text, sizeof text, "%s %g/voxel%s%s", mode_name(mode), rate, is_cubic(filter) ? " " : "",
                        is_cubic(filter) ? filter_name(filter) : "");
          row.tiles.push_back({text, it->second});
        }
    montage.push_back(std::move(row));
    std::cout << "reference " << name << ": " << reference_ms[plan.shadings.front()] << " ms\n";
  }
  if (rows.empty()) throw Error("", "--scenes", "no scene could be measured");
  write_file_atomic(out_dir / "render_bench.csv", bench_csv(rows));
  write_error_plot(out_dir / "render_bench_plot.png", rows);
  write_montage(out_dir / "render_bench_montage.jpg", montage);
  std::cout << "wrote " << (out_dir / "render_bench.csv").string() << ", " << (out_dir / "render_bench_plot.png").string()
            << " and " << (out_dir / "render_bench_montage.jpg").string() << "\n";
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto* bench = app.add_subcommand("bench", "Measurements (not tests): frame time against error");
  bench->require_subcommand(1);
  auto args = std::make_shared<BenchArgs>();
  auto* cmd = bench->add_subcommand("render", "Slice renderer: frame time and error against the CPU reference, per "
                                              "scene, mode and slice rate; CSV, plot and montage");
  std::string names;
  for (const auto& s : bench_scene_specs()) names += (names.empty() ? "" : ", ") + s.name;
  cmd->add_option("--scenes", args->scenes, "all, or a comma-separated list of: " + names)->capture_default_str();
  cmd->add_option("--modes", args->modes, "Comma-separated modes: " + mode_list(", ", ", ", classifies))
      ->capture_default_str();
  cmd->add_option("--shading", args->shading, "off | on | both")->capture_default_str();
  cmd->add_option("--rates", args->rates, "Slice rates (slices per voxel), comma-separated")->capture_default_str();
  cmd->add_option("--filters", args->filters, "Comma-separated reconstruction filters: " + filter_list(", "))
      ->capture_default_str();
  cmd->add_flag("--analytic", args->analytic,
                "Also measure each frame against the image of the analytic field the synthetic scenes sample "
                "(the rmse column stays against the trilinear reference)");
  cmd->add_option("--frames", args->frames, "Frames per measurement (the median is reported)")->capture_default_str();
  cmd->add_option("--size", args->size, "Image size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--reference-step", args->reference_step, "Reference sub-step in voxels")->capture_default_str();
  cmd->add_option("--reference-tolerance", args->reference_tolerance,
                  "The reference's error per pixel it refines its sub-steps to; 0: fixed sub-steps (fast, h^2)")
      ->capture_default_str();
  cmd->add_option("--data-dir", args->data_dir, "Folder of the shared volumes (default: $TFWB_DATA_DIR or ../shared/data)");
  cmd->add_option("--presets-dir", args->presets_dir, "Folder of the shipped presets")->capture_default_str();
  cmd->add_option("-o,--output", args->output, "Output folder for render_bench.csv, _plot.png, _montage.png")->required();
  cmd->callback([args] { run_bench(*args); });
  add_bench_preint_command(*bench);
  add_bench_gallery_command(*bench);
}

}  // namespace tfwb::app
