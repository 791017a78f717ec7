// Gradient, g_max, 1D and 2D histogram and the contour spectrum of a 256^3 u8 CT-like volume and
// of the engine CT.
// Run: build/bench/bench_histogram --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Target: gradient + g_max + both histograms of 256^3 u8 in <= 300 ms (the "Total" line).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>

#include "classify/analysis/contour_spectrum.h"
#include "classify/analysis/gradient.h"
#include "classify/analysis/histogram.h"
#include "classify/analysis/volume_analysis.h"
#include "classify/error.h"
#include "classify/io/synthetic_volumes.h"
#include "classify/io/volume_io.h"

using namespace tfwb;

namespace {

// The CT-like phantom at 256^3 (blurred air / tissue / bone / vessel boundaries), mapped to u8.
std::shared_ptr<const Volume> phantom_u8_256() {
  const Volume phantom = make_synthetic("synthetic:phantom:256");
  Volume u8(phantom.dims(), ScalarType::U8, phantom.spacing_mm(), phantom.origin_mm(), "phantom u8 256^3");
  const auto in = phantom.voxels<std::int16_t>();
  auto out = u8.mutable_voxels<std::uint8_t>();
  for (std::size_t i = 0; i < in.size(); ++i)
    out[i] = static_cast<std::uint8_t>(std::lround(std::clamp((in[i] + 1000.0) / 2000.0, 0.0, 1.0) * 255.0));
  return std::make_shared<const Volume>(std::move(u8));
}

// Vectors and magnitudes (for shading).
void gradient(benchmark::State& state, std::shared_ptr<const Volume> v) {
  for (auto _ : state) benchmark::DoNotOptimize(GradientField::compute(*v).magnitudes().data());
}

// Magnitudes only (all that g_max and the histograms need).
void gradient_magnitudes(benchmark::State& state, std::shared_ptr<const Volume> v) {
  for (auto _ : state)
    benchmark::DoNotOptimize(GradientField::compute(*v, GradientParts::MagnitudesOnly).magnitudes().data());
}

void gradient_max(benchmark::State& state, std::shared_ptr<const Volume> v) {
  const GradientField g = GradientField::compute(*v, GradientParts::MagnitudesOnly);
  for (auto _ : state) benchmark::DoNotOptimize(g.percentile(kDefaultGradientPercentile));
}

void normalized_gradient(benchmark::State& state, std::shared_ptr<const Volume> v) {
  for (auto _ : state) {
    state.PauseTiming();
    auto a = std::make_unique<VolumeAnalysis>(v);
    const double g_max = a->gradient_max();
    state.ResumeTiming();
    benchmark::DoNotOptimize(a->normalized_gradient(g_max).data());
    state.PauseTiming();
    a.reset();
    state.ResumeTiming();
  }
}

void histogram_1d(benchmark::State& state, std::shared_ptr<const Volume> v) {
  for (auto _ : state) benchmark::DoNotOptimize(compute_histogram_1d(*v, 256, v->default_window()).counts.data());
}

void histogram_2d(benchmark::State& state, std::shared_ptr<const Volume> v) {
  VolumeAnalysis a(v);
  const auto m = a.gradient_magnitudes();
  const double g_max = a.gradient_max();
  for (auto _ : state)
    benchmark::DoNotOptimize(compute_histogram_2d(*v, m, g_max, 256, 256, v->default_window()).counts.data());
}

// The contour spectrum over the 1D histogram, from magnitudes and a histogram already made.
void contour_spectrum(benchmark::State& state, std::shared_ptr<const Volume> v) {
  VolumeAnalysis a(v);
  const auto m = a.gradient_magnitudes();
  const Histogram1D& h = a.histogram_1d();
  for (auto _ : state) benchmark::DoNotOptimize(compute_contour_spectrum(*v, m, h).area_mm2.data());
}

// What the workbench needs on opening a volume: gradient magnitudes, g_max, the 1D and the 2D
// histogram, from a fresh cache.
void total(benchmark::State& state, std::shared_ptr<const Volume> v) {
  for (auto _ : state) {
    auto a = std::make_unique<VolumeAnalysis>(v);
    benchmark::DoNotOptimize(a->histogram_1d().counts.data());
    benchmark::DoNotOptimize(a->histogram_2d().counts.data());
    state.PauseTiming();
    a.reset();  // freeing the cache is not part of the work
    state.ResumeTiming();
  }
}

void register_all(const std::string& name, std::shared_ptr<const Volume> v) {
  auto add = [&](const char* what, void (*f)(benchmark::State&, std::shared_ptr<const Volume>)) {
    benchmark::RegisterBenchmark((what + std::string("/") + name).c_str(), f, v)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->MeasureProcessCPUTime();
  };
  add("Gradient", gradient);
  add("GradientMagnitudes", gradient_magnitudes);
  add("GradientMax", gradient_max);
  add("NormalizedGradient", normalized_gradient);
  add("Histogram1D", histogram_1d);
  add("Histogram2D", histogram_2d);
  add("ContourSpectrum", contour_spectrum);
  add("Total", total);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  register_all("phantom_u8_256", phantom_u8_256());
  const std::string engine = std::string(TFWB_SHARED_DATA_DIR) + "/engine/engine.nii.gz";
  try {
    register_all("engine", std::make_shared<const Volume>(load_volume(engine)));
  } catch (const Error& e) {
    std::fprintf(stderr, "skipping the engine benchmarks: %s\n", e.what());
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
