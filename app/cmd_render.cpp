// tfwb render: one image of a volume with the slice renderer (or the CPU reference), written as
// PNG (and PFM); --error-vs-reference measures it against the reference; --turntable N writes N
// frames around the volume (scene/turntable.h).
#include <algorithm>
#include <cmath>
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <variant>
#include <vector>

#include "app/camera_args.h"
#include "app/clip_args.h"
#include "app/cli_parse.h"
#include "app/commands.h"
#include "app/lighting_args.h"
#include "app/named_tf.h"
#include "app/reference_args.h"
#include "app/volume_args.h"
#include "app/y_volume_args.h"
#include "classify/analysis/volume_analysis.h"
#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/output_batch.h"
#include "classify/render_mode.h"
#include "classify/tf/tf_builders.h"
#include "render/gl/gl_context.h"
#include "render/gl/gl_error.h"
#include "render/image/image_io.h"
#include "render/reference/reference_integrator.h"
#include "render/slicer/gradient_source.h"
#include "render/slicer/slice_renderer.h"
#include "scene/bench_scenes.h"
#include "scene/document_scene.h"
#include "scene/error_target.h"
#include "scene/progress.h"
#include "scene/progressive_render.h"
#include "scene/scene_export.h"
#include "scene/timed_frame.h"
#include "scene/turntable.h"
#include "widgets/preset_json.h"

namespace tfwb::app {
namespace {

struct RenderArgs {
  VolumeArgs volume;
  YVolumeArgs y_volume;  // a 2D TF's y axis (docs/multivariate.md)
  std::string mode = "post";
  bool shade = false;
  bool surface_scalar = true;
  double slices_per_voxel = 1.0;
  int slices = 0;
  std::string samples_per_slab = "auto";
  std::string preint_source = "auto";
  std::string gradients = "auto";
  bool timings = false;
  CameraArgs camera;
  ClipArgs clip;
  std::string background = "0,0,0";
  std::string output;
  int bit_depth = 8;
  std::string float_output;
  ReferenceArgs ref;
  std::string filter = "trilinear";
  double iso = 0.5;
  int frames = 5;
  std::string tf = "default";
  std::string preset;
  LightingArgs lighting;
  std::string backend = "auto";
  std::string skipping = "auto";
  bool early_termination = false;
  bool progressive = false;
  double max_error = 0.0;  // with --max-error given: choose mode and rate for this estimated RMSE
  std::string export_scene;    // folder for a peer renderer's copy of the scene (scene/scene_export.h)
  std::string reference_from;  // an export whose reference replaces the integration
  int turntable = 0;           // > 0: this many frames around the volume, -o a pattern or a video
  double fps = 25.0;
  std::string codec;
  std::set<std::string> given;  // options set on the command line (they override the preset's)
};

// --max-error: the cheapest of post and preint (or the mode given) at the slice rate whose
// estimated error meets the target (scene/error_target.h), reported on stdout.
FrameSettings choose_mode_and_rate(DocumentScene& scene, SliceRenderer& renderer, const FrameSettings& settings,
                                   const RenderArgs& a) {
  ErrorTarget target{.max_rmse = a.max_error, .frames = a.frames};
  if (a.given.count("--mode") > 0) target.modes = {settings.mode};
  const ErrorTargetChoice choice = choose_for_error(scene, renderer, settings, target);
  std::cout << "max error " << a.max_error << " (estimated RMSE, premultiplied RGBA):";
  for (const ErrorTargetRun& run : choice.runs)
    if (run.frame_ms > 0.0)
      std::cout << " " << mode_name(run.mode) << " needs " << run.slices_per_voxel << " samples/voxel (estimate "
                << run.estimated_rmse << ", " << run.frame_ms << " ms);";
  std::cout << " chose " << mode_name(choice.chosen.mode) << " at " << choice.chosen.slices_per_voxel
            << " samples/voxel, estimated RMSE " << choice.chosen.estimated_rmse << "\n";
  return choice.settings;
}

// A preset brings its TF, value window and render settings; options given on the command line
// win over the preset's settings.
std::optional<Preset> apply_preset(RenderArgs& a) {
  if (a.preset.empty()) return std::nullopt;
  std::optional<Preset> preset = load_preset(a.preset);
  const auto& r = preset->document.render;
  const auto given = [&](const char* option) { return a.given.count(option) > 0; };
  if (!given("--mode")) a.mode = mode_name(r.mode);
  if (!given("--shade")) a.shade = r.shading;
  if (!given("--surface-scalar")) a.surface_scalar = r.surface_scalar;
  if (!given("--slices-per-voxel") && !given("--slices")) a.slices_per_voxel = r.slices_per_voxel;
  if (!given("--iso")) a.iso = r.iso_value;
  if (!given("--filter")) a.filter = filter_name(r.filter);
  if (!given("--background")) {
    std::ostringstream bg;
    bg << r.background[0] << "," << r.background[1] << "," << r.background[2];
    a.background = bg.str();
  }
  return preset;
}

void set_mode_and_lighting(const RenderArgs& a, const std::optional<Preset>& preset, FrameSettings& settings) {
  const auto mode = parse_mode(a.mode);
  if (!mode) throw Error("", "--mode", "unknown mode '" + a.mode + "'; use " + mode_names());
  settings.mode = *mode;
  settings.shading = a.shade;
  settings.surface_scalar = a.surface_scalar;
  // The lighting: the preset's, then the options given here.
  if (preset) apply_render_lighting(preset->document.render, settings);
  apply_lighting_args(a.lighting, settings);
  if (settings.global_light.enabled() && !lightable(settings.mode)) {
    if (a.lighting.given.count("--lighting") > 0)
      throw Error("", "--lighting", std::string("--lighting ") + lighting_model_name(settings.global_light.model) +
                                        " works with --mode " + mode_names("or", lightable) + ", not " +
                                        mode_name(settings.mode));
    std::cerr << "tfwb: note: " << a.preset << " asks for " << lighting_model_name(settings.global_light.model)
              << " lighting, which works in the " << mode_names("and", lightable) << " modes; rendering "
              << mode_name(settings.mode) << " unlit\n";
    settings.global_light.model = LightingModel::None;
  }
}

void set_sampling(const RenderArgs& a, FrameSettings& settings) {
  if (a.slices < 0) throw Error("", "--slices", "--slices must be positive");
  if (!(a.slices_per_voxel > 0.0) || a.slices_per_voxel > 64.0)
    throw Error("", "--slices-per-voxel", "--slices-per-voxel must be in (0, 64]");
  settings.slices_per_voxel = a.slices_per_voxel;
  settings.slice_count = a.slices;
  settings.samples_per_slab = parse_samples_per_slab(a.samples_per_slab);
  if (!(a.iso >= 0.0 && a.iso <= 1.0)) throw Error("", "--iso", "--iso expects a value s in [0, 1]");
  settings.iso_value = a.iso;
  const std::optional<ReconstructionFilter> filter = parse_filter(a.filter);
  if (!filter) throw Error("", "--filter", "--filter expects " + filter_list(", ") + ", got '" + a.filter + "'");
  settings.filter = *filter;
}

// What the options say besides the frame settings, checked in the order the options are listed.
struct RenderChoices {
  Rgbf background{};
  HeadlessBackend backend{};
  PreintegrationSources sources;  // auto: document_scene.h
  GradientSource gradients = GradientSource::Auto;
};

RenderChoices render_choices(const RenderArgs& a, FrameSettings& settings) {
  RenderChoices choices;
  a.ref.check();
  choices.background = parse_background(a.background);
  if (a.frames < 1) throw Error("", "--frames", "--frames must be at least 1");
  if (a.given.count("--max-error") > 0 && !(a.max_error > 0.0 && std::isfinite(a.max_error)))
    throw Error("", "--max-error", "--max-error expects a positive RMSE, got " + std::to_string(a.max_error));

  const auto backend = parse_headless_backend(a.backend);
  if (!backend) throw Error("", "--backend", "--backend expects osmesa, egl or auto, got '" + a.backend + "'");
  choices.backend = *backend;
  const auto skipping = parse_skipping(a.skipping);
  if (!skipping) throw Error("", "--skipping", "--skipping expects auto, on or off, got '" + a.skipping + "'");
  settings.skipping = *skipping;
  settings.early_termination.enabled = a.early_termination;
  if (!is_named_tf(a.tf)) throw Error("", "--tf", "--tf expects " + std::string(kNamedTfs) + ", got '" + a.tf + "'");

  if (a.preint_source == "table" || a.preint_source == "integrals") {
    const PreintegrationSource source =
        a.preint_source == "table" ? PreintegrationSource::Table : PreintegrationSource::Integrals;
    choices.sources = {.tf_1d = source, .tf_2d = source};
  } else if (a.preint_source != "auto") {
    throw Error("", "--preint-source", "--preint-source expects auto, table or integrals, got '" + a.preint_source + "'");
  }
  const std::optional<GradientSource> gradients = parse_gradient_source(a.gradients);
  if (!gradients)
    throw Error("", "--gradients", "--gradients expects " + gradient_source_list(", ") + ", got '" + a.gradients + "'");
  choices.gradients = *gradients;
  return choices;
}

// The TF: the preset's (1D unless 2D widgets or paint contribute), classify's default 2D TF
// (seed Fig. 17.7) or the 1D ramp; alpha for one voxel of the smallest spacing (DESIGN.md's l0).
void set_tf(DocumentScene& document_scene, const RenderArgs& a, const std::optional<Preset>& preset) {
  if (preset) return document_scene.set_document(preset->document);
  std::visit([&](auto&& tf) { document_scene.set_table(std::move(tf)); }, named_tf(a.tf, document_scene.l0_mm()));
}

// The CPU reference when the image is one, is measured against it or is exported with it: read
// from an export, or integrated.
std::optional<RgbaImage> reference_image(const RenderArgs& a, const SceneData& scene, const FrameSettings& settings) {
  if (!a.reference_from.empty()) return load_exported_reference(a.reference_from, scene, settings, a.ref.step);
  if (a.ref.reference || a.ref.error_vs_reference || !a.export_scene.empty()) {
    ProgressLine progress("reference integration");
    return integrate_reference(scene, settings, a.ref.options(a.volume.spec, scene.volume->view_window, progress.callback()));
  }
  return std::nullopt;
}

// The GPU frame: its image, how it was drawn, and its time over --frames when measured.
struct DrawnFrame {
  RgbaImage image;
  FrameInfo info;
  double frame_ms = 0.0;
  std::string gl_name;
};

// "wrote OUT: WxH mode ..., how it was sampled" and, with --error-vs-reference, the error and time.
void print_render(const RenderArgs& a, const std::string& written, const FrameSettings& settings, const DocumentScene& document_scene,
                  const DrawnFrame& drawn, const std::optional<RgbaImage>& reference) {
  const FrameInfo& info = drawn.info;
  std::cout << "wrote " << written << ": " << settings.width << "x" << settings.height << " " << mode_name(settings.mode)
            << (settings.shading ? " shaded" : "")
            << (settings.shading && !settings.surface_scalar ? " without the surface scalar" : "")
            << (is_cubic(frame_filter(settings)) ? std::string(", ") + filter_name(settings.filter) + " filter" : std::string())
            << (settings.global_light.enabled() ? std::string(", ") + lighting_model_name(settings.global_light.model) : std::string())
            << (settings.mode == RenderMode::Preint && !a.ref.reference
                    ? std::string(", slabs from ") +
                          (document_scene.preintegration_source(settings) == PreintegrationSource::Integrals
                               ? "the TF's integrals"
                               : "a table")
                    : std::string());
  // Last on the line: where the gradients came from, when the frame read any.
  const char* gradients = !scene_needs(settings, document_scene.tf_is_2d()).gradients ? ""
                          : is_cubic(frame_filter(settings))                         ? ", gradients from the filter's derivative"
                          : document_scene.uses_shader_gradients(settings)           ? ", gradients computed in the shader"
                                                                                     : ", gradients from a texture";
  if (a.ref.reference) {
    std::cout << ", CPU reference (step " << a.ref.step << " voxel" << (a.ref.analytic() ? ", analytic field)" : ")")
              << gradients << "\n";
  } else {
    std::ostringstream samples;
    if (info.samples_per_slab > 1)
      samples << " (samples " << info.slice_spacing_mm / info.samples_per_slab << " mm apart)";
    std::cout << ", " << slices_phrase(info) << " " << info.slice_spacing_mm << " mm apart" << samples.str()
              << (info.skipped_empty_space ? ", empty space skipped" : "") << " (visible bricks "
              << std::lround(100.0 * info.visible_brick_fraction) << " %)"
              << (info.termination_checks > 0 ? ", front to back with early ray termination" : "")
              << (info.corrected_tf_entries > 0
                      ? ", interior opacities from a corrected TF table of " + std::to_string(info.corrected_tf_entries) + " entries" +
                            (info.corrected_tf_nearest ? " (nearest)" : " (interpolated)")
                      : std::string())
              << gradients << "\n"
              << "GL: " << drawn.gl_name << "\n";
  }
  if (a.ref.error_vs_reference) {
    const ImageError e = compare_images(drawn.image, *reference);
    std::cout << "error vs reference (premultiplied RGBA): RMSE " << e.rmse << ", max abs " << e.max_abs << ", PSNR "
              << e.psnr_db << " dB\n"
              << "GPU frame time: " << drawn.frame_ms << " ms (median of " << a.frames << " frames, glFinish)\n";
  }
}

// Every file the command will write, checked before any work or write (classify/io/byte_io.h).
void check_render_outputs(const RenderArgs& a) {
  if (a.given.count("--turntable") > 0) {
    if (a.turntable < 1) throw Error("", "--turntable", "--turntable needs at least 1 frame, got " + std::to_string(a.turntable));
    const TurntableOutput out = parse_turntable_output(a.output, a.codec, "-o");
    for (int i = 0; i < a.turntable; ++i) check_output_paths({{"-o", turntable_frame_path(out, i)}});
    return;
  }
  for (const char* option : {"--fps", "--codec"})
    if (a.given.count(option) > 0) throw Error("", option, std::string(option) + " is for --turntable videos");
  std::vector<OutputPath> outputs{{"-o", a.output}};
  if (!a.float_output.empty()) outputs.push_back({"--float", a.float_output});
  if (a.progressive) {
    outputs.push_back({"--progressive", interactive_path(a.output)});
    if (!a.float_output.empty()) outputs.push_back({"--progressive", interactive_path(a.float_output)});
  }
  check_output_paths(outputs);
}

// --turntable: every frame from the scene prepared once (tables are reused; only the camera changes).
void write_turntable(const RenderArgs& a, DocumentScene& document_scene, SliceRenderer* renderer, const FrameSettings& settings,
                     const RenderChoices& choices, DrawnFrame& drawn) {
  Turntable turntable(settings, parse_turntable_output(a.output, a.codec, "-o"),
                      {.frames = a.turntable, .fps = a.fps, .bit_depth = a.bit_depth == 16 ? PngDepth::Bits16 : PngDepth::Bits8,
                       .background = choices.background});
  ProgressLine progress("turntable of " + std::to_string(a.turntable) + " frames");
  render_turntable(
      turntable,
      [&](const FrameSettings& s) {
        if (!renderer) {
          const SceneData& scene = document_scene.prepare(s);  // before its field's window is read
          return render_reference(scene, s, a.ref.options(a.volume.spec, scene.volume->view_window));
        }
        const TimedFrame frame = draw_timed(document_scene, *renderer, s, 0);
        drawn.info = frame.info;
        return frame.image;
      },
      [&](int done, int count) {
        progress.set_fraction(static_cast<double>(done) / count);
        progress.set_detail("frame " + std::to_string(done) + " of " + std::to_string(count));
      });
  print_render(a, turntable.summary(), settings, document_scene, drawn, std::nullopt);
}

void run_render(const RenderArgs& args) {
  const auto start = std::chrono::steady_clock::now();
  const auto seconds_since_start = [start] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  if (args.timings) ProgressLine::record_stages(true);
  check_render_outputs(args);
  RenderArgs a = args;
  const std::optional<Preset> preset = apply_preset(a);
  const std::optional<ValueWindow> y_range = a.y_volume.preset_y_range(preset, a.preset);
  FrameSettings settings;
  set_mode_and_lighting(a, preset, settings);
  apply_camera_args(a.camera, settings);
  set_sampling(a, settings);
  const RenderChoices choices = render_choices(a, settings);

  VolumeAnalysis analysis(a.volume.load());
  if (a.y_volume.given()) analysis.set_y_volume(a.y_volume.load(analysis.volume()));
  if (const std::string note = apply_volume_orientation(a.camera, analysis.volume(), settings); !note.empty())
    std::cerr << "tfwb: note: " << note << "\n";
  settings.clip = clip_settings(a.clip, analysis.volume());
  DocumentScene document_scene(analysis, /*progress_lines=*/true);
  document_scene.set_y_range(y_range);
  document_scene.set_preintegration_sources(choices.sources);
  document_scene.set_gradient_source(choices.gradients);
  // Gradient texels on the CPU only for the CPU's readers: the reference (also behind
  // --error-vs-reference, --progressive and --max-error) and --export-scene.
  document_scene.set_gradients_on_cpu(a.ref.reference || a.ref.error_vs_reference || a.progressive ||
                                      !a.export_scene.empty() || a.given.count("--max-error") > 0);
  set_tf(document_scene, a, preset);
  if (a.progressive) {
    render_progressive(document_scene, settings,
                       {.output = a.output, .float_output = a.float_output, .bit_depth = a.bit_depth,
                        .background = choices.background, .frames = a.frames, .reference_step_voxels = a.ref.step,
                        .backend = choices.backend, .backend_name = a.backend});
    return;
  }
  std::unique_ptr<GlContext> context;
  std::optional<SliceRenderer> renderer;
  if (!a.ref.reference || a.ref.error_vs_reference) {
    try {
      context = create_headless_context(choices.backend);
    } catch (const GlError& e) {
      throw Error("", "--backend", std::string("no OpenGL context through ") + a.backend + ": " + e.what());
    }
    renderer.emplace(*context);
  }
  if (a.given.count("--max-error") > 0) settings = choose_mode_and_rate(document_scene, *renderer, settings, a);
  // Only what the mode needs: gradients for shading, a 2D TF or iso; a table for preint.
  const SceneData& scene = document_scene.prepare(settings);
  // The scene holds its gradient texels and g_max now: the magnitudes (4 bytes per voxel) go
  // before the textures are made.
  analysis.release_gradient_data();
  if (!a.export_scene.empty()) check_exportable(scene, settings, "--export-scene");
  if (a.turntable > 0) {
    DrawnFrame drawn;
    if (renderer) drawn.gl_name = context->backend_name() + ", " + context->info().renderer;
    return write_turntable(a, document_scene, renderer ? &*renderer : nullptr, settings, choices, drawn);
  }

  const std::optional<RgbaImage> reference = reference_image(a, scene, settings);
  if (!a.export_scene.empty()) export_scene(a.export_scene, scene, settings, *reference, a.ref.step);
  DrawnFrame drawn;
  double drawing_s = 0.0;
  if (renderer) {
    drawn.gl_name = context->backend_name() + ", " + context->info().renderer;
    const double stages_before = ProgressLine::recorded_seconds(), drawing = seconds_since_start();
    const TimedFrame frame = draw_timed(document_scene, *renderer, settings, a.ref.error_vs_reference ? a.frames : 0);
    // The uploads inside draw_timed are stages of their own.
    drawing_s = seconds_since_start() - drawing - (ProgressLine::recorded_seconds() - stages_before);
    drawn.info = frame.info;
    drawn.frame_ms = frame.frame_ms;
    if (!a.ref.reference) drawn.image = frame.image;
  }
  if (a.ref.reference) drawn.image = *reference;

  const RgbaImage shown = composite_over(drawn.image, choices.background);
  OutputBatch batch;  // -o and --float together, or neither
  batch.stage_with(a.output, [&](const std::filesystem::path& p) {
    write_png(p, shown, a.bit_depth == 16 ? PngDepth::Bits16 : PngDepth::Bits8);
  });
  if (!a.float_output.empty()) batch.stage_with(a.float_output, [&](const std::filesystem::path& p) { write_pfm(p, shown); });
  batch.commit();
  print_render(a, a.output, settings, document_scene, drawn, reference);
  // --timings: each stage, the first frame's drawing, the total from the start to the written image.
  if (a.timings)
    std::cout << "timings:" << ProgressLine::recorded_stages_text() << " drawing " << drawing_s << " s; total "
              << seconds_since_start() << " s\n";
}

}  // namespace

void add_render_command(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  auto* cmd = app.add_subcommand("render", "Render an image with the slice renderer (or the CPU reference)");
  args->volume.add_to(*cmd, false);
  args->y_volume.add_to(*cmd);
  cmd->add_option("--mode", args->mode, mode_list(" | ", " | "))->capture_default_str();
  cmd->add_flag("--shade,!--no-shade", args->shade, "Blinn-Phong shading weighted by the surface scalar (or not)");
  cmd->add_flag("--surface-scalar,!--no-surface-scalar", args->surface_scalar,
                "With --shade: scale the shading weight by S = 1 - (1 - g)^2 (default), or shade by the weight alone");
  auto* rate = cmd->add_option("--slices-per-voxel", args->slices_per_voxel,
                               "Samples along the view: spacing = smallest voxel spacing / r (one per slice, or --samples-per-slab)")->capture_default_str();
  auto* count = cmd->add_option("--slices", args->slices, "Number of samples over the box's depth instead");
  rate->excludes(count);
  cmd->add_option("--samples-per-slab", args->samples_per_slab,
                  "auto | 1 to 8. Unlit post, preint and preclass: the samples of --slices-per-voxel drawn M to a slice "
                  "(the same image from 1/M of the slices); auto: the most that leave 16 slices")
      ->capture_default_str();
  cmd->add_option("--preint-source", args->preint_source,
                  "auto | table | integrals. preint's slabs from a table per slab length or from the TF's integrals "
                  "evaluated per slab; auto: integrals for a 2D TF; for a 1D TF a table, or its integrals where the TF "
                  "is sharp (a node's opacity jumping by more than 0.9 per l0) at 2 or more samples per voxel")
      ->capture_default_str();
  cmd->add_option("--gradients", args->gradients,
                  gradient_source_list(" | ") + ". Where shading, 2D TFs and iso get gradients: a texture (8 bytes "
                  "per voxel) or the shader's differences of the scalar texture (no memory, slower frames); auto: "
                  "the shader above 256^3 voxels")
      ->capture_default_str();
  add_camera_options(*cmd, args->camera,
                     "Axis view looking along +x -x +y -y +z -z of the volume's world space (with --size = the face's dims, "
                     "pixels are the voxel columns), or an anatomical view: anterior posterior left right superior inferior");
  add_clip_options(*cmd, args->clip);
  cmd->add_option("--background", args->background, "Background colour r,g,b in [0, 1]")->capture_default_str();
  cmd->add_option("-o,--output", args->output, "Output PNG (with --turntable: a pattern frames_%03d.png, or a .avi, .mp4 or .mkv video)")->required();
  cmd->add_option("--bit-depth", args->bit_depth, "PNG bits per channel")->check(CLI::IsMember({8, 16}))->capture_default_str();
  cmd->add_option("--float", args->float_output, "Also write the image as a float PFM");
  add_reference_options(*cmd, args->ref);
  cmd->add_option("--filter", args->filter, filter_list(" | ") + ": how s is reconstructed between voxels (not in preclass)")
      ->capture_default_str();
  cmd->add_option("--iso", args->iso, "Iso-value s in [0, 1] for --mode iso")->capture_default_str();
  cmd->add_option("--frames", args->frames, "Frames timed by --error-vs-reference")->capture_default_str();
  cmd->add_option("--skipping", args->skipping,
                  "Empty-space skipping: auto (when at most 90 % of the bricks are visible, or unshaded post with a 1D TF) | on | off")
      ->capture_default_str();
  cmd->add_flag("--early-termination", args->early_termination,
                "Front-to-back slices that stop at pixels of opacity 0.99 (changes each channel by at most 0.01)");
  cmd->add_option("--backend", args->backend,
                  "Headless OpenGL: osmesa | egl | auto (EGL on a hardware GPU, else OSMesa)")->capture_default_str();
  auto* tf = cmd->add_option("--tf", args->tf,
                             "default (classify's 2D default TF) | ramp (a 1D ramp) | ml-peaks (six narrow peaks, 1D)")
                 ->capture_default_str();
  cmd->add_option("--preset", args->preset,
                  "A tfwb preset: its TF, value window and render settings (options given here win)")
      ->excludes(tf);
  cmd->add_flag("--timings", args->timings,
                "Print each stage's wall time (loading, g_max, textures, tables, the first frame's drawing) and the "
                "total from start to the written image");
  cmd->add_flag("--progressive", args->progressive,
                "Also render the workbench's interactive frame (half size, a quarter of the sample rate, preint as "
                "post): both timed and measured against the reference, OUTPUT and OUTPUT_interactive written")
      ->excludes("--reference");
  cmd->add_option("--max-error", args->max_error,
                  "Choose the cheapest of post and preint (or --mode's) and the sample rate whose estimated RMSE "
                  "(premultiplied RGBA, from the frame at twice the rate) is at most this")
      ->excludes(rate)
      ->excludes(count)
      ->excludes("--reference")
      ->excludes("--progressive");
  add_lighting_options(*cmd, args->lighting);
  cmd->add_option("--export-scene", args->export_scene,
                  "Also write field, TF, camera and CPU reference into this folder for another renderer (1D TFs)");
  cmd->add_option("--reference-from", args->reference_from,
                  "Use the reference an --export-scene run wrote into this folder instead of integrating it");
  auto* turntable = cmd->add_option("--turntable", args->turntable,
                                    "N frames, the camera's azimuth advanced by 360/N degrees a frame around the world's up axis "
                                    "from --azimuth (or --view); -o names one PNG per frame or a video");
  for (const char* single : {"--float", "--error-vs-reference", "--progressive", "--export-scene", "--reference-from"})
    turntable->excludes(single);
  cmd->add_option("--fps", args->fps, "--turntable video: frames per second")->capture_default_str();
  cmd->add_option("--codec", args->codec, "--turntable video: FourCC (default MJPG for .avi, avc1 (H.264) for .mp4 and .mkv)");
  cmd->callback([args, cmd] {
    note_given_lighting_options(*cmd, args->lighting);
    note_given_reference_options(*cmd, args->ref);
    for (const char* option : {"--mode", "--shade", "--surface-scalar", "--slices-per-voxel", "--slices", "--iso", "--filter",
                               "--background", "--max-error", "--turntable", "--fps", "--codec"})
      if (cmd->count(option) > 0) args->given.insert(option);
    run_render(*args);
  });
}

}  // namespace tfwb::app
