// Rasterization speed: the 2D table (256 x 128) from 10 widgets, and the 1D table (256).
// Targets: 2D <= 1 ms, 1D <= 50 us (median). Run: build/bench/bench_rasterize
//   --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "widgets/edit_action.h"
#include "widgets/rasterize.h"

using namespace tfwb;

namespace {

WidgetStyle style(double r, double g, double b, double opacity) {
  WidgetStyle st;
  st.color = {r, g, b};
  st.opacity = opacity;
  return st;
}

// Ten typical widgets of every 2D kind, overlapping, as a person would place them on a CT.
TfDocument ten_widgets() {
  TfDocument doc;
  doc.channels.color = {{0.0, {0.2, 0.2, 0.8}}, {0.5, {0.9, 0.6, 0.3}}, {1.0, {1.0, 1.0, 0.9}}};
  doc.channels.opacity = {{0.0, {0, 0, 0}}, {0.3, {0.05, 0.05, 0.05}}, {1.0, {0.1, 0.1, 0.1}}};
  WidgetId id = 1;
  auto add = [&](WidgetShape shape, WidgetStyle st) { doc.widgets.push_back({id++, shape, st}); };
  add(Gaussian2D{0.3, 0.1, 0.08, 0.1, 0.0}, style(0.8, 0.5, 0.4, 0.3));
  add(Gaussian2D{0.7, 0.15, 0.06, 0.12, 0.4}, style(1.0, 1.0, 0.9, 0.6));
  add(Gaussian2D{0.5, 0.5, 0.15, 0.2, -0.3}, style(0.4, 0.8, 0.4, 0.2));
  add(Triangle2D{0.2, 0.3, 0.15, 0.9, 0.5}, style(0.9, 0.7, 0.6, 0.4));
  add(Triangle2D{0.5, 0.4, 0.2, 1.0, 0.5}, style(0.9, 0.9, 0.9, 0.5));
  add(Triangle2D{0.75, 0.25, 0.1, 0.8, 0.3}, style(0.6, 0.6, 1.0, 0.5));
  add(Box2D{0.1, 0.4, 0.0, 0.3, 0.3}, style(0.3, 0.3, 0.3, 0.1));
  add(Box2D{0.6, 0.95, 0.4, 0.9, 0.2}, style(1.0, 0.4, 0.4, 0.3));
  add(Ramp2D{0.0, 1.0, 0.05, 1.0, RampAxis::Gradient, false}, style(1.0, 1.0, 1.0, 0.2));
  add(Ramp2D{0.4, 0.6, 0.0, 1.0, RampAxis::Value, true}, style(0.5, 0.5, 1.0, 0.3));
  return doc;
}

TfDocument one_d() {
  TfDocument doc;
  for (int k = 0; k <= 8; ++k) {
    const double s = k / 8.0;
    doc.channels.color.push_back({s, {s, 0.5, 1.0 - s}});
    doc.channels.opacity.push_back({s, {0.1 * (k % 3), 0.1 * (k % 3), 0.1 * (k % 3)}});
  }
  doc.widgets.push_back({1, Gaussian1D{0.3, 0.05}, style(1, 0, 0, 0.5)});
  doc.widgets.push_back({2, Box1D{0.5, 0.7, 0.3}, style(0, 1, 0, 0.4)});
  doc.widgets.push_back({3, Ramp1D{0.8, 0.95}, style(1, 1, 1, 0.6)});
  return doc;
}

void BM_Rasterize2D_TenWidgets(benchmark::State& state) {
  const TfDocument doc = ten_widgets();
  for (auto _ : state) benchmark::DoNotOptimize(rasterize_2d(doc, 256, 128));
}
BENCHMARK(BM_Rasterize2D_TenWidgets)->Unit(benchmark::kMicrosecond);

void BM_Rasterize2D_TenWidgetsAndPaint(benchmark::State& state) {
  TfDocument doc = ten_widgets();
  apply(doc, PaintStroke{Brush{}, {{0.2, 0.2}, {0.5, 0.6}, {0.8, 0.3}}});
  for (auto _ : state) benchmark::DoNotOptimize(rasterize_2d(doc, 256, 128));
}
BENCHMARK(BM_Rasterize2D_TenWidgetsAndPaint)->Unit(benchmark::kMicrosecond);

void BM_Rasterize1D(benchmark::State& state) {
  const TfDocument doc = one_d();
  for (auto _ : state) benchmark::DoNotOptimize(rasterize_1d(doc, 256));
}
BENCHMARK(BM_Rasterize1D)->Unit(benchmark::kMicrosecond);

void BM_Rasterize1D_4096(benchmark::State& state) {
  const TfDocument doc = one_d();
  for (auto _ : state) benchmark::DoNotOptimize(rasterize_1d(doc, 4096));
}
BENCHMARK(BM_Rasterize1D_4096)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
