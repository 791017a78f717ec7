// Frame time against error: the slice renderer in each mode and at several slice rates, on a
// synthetic volume, with the RMSE of each image against the CPU reference as a counter.
//   build/bench/bench_render --benchmark_counters_tabular=true
// Also measures the reference's own convergence (halving its step) on the same scenes.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>

#include "classify/synthetic_volumes.h"
#include "render/gl_context.h"
#include "render/reference_integrator.h"
#include "render/slice_renderer.h"

namespace tfwb {
namespace {

constexpr int kImageSize = 256;
constexpr const char* kVolume = "synthetic:marschner-lobb:64";

// The scene: Marschner-Lobb (values in [0, 1]) through a TF with a soft shell at s = 0.5 and a
// ramp above it, so both slice-rate error and classification error show.
TfTable1D bench_tf(double l0) {
  TfTable1D tf;
  tf.l0 = l0;
  tf.entries.resize(256);
  for (std::size_t i = 0; i < tf.entries.size(); ++i) {
    const double s = i / 255.0;
    const double shell = 0.5 * std::exp(-0.5 * std::pow((s - 0.5) / 0.04, 2));
    const double ramp = 0.1 * std::clamp((s - 0.6) / 0.4, 0.0, 1.0);
    tf.entries[i].alpha = static_cast<float>(std::min(1.0, shell + ramp));
    tf.entries[i].color = {static_cast<float>(0.3 + 0.7 * s), static_cast<float>(0.8 - 0.5 * s), static_cast<float>(1.0 - s)};
  }
  return tf;
}

struct BenchScene {
  Volume volume = make_synthetic(kVolume);
  ScalarField field = ScalarField::from_volume(volume, volume.default_window());
  TfTable1D tf = bench_tf(field.min_spacing_mm());
  std::unique_ptr<GlContext> context = create_osmesa_context();
  std::map<RenderMode, RgbaImage> references;

  SceneData scene() const { return {.volume = &field, .tf_1d = &tf}; }
  RenderSettings settings(RenderMode mode, double rate) const {
    RenderSettings s;
    s.mode = mode;
    s.width = s.height = kImageSize;
    s.slices_per_voxel = rate;
    return s;
  }
  // The true image of the mode: post-classified for post and preclass, its own for MIP.
  const RgbaImage& reference(RenderMode mode) {
    const RenderMode truth = mode == RenderMode::Mip ? RenderMode::Mip : RenderMode::Post;
    auto it = references.find(truth);
    if (it == references.end()) it = references.emplace(truth, render_reference(scene(), settings(truth, 1.0))).first;
    return it->second;
  }
};

BenchScene& bench_scene() {
  static BenchScene scene;
  return scene;
}

void BM_SliceRenderer(benchmark::State& state, RenderMode mode) {
  BenchScene& b = bench_scene();
  const double rate = static_cast<double>(state.range(0)) / 4.0;
  const RenderSettings settings = b.settings(mode, rate);
  b.context->make_current();
  SliceRenderer renderer(*b.context);
  load_scene(renderer, b.scene(), settings);
  FrameInfo info = renderer.draw(settings);  // compiles the shader variant
  renderer.finish();
  for (auto _ : state) {
    info = renderer.draw(settings);
    renderer.finish();
  }
  const ImageError e = compare_images(renderer.read(), b.reference(mode));
  state.counters["slices_per_voxel"] = rate;
  state.counters["slices"] = info.slice_count;
  state.counters["rmse"] = e.rmse;
  state.counters["max_abs"] = e.max_abs;
  state.counters["psnr_db"] = e.psnr_db;
}

void BM_ReferenceConvergence(benchmark::State& state, RenderMode mode) {
  BenchScene& b = bench_scene();
  const RenderSettings settings = b.settings(mode, 1.0);
  ImageError e;
  for (auto _ : state) {
    const RgbaImage coarse = render_reference(b.scene(), settings, {.step_voxels = 1.0 / 16.0});
    const RgbaImage fine = render_reference(b.scene(), settings, {.step_voxels = 1.0 / 32.0});
    e = compare_images(coarse, fine);
  }
  state.counters["rmse_16_vs_32"] = e.rmse;
  state.counters["max_abs"] = e.max_abs;
}

void rates(benchmark::internal::Benchmark* b) {
  for (int quarter : {2, 4, 8, 16}) b->Arg(quarter);  // 0.5, 1, 2, 4 slices per voxel
  b->Unit(benchmark::kMillisecond)->Iterations(3)->Repetitions(5)->ReportAggregatesOnly(true);
}

BENCHMARK_CAPTURE(BM_SliceRenderer, post, RenderMode::Post)->Apply(rates);
BENCHMARK_CAPTURE(BM_SliceRenderer, preclass, RenderMode::Preclass)->Apply(rates);
BENCHMARK_CAPTURE(BM_SliceRenderer, mip, RenderMode::Mip)->Apply(rates);
BENCHMARK_CAPTURE(BM_ReferenceConvergence, post, RenderMode::Post)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_ReferenceConvergence, mip, RenderMode::Mip)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
}  // namespace tfwb

BENCHMARK_MAIN();
