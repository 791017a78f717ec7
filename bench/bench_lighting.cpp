// Half-angle lighting: frame time of shadows and translucency against the unlit frame on the
// engine CT (../shared/data/engine) and on a 256^3 synthetic volume, and the error of lit
// images against the CPU reference (which integrates a shadow ray from every sample).
//   build/bench/bench_lighting --benchmark_counters_tabular=true
// With TFWB_LIGHTING_MONTAGE=docs/images/lighting_montage.png the Montage entry writes the
// three lighting modes of the engine side by side there.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "classify/analysis/gradient.h"
#include "classify/io/synthetic_volumes.h"
#include "classify/io/volume_io.h"
#include "classify/preintegration/preintegration_table.h"
#include "classify/tf/tf_builders.h"
#include "render/gl/gl_context.h"
#include "render/image/image_io.h"
#include "render/reference/reference_integrator.h"
#include "render/slicer/slice_renderer.h"
#include "widgets/preset_json.h"
#include "widgets/rasterize.h"

namespace tfwb {
namespace {

constexpr int kImageSize = 256;
const glm::dvec3 kLight{0.6, 0.6, 0.5};  // eye space: from the upper right, in front

// Every TF here gets an indirect attenuation of alpha * (0.25, 0.5, 0.8): a warm transport
// colour (1 - indirect), so that translucency has light to carry.
void add_transport_colour(TfTable1D& tf) {
  for (TfSample& e : tf.entries) e.indirect = {0.25f * e.alpha, 0.5f * e.alpha, 0.8f * e.alpha};
}

// A narrow shell at s = 0.5 and a ramp above 0.6, as bench_render's scenes.
TfTable1D shell_tf(double l0) {
  TfTable1D tf = sampled_tf(256, l0, [](double s) {
    const double shell = 0.5 * std::exp(-0.5 * std::pow((s - 0.5) / 0.04, 2));
    const double ramp = 0.1 * std::clamp((s - 0.6) / 0.4, 0.0, 1.0);
    TfSample e;
    e.alpha = static_cast<float>(std::min(1.0, shell + ramp));
    e.color = {static_cast<float>(0.3 + 0.7 * s), static_cast<float>(0.8 - 0.5 * s), static_cast<float>(1.0 - s)};
    return e;
  });
  add_transport_colour(tf);
  return tf;
}

struct LitScene {
  std::optional<Volume> volume;
  ScalarField field;
  TfTable1D tf;
  std::optional<GradientVolume> gradients;
  bool shading = false;
  std::string skip;  // why the scene is not available

  SceneData scene() const { return {.volume = &field, .gradients = gradients ? &*gradients : nullptr, .tf_1d = &tf}; }
  FrameSettings settings(RenderMode mode, LightingModel model, int size = kImageSize) const {
    FrameSettings s;
    s.mode = mode;
    s.shading = shading;
    s.width = s.height = size;
    s.local_shading.light_in_view = kLight;
    s.global_light.model = model;
    return s;
  }
};

// The engine block with the shipped preset's 1D TF and shading.
LitScene& engine() {
  static LitScene scene = [] {
    LitScene s;
    const auto data = std::filesystem::path(TFWB_SHARED_DATA_DIR) / "engine" / "engine.nii.gz";
    if (!std::filesystem::exists(data)) {
      s.skip = data.string() + " not found";
      return s;
    }
    s.volume = load_volume(data);
    const Preset preset = load_preset(std::filesystem::path(TFWB_SOURCE_DIR) / "presets" / "engine_block.json");
    s.field = ScalarField::from_volume(*s.volume, preset.document.window ? *preset.document.window : s.volume->default_window());
    s.tf = rasterize_1d(preset.document, preset.document.resolution.entries_1d, s.field.min_spacing_mm());
    add_transport_colour(s.tf);
    const GradientField g = GradientField::compute(*s.volume);
    s.gradients = GradientVolume::from_field(g, g.percentile(kDefaultGradientPercentile));
    s.shading = true;
    return s;
  }();
  return scene;
}

// Marschner-Lobb at 256^3 (or 64^3 for the errors), the shell TF, no shading.
LitScene& marschner_lobb(int n) {
  auto make = [](int size) {
    LitScene s;
    s.volume = make_synthetic("synthetic:marschner-lobb:" + std::to_string(size));
    s.field = ScalarField::from_volume(*s.volume, s.volume->default_window());
    s.tf = shell_tf(s.field.min_spacing_mm());
    return s;
  };
  if (n == 256) {
    static LitScene big = make(256);
    return big;
  }
  static LitScene small = make(64);
  return small;
}

GlContext& context() {
  static std::unique_ptr<GlContext> c = create_osmesa_context();
  return *c;
}

struct Prepared {
  SliceRenderer renderer;
  std::optional<PreintegrationTexture> table;
  explicit Prepared(const LitScene& s, const FrameSettings& settings) : renderer(context()) {
    SceneData scene = s.scene();
    if (settings.mode == RenderMode::Preint) {
      const double dv = slice_spacing_mm(settings, s.field.extent_mm(), s.field.spacing_mm);
      table = PreintegrationTexture::from_table(build_preintegration_table(s.tf, dv), true);
      scene.preintegration = &*table;
    }
    load_scene(renderer, scene, settings);
  }
};

void BM_LitFrame(benchmark::State& state, LitScene& (*scene_of)(), RenderMode mode, LightingModel model,
                 double light_buffer_scale = 1.0) {
  LitScene& s = scene_of();
  if (!s.skip.empty()) {
    state.SkipWithError(s.skip.c_str());
    return;
  }
  context().make_current();
  FrameSettings settings = s.settings(mode, model);
  settings.global_light.light_buffer_scale = light_buffer_scale;
  Prepared p(s, settings);
  FrameInfo info = p.renderer.draw(settings);  // compiles the shader variants
  p.renderer.finish();
  for (auto _ : state) {
    info = p.renderer.draw(settings);
    p.renderer.finish();
  }
  state.counters["slices"] = info.slice_count;
  state.counters["light_buffers"] = p.renderer.light_buffer_count();
}

// The error of a lit image against the reference at `size`^2 (the reference costs one shadow
// ray per sample), with the light buffer `light_buffer_scale` times the image's side. The
// reference's own convergence: RMSE between its step and half of it. Translucency without blur
// (the reference has none); the blur's own effect is the RMSE between blur_angle 30 and 0.
void BM_LitError(benchmark::State& state, LitScene& (*scene_of)(), RenderMode mode, LightingModel model, int size,
                 double reference_step, double light_buffer_scale) {
  LitScene& s = scene_of();
  if (!s.skip.empty()) {
    state.SkipWithError(s.skip.c_str());
    return;
  }
  context().make_current();
  FrameSettings settings = s.settings(mode, model, size);
  settings.global_light.blur_angle_deg = 0.0;
  settings.global_light.light_buffer_scale = light_buffer_scale;
  Prepared p(s, settings);
  ImageError e, blur, convergence;
  for (auto _ : state) {
    FrameSettings truth = settings;
    truth.mode = RenderMode::Post;  // preint approximates the post-classified integral
    const RgbaImage reference = render_reference(s.scene(), truth, {.step_voxels = reference_step});
    const RgbaImage finer = render_reference(s.scene(), truth, {.step_voxels = 0.5 * reference_step});
    convergence = compare_images(reference, finer);
    const RgbaImage sharp = p.renderer.render(settings);
    e = compare_images(sharp, reference);
    if (model == LightingModel::Translucent) {
      FrameSettings blurred = settings;
      blurred.global_light.blur_angle_deg = 30.0;
      blur = compare_images(p.renderer.render(blurred), sharp);
    }
  }
  state.counters["rmse"] = e.rmse;
  state.counters["max_abs"] = e.max_abs;
  state.counters["ref_halving_rmse"] = convergence.rmse;
  if (model == LightingModel::Translucent) state.counters["blur30_rmse"] = blur.rmse;
}

// The engine in the three lighting modes, side by side, 8-bit PNG over black: preint at two
// slices per voxel, light buffer 4x the image.
void BM_Montage(benchmark::State& state) {
  LitScene& s = engine();
  const char* path = std::getenv("TFWB_LIGHTING_MONTAGE");
  if (!s.skip.empty() || path == nullptr) {
    state.SkipWithError(!s.skip.empty() ? s.skip.c_str() : "set TFWB_LIGHTING_MONTAGE to the PNG to write");
    return;
  }
  context().make_current();
  for (auto _ : state) {
    RgbaImage montage(3 * kImageSize, kImageSize);
    int column = 0;
    for (const LightingModel model : {LightingModel::None, LightingModel::Shadows, LightingModel::Translucent}) {
      FrameSettings settings = s.settings(RenderMode::Preint, model);
      settings.slices_per_voxel = 2.0;
      settings.global_light.light_buffer_scale = 4.0;  // resolves the opaque plate's shadow edges
      Prepared p(s, settings);
      const RgbaImage image = composite_over(p.renderer.render(settings), {0.f, 0.f, 0.f});
      for (int y = 0; y < kImageSize; ++y)
        std::copy_n(image.pixel(0, y), 4 * kImageSize, montage.pixel(column * kImageSize, y));
      ++column;
    }
    write_png(path, montage);
  }
}

LitScene& engine_scene() { return engine(); }
LitScene& ml256() { return marschner_lobb(256); }
LitScene& ml64() { return marschner_lobb(64); }

void frame(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMillisecond)->Iterations(3)->Repetitions(5)->ReportAggregatesOnly(true);
}
void once(benchmark::internal::Benchmark* b) { b->Unit(benchmark::kSecond)->Iterations(1); }

constexpr auto kNone = LightingModel::None;
constexpr auto kShadows = LightingModel::Shadows;
constexpr auto kTranslucent = LightingModel::Translucent;
BENCHMARK_CAPTURE(BM_LitFrame, engine_post_unlit, engine_scene, RenderMode::Post, kNone)->Apply(frame);
BENCHMARK_CAPTURE(BM_LitFrame, engine_post_shadows, engine_scene, RenderMode::Post, kShadows)->Apply(frame);
BENCHMARK_CAPTURE(BM_LitFrame, engine_post_translucent, engine_scene, RenderMode::Post, kTranslucent)->Apply(frame);
BENCHMARK_CAPTURE(BM_LitFrame, engine_post_shadows_lb2, engine_scene, RenderMode::Post, kShadows, 2.0)->Apply(frame);
BENCHMARK_CAPTURE(BM_LitFrame, engine_post_shadows_lb4, engine_scene, RenderMode::Post, kShadows, 4.0)->Apply(frame);
BENCHMARK_CAPTURE(BM_LitFrame, engine_post_translucent_lb2, engine_scene, RenderMode::Post, kTranslucent, 2.0)->Apply(frame);
BENCHMARK_CAPTURE(BM_LitFrame, engine_preint_unlit, engine_scene, RenderMode::Preint, kNone)->Apply(frame);
BENCHMARK_CAPTURE(BM_LitFrame, engine_preint_shadows, engine_scene, RenderMode::Preint, kShadows)->Apply(frame);
BENCHMARK_CAPTURE(BM_LitFrame, engine_preint_translucent, engine_scene, RenderMode::Preint, kTranslucent)->Apply(frame);
BENCHMARK_CAPTURE(BM_LitFrame, ml256_post_unlit, ml256, RenderMode::Post, kNone)->Apply(frame);
BENCHMARK_CAPTURE(BM_LitFrame, ml256_post_shadows, ml256, RenderMode::Post, kShadows)->Apply(frame);
BENCHMARK_CAPTURE(BM_LitFrame, ml256_post_translucent, ml256, RenderMode::Post, kTranslucent)->Apply(frame);
BENCHMARK_CAPTURE(BM_LitError, engine_post_unlit, engine_scene, RenderMode::Post, kNone, 96, 0.125, 4.0)->Apply(once);
BENCHMARK_CAPTURE(BM_LitError, engine_post_shadows, engine_scene, RenderMode::Post, kShadows, 96, 0.125, 4.0)->Apply(once);
BENCHMARK_CAPTURE(BM_LitError, engine_post_shadows_lb1, engine_scene, RenderMode::Post, kShadows, 96, 0.125, 1.0)->Apply(once);
BENCHMARK_CAPTURE(BM_LitError, engine_post_translucent, engine_scene, RenderMode::Post, kTranslucent, 96, 0.125, 4.0)->Apply(once);
BENCHMARK_CAPTURE(BM_LitError, ml64_post_unlit, ml64, RenderMode::Post, kNone, 96, 0.125, 1.0)->Apply(once);
BENCHMARK_CAPTURE(BM_LitError, ml64_post_shadows, ml64, RenderMode::Post, kShadows, 96, 0.125, 1.0)->Apply(once);
BENCHMARK_CAPTURE(BM_LitError, ml64_post_shadows_lb4, ml64, RenderMode::Post, kShadows, 96, 0.125, 4.0)->Apply(once);
BENCHMARK_CAPTURE(BM_LitError, ml64_post_translucent, ml64, RenderMode::Post, kTranslucent, 96, 0.125, 1.0)->Apply(once);
BENCHMARK_CAPTURE(BM_LitError, ml64_preint_shadows, ml64, RenderMode::Preint, kShadows, 96, 0.125, 1.0)->Apply(once);
BENCHMARK(BM_Montage)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace tfwb

BENCHMARK_MAIN();
