// What a TF edit costs the thread that calls DocumentScene::prepare (the workbench's UI thread):
// the phantom with presets/phantom_head.json (a 2D TF, 256 x 128 table) at its 2 slices per
// voxel, one widget moved per iteration, prepare() timed (wall clock: the builds use every core).
//   build/bench/bench_document_scene --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// preint_integrals brings the 2D TF's integrals up to date inside prepare() (the default for 2D
// TFs); preint_synchronous builds the pre-integration table inside prepare(); preint_background hands
// it to the worker and returns (the wait for the worker is not timed; install_ms is the later
// prepare() that installs the table; ready_ms the wall time from the edit's prepare() until the
// worker's table is ready, incremental since the last build); preclass_synchronous pre-classifies
// the 128^3 voxels.
// Fixed iterations: the untimed wait for the worker would make the default iteration search run
// for hours.
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>

#include "classify/io/synthetic_volumes.h"
#include "scene/document_scene.h"
#include "widgets/edit_action.h"
#include "widgets/preset_json.h"

namespace {

using namespace tfwb;

enum class Case { PreintIntegrals, PreintSynchronous, PreintBackground, PreclassSynchronous };

// The phantom and its gradients, made once for every run.
VolumeAnalysis& phantom() {
  static VolumeAnalysis analysis(make_synthetic("synthetic:phantom"));
  return analysis;
}

void BM_PrepareAfterATfEdit(benchmark::State& state, Case which) {
  VolumeAnalysis& analysis = phantom();
  TfDocument doc = load_preset(std::string(TFWB_SOURCE_DIR) + "/presets/phantom_head.json").document;
  FrameSettings settings = frame_settings_for(doc.render);
  if (which == Case::PreclassSynchronous) settings.mode = RenderMode::Preclass;
  settings.width = 576, settings.height = 739;  // the workbench's render view at 1280x800
  DocumentScene scene(analysis);
  scene.set_background_tables(which == Case::PreintBackground);
  if (which != Case::PreintIntegrals)
    scene.set_preintegration_sources({.tf_1d = PreintegrationSource::Table, .tf_2d = PreintegrationSource::Table});
  scene.set_document(doc);
  scene.prepare(settings);
  scene.wait_for_tables();
  scene.prepare(settings);

  double install_ms = 0.0, ready_ms = 0.0;
  int step = 0;
  for (auto _ : state) {
    state.PauseTiming();
    Widget w = doc.widgets.front();  // the skin triangle, moved back and forth
    std::get<Triangle2D>(w.shape).apex_s += (step++ % 2 ? -0.01 : 0.01);
    apply(doc, SetWidget{w});
    scene.set_document(doc);  // rasterizes the 2D TF (not timed: the same in every case)
    state.ResumeTiming();
    const auto edited = std::chrono::steady_clock::now();
    const SceneData* scene_data = &scene.prepare(settings);
    benchmark::DoNotOptimize(scene_data);
    state.PauseTiming();
    if (scene.preintegration_pending()) {
      scene.wait_for_tables();
      const auto start = std::chrono::steady_clock::now();
      ready_ms += std::chrono::duration<double, std::milli>(start - edited).count();
      scene.prepare(settings);
      install_ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }
    state.ResumeTiming();
  }
  state.counters["install_ms"] = benchmark::Counter(install_ms / static_cast<double>(state.iterations()));
  state.counters["ready_ms"] = benchmark::Counter(ready_ms / static_cast<double>(state.iterations()));
  state.counters["nodes_updated"] = benchmark::Counter(double(scene.build_counts().last_preintegration.tables_updated));
}

}  // namespace

BENCHMARK_CAPTURE(BM_PrepareAfterATfEdit, preint_integrals, Case::PreintIntegrals)
    ->Iterations(20)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_PrepareAfterATfEdit, preint_synchronous, Case::PreintSynchronous)
    ->Iterations(4)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_PrepareAfterATfEdit, preint_background, Case::PreintBackground)
    ->Iterations(4)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_PrepareAfterATfEdit, preclass_synchronous, Case::PreclassSynchronous)
    ->Iterations(4)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

BENCHMARK_MAIN();
