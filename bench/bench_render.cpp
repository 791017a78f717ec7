// Frame time against error: the slice renderer in each mode and at several sample rates (one
// sample per slice, or several per slab: FrameSettings::samples_per_slab), on a synthetic volume,
// with the RMSE of each image against the CPU reference as a counter. Iso uses s = 0.5 (the
// default iso value).
//   build/bench/bench_render --benchmark_counters_tabular=true
// Also measures the reference's own convergence (halving its step) on the same scenes.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <optional>

#include "classify/analysis/gradient.h"
#include "classify/io/synthetic_volumes.h"
#include "classify/preintegration/preintegration_table.h"
#include "classify/tf/tf_builders.h"
#include "render/gl/gl_context.h"
#include "render/reference/reference_integrator.h"
#include "render/slicer/slice_renderer.h"

namespace tfwb {
namespace {

constexpr int kImageSize = 256;

// The TF: a narrow shell at s = 0.5 (Gaussian of `width` in s, `peak` opacity per voxel) and a
// ramp above 0.6 (opacity up to 0.1), on `n` nodes, so both slice-rate and classification
// error show.
TfTable1D bench_tf(double l0, double width, double peak, std::size_t n) {
  return sampled_tf(n, l0, [&](double s) {
    const double shell = peak * std::exp(-0.5 * std::pow((s - 0.5) / width, 2));
    const double ramp = 0.1 * std::clamp((s - 0.6) / 0.4, 0.0, 1.0);
    TfSample e;
    e.alpha = static_cast<float>(std::min(1.0, shell + ramp));
    e.color = {static_cast<float>(0.3 + 0.7 * s), static_cast<float>(0.8 - 0.5 * s), static_cast<float>(1.0 - s)};
    return e;
  });
}

struct BenchScene {
  BenchScene(const char* name, double shell_width, double shell_peak, std::size_t tf_nodes)
      : volume(make_synthetic(name)), tf(bench_tf(field.min_spacing_mm(), shell_width, shell_peak, tf_nodes)) {}
  Volume volume;
  ScalarField field = ScalarField::from_volume(volume, volume.default_window());
  TfTable1D tf;
  GradientField gradient_field = GradientField::compute(volume);
  GradientVolume gradients = GradientVolume::from_field(gradient_field, gradient_field.percentile(kDefaultGradientPercentile));
  std::unique_ptr<GlContext> context = create_osmesa_context();
  std::map<std::pair<RenderMode, bool>, RgbaImage> references;

  SceneData scene() const { return {.volume = &field, .gradients = &gradients, .tf_1d = &tf}; }
  FrameSettings settings(RenderMode mode, double rate, bool shading = false) const {
    FrameSettings s;
    s.mode = mode;
    s.shading = shading;
    s.width = s.height = kImageSize;
    s.slices_per_voxel = rate;
    return s;
  }
  // The true image of the mode: the post-classified integral for post, preint and preclass; its
  // own for MIP and iso.
  const RgbaImage& reference(RenderMode mode, bool shading) {
    const RenderMode truth = mode == RenderMode::Mip || mode == RenderMode::Iso ? mode : RenderMode::Post;
    const auto key = std::pair{truth, shading && truth == RenderMode::Post};
    auto it = references.find(key);
    if (it == references.end())
      it = references.emplace(key, render_reference(scene(), settings(truth, 1.0, key.second))).first;
    return it->second;
  }
};

// Marschner-Lobb (shell width 0.04, peak 0.5, 256 nodes): a field with detail at the voxel
// scale. The sphere distance field (shell width 0.004, peak 0.8, 1024 nodes): smooth, s changes
// by 0.018 per voxel, so only the TF's shell, a fifth of a voxel thick, is hard: the case
// pre-integration is made for.
enum class SceneName { MarschnerLobb, Sphere };
BenchScene& bench_scene(SceneName name) {
  if (name == SceneName::Sphere) {
    static BenchScene sphere("synthetic:sphere:64", 0.004, 0.8, 1024);
    return sphere;
  }
  static BenchScene ml("synthetic:marschner-lobb:64", 0.04, 0.5, 256);
  return ml;
}

void BM_SliceRenderer(benchmark::State& state, SceneName name, RenderMode mode, bool shading) {
  BenchScene& b = bench_scene(name);
  const double rate = static_cast<double>(state.range(0)) / 4.0;
  FrameSettings settings = b.settings(mode, rate, shading);
  settings.samples_per_slab = state.range(1) == 0 ? kAutomaticSamplesPerSlab : 1;
  b.context->make_current();
  SliceRenderer renderer(*b.context);
  SceneData scene = b.scene();
  std::optional<PreintegrationTexture> table;
  if (mode == RenderMode::Preint) {
    table = PreintegrationTexture::from_table(
        build_preintegration_table(b.tf, sample_spacing_mm(settings, b.field.extent_mm(), b.field.spacing_mm)));
    scene.preintegration = &*table;
  }
  load_scene(renderer, scene, settings);
  FrameInfo info = renderer.draw(settings);  // compiles the shader variant
  renderer.finish();
  for (auto _ : state) {
    info = renderer.draw(settings);
    renderer.finish();
  }
  const ImageError e = compare_images(renderer.read(), b.reference(mode, shading));
  state.counters["samples_per_voxel"] = rate;
  state.counters["slices"] = info.slice_count;
  state.counters["samples_per_slab"] = info.samples_per_slab;
  state.counters["rmse"] = e.rmse;
  state.counters["max_abs"] = e.max_abs;
  state.counters["psnr_db"] = e.psnr_db;
}

void BM_ReferenceConvergence(benchmark::State& state, SceneName name, RenderMode mode, bool shading) {
  BenchScene& b = bench_scene(name);
  const FrameSettings settings = b.settings(mode, 1.0, shading);
  ImageError e;
  for (auto _ : state) {
    const RgbaImage coarse = render_reference(b.scene(), settings, {.step_voxels = 1.0 / 16.0});
    const RgbaImage fine = render_reference(b.scene(), settings, {.step_voxels = 1.0 / 32.0});
    e = compare_images(coarse, fine);
  }
  state.counters["rmse_16_vs_32"] = e.rmse;
  state.counters["max_abs"] = e.max_abs;
}

// Samples per voxel 0.5, 1, 2, 4; one sample per slice (1) or kAutomaticSamplesPerSlab (0).
void rates(benchmark::internal::Benchmark* b) {
  b->ArgsProduct({{2, 4, 8, 16}, {1, 0}});
  b->Unit(benchmark::kMillisecond)->Iterations(3)->Repetitions(5)->ReportAggregatesOnly(true);
}

constexpr auto kML = SceneName::MarschnerLobb;
constexpr auto kSphere = SceneName::Sphere;
BENCHMARK_CAPTURE(BM_SliceRenderer, ml_post, kML, RenderMode::Post, false)->Apply(rates);
BENCHMARK_CAPTURE(BM_SliceRenderer, ml_post_shaded, kML, RenderMode::Post, true)->Apply(rates);
BENCHMARK_CAPTURE(BM_SliceRenderer, ml_preint, kML, RenderMode::Preint, false)->Apply(rates);
BENCHMARK_CAPTURE(BM_SliceRenderer, ml_preclass, kML, RenderMode::Preclass, false)->Apply(rates);
BENCHMARK_CAPTURE(BM_SliceRenderer, ml_mip, kML, RenderMode::Mip, false)->Apply(rates);
BENCHMARK_CAPTURE(BM_SliceRenderer, ml_iso, kML, RenderMode::Iso, false)->Apply(rates);
BENCHMARK_CAPTURE(BM_SliceRenderer, sphere_post, kSphere, RenderMode::Post, false)->Apply(rates);
BENCHMARK_CAPTURE(BM_SliceRenderer, sphere_preint, kSphere, RenderMode::Preint, false)->Apply(rates);
BENCHMARK_CAPTURE(BM_ReferenceConvergence, ml_post, kML, RenderMode::Post, false)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_ReferenceConvergence, ml_post_shaded, kML, RenderMode::Post, true)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_ReferenceConvergence, ml_mip, kML, RenderMode::Mip, false)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_ReferenceConvergence, ml_iso, kML, RenderMode::Iso, false)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_ReferenceConvergence, sphere_post, kSphere, RenderMode::Post, false)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace tfwb

BENCHMARK_MAIN();
