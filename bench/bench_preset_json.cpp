// Saving and loading presets: a document with a painted 256 x 128 layer (1.4 MB of JSON, nearly
// all of it the base64 cells) and one without paint (the shipped presets' size).
// Run: build/bench/bench_preset_json --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <string>

#include "widgets/paint_layer.h"
#include "widgets/preset_json.h"

using namespace tfwb;

namespace {

Preset painted(bool with_paint) {
  Preset p;
  p.name = "bench";
  p.description = "default document with a painted layer";
  p.document = default_document();
  if (with_paint) {
    PaintLayer& l = p.document.paint;
    l.width = 256, l.height = 128;
    l.cells.assign(l.width * l.height, PaintCell{});
    Brush b;
    b.radius = 0.3;
    paint_stroke(l, b, {{0.2, 0.2}, {0.8, 0.7}});
  }
  return p;
}

void to_json(benchmark::State& state, bool with_paint) {
  const Preset p = painted(with_paint);
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string text = preset_to_json(p);
    bytes = text.size();
    benchmark::DoNotOptimize(text.data());
  }
  state.counters["json_bytes"] = double(bytes);
}

void from_json(benchmark::State& state, bool with_paint) {
  const std::string text = preset_to_json(painted(with_paint));
  for (auto _ : state) benchmark::DoNotOptimize(preset_from_json(text, "bench").document.paint.cells.data());
  state.counters["json_bytes"] = double(text.size());
}

}  // namespace

BENCHMARK_CAPTURE(to_json, painted_256x128, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(from_json, painted_256x128, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(to_json, no_paint, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(from_json, no_paint, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
