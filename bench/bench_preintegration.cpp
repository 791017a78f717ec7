// Pre-integration table builds: exact vs approximate vs local update (and the reference at small N).
//   build/bench/bench_preintegration --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// reports medians. "Build" allocates a fresh table (first-touch page faults included); "Rebuild"
// refills an existing one in place (update over [0, 1]), which is what an editor does.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "classify/preintegration/preintegration_table.h"
#include "tests/support/ct_like_tf.h"

namespace {

using tfwb::PreintegrationMethod;

using tfwb::test::ct_like_tf;

PreintegrationMethod method_of(int64_t m) { return static_cast<PreintegrationMethod>(m); }

void BM_Build(benchmark::State& state) {
  const tfwb::TfTable1D tf = ct_like_tf(static_cast<std::size_t>(state.range(0)), 1);
  for (auto _ : state) benchmark::DoNotOptimize(tfwb::build_preintegration_table(tf, 1.0, method_of(state.range(1))));
}

void BM_Rebuild(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const tfwb::TfTable1D a = ct_like_tf(n, 1), b = ct_like_tf(n, 2);
  tfwb::PreintegrationTable t = tfwb::build_preintegration_table(a, state.range(2) == 0 ? 1.0 : 1e3, method_of(state.range(1)));
  bool flip = false;
  for (auto _ : state) {
    tfwb::update_preintegration_table(t, flip ? a : b, 0.0, 1.0);
    flip = !flip;
    benchmark::DoNotOptimize(t.rgba.data());
  }
}

// One node edited at s = range(2) / 100: only the segments across its two bins are recomputed.
void BM_LocalUpdate(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  const tfwb::TfTable1D a = ct_like_tf(n, 1);
  tfwb::TfTable1D b = a;
  const std::size_t node = static_cast<std::size_t>(static_cast<double>(state.range(2)) / 100.0 * static_cast<double>(n - 1));
  b.entries[node].alpha = 0.5f * (b.entries[node].alpha + 1.0f);
  const tfwb::ScalarInterval r = *tfwb::changed_value_range(a, b);
  tfwb::PreintegrationTable t = tfwb::build_preintegration_table(a, 1.0, method_of(state.range(1)));
  bool flip = false;
  for (auto _ : state) {
    tfwb::update_preintegration_table(t, flip ? a : b, r.lo, r.hi);
    flip = !flip;
    benchmark::DoNotOptimize(t.rgba.data());
  }
}

constexpr int64_t kExact = static_cast<int64_t>(PreintegrationMethod::Exact);
constexpr int64_t kApprox = static_cast<int64_t>(PreintegrationMethod::Approximate);
constexpr int64_t kReference = static_cast<int64_t>(PreintegrationMethod::Reference);

void sizes(benchmark::internal::Benchmark* b, int64_t method, int64_t extra) {
  for (const int64_t n : {256, 1024, 4096}) b->Args({n, method, extra});
}

}  // namespace

// Args: N, method (0 exact, 1 approximate, 2 reference), extra.
BENCHMARK(BM_Build)->Apply([](auto* b) { sizes(b, kExact, 0); })->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Build)->Apply([](auto* b) { sizes(b, kApprox, 0); })->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Build)->Args({32, kReference, 0})->Args({64, kReference, 0})->Unit(benchmark::kMillisecond)->Iterations(1);
// extra 0: D = 1 voxel; 1: D = 1000 voxels (every slab optically thick).
BENCHMARK(BM_Rebuild)->Apply([](auto* b) { sizes(b, kExact, 0); })->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Rebuild)->Apply([](auto* b) { sizes(b, kApprox, 0); })->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_Rebuild)->Args({1024, kExact, 1})->Unit(benchmark::kMillisecond)->Iterations(1);
// extra: the edited node's position in percent of the value range.
BENCHMARK(BM_LocalUpdate)->Apply([](auto* b) { sizes(b, kExact, 50); })->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_LocalUpdate)->Apply([](auto* b) { sizes(b, kExact, 95); })->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_LocalUpdate)->Apply([](auto* b) { sizes(b, kApprox, 50); })->Unit(benchmark::kMillisecond)->Iterations(1);

BENCHMARK_MAIN();
