// A TF edit to the new frame: what the workbench does for the tables after a local edit (a
// control point or a widget dragged): rasterize the document's table, update the
// pre-integration table incrementally (preint), and upload what changed to a real GL context
// (OSMesa, as bench_render). The frame itself is not drawn. Each iteration switches the edit
// between two states, so every iteration is an edit.
//   build/bench/bench_tf_edit --benchmark_repetitions=9 --benchmark_report_aggregates_only=true
// gives medians; CPU is the process's CPU time (all threads), Time the wall time.
//   engine 1D: presets/engine_block.json (256 entries), one opacity control point moved in
//              value (point 2 at s = 0.48, or point 6 at s = 0.82)
//   phantom 2D: presets/phantom_head.json (256 x 128), the opacity of the skull triangle or of the
//              vessel Gaussian changed (by a factor 0.8)
// BM_UploadPreint times the texture upload alone (two precomputed tables sent in turn).
// Slab length: 2 slices per voxel (the presets' rate), l0 = 1 voxel, so D = l0 / 2. The
// "full rebuild" variants build the pre-integration table from scratch instead (as before
// incremental updates) and upload into the same textures.
#include <benchmark/benchmark.h>

#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "classify/preintegration/preintegration_update.h"
#include "classify/tf/corrected_tf_table.h"
#include "render/gl/gl_context.h"
#include "render/slicer/scene_data.h"
#include "render/slicer/slice_renderer.h"
#include "widgets/preset_json.h"
#include "widgets/rasterize.h"

namespace tfwb {
namespace {

constexpr double kL0 = 1.0;
constexpr double kSlabLength = 0.5 * kL0;

TfDocument preset_document(const char* name) { return load_preset(std::string(TFWB_SOURCE_DIR) + "/presets/" + name).document; }

// One GL context and renderer for the whole run; tables stay loaded between benchmarks of a kind.
struct Gl {
  std::unique_ptr<GlContext> context = create_osmesa_context();
  SliceRenderer renderer{*context};
};
Gl& gl() {
  static Gl g;
  g.context->make_current();
  return g;
}

// Post: the TF table only; PostCorrected: and the corrected TF table the renderer builds for
// the first frame after the edit (slab_corrected_tf_table, for the engine's slabs at VTK's
// 1-voxel error, D = 1.75 l0, read at its nearest entry; its upload of at most 256 KiB, in the
// renderer's draw, is not timed); Preint: the pre-integration table kept up to date
// (PreintegrationCache); PreintFullRebuild: the table built anew; Integrals: the TF's integrals
// kept up to date (classify/preintegration/preintegration_integrals.h), the workbench's default for 2D TFs.
enum class Table { Post, PostCorrected, Preint, PreintFullRebuild, Integrals };
constexpr double kCorrectedSlabLength = 1.75 * kL0;

void report(benchmark::State& state, std::size_t texels, std::size_t tables, bool reallocated) {
  state.counters["texels_uploaded"] = benchmark::Counter(static_cast<double>(texels), benchmark::Counter::kAvgIterations);
  state.counters["tables_updated"] = benchmark::Counter(static_cast<double>(tables), benchmark::Counter::kAvgIterations);
  state.counters["reallocated"] = benchmark::Counter(reallocated ? 1.0 : 0.0, benchmark::Counter::kAvgIterations);
}

// range(0): the opacity control point edited (index into the engine preset's opacity channel).
void BM_Edit1D(benchmark::State& state, Table table) {
  Gl& g = gl();
  TfDocument doc = preset_document("engine_block.json");
  auto& point = doc.channels.opacity.at(static_cast<std::size_t>(state.range(0)));
  const double a = point.value[0], b = 0.5 * (a + 1.0);
  PreintegrationCache cache;
  const auto upload = [&](std::size_t& texels, std::size_t& tables) {
    const TfTable1D tf = rasterize_1d(doc, doc.resolution.entries_1d, kL0);
    texels += g.renderer.set_transfer_function(tf).texels;
    if (table == Table::Post) return;
    if (table == Table::PostCorrected) {
      const std::optional<CorrectedTfTable> corrected = slab_corrected_tf_table(tf, kCorrectedSlabLength);
      if (corrected) ++tables;
      benchmark::DoNotOptimize(corrected);
      return;
    }
    if (table == Table::Integrals) {
      texels += g.renderer.set_preintegration(PreintegrationTexture::from_integrals(cache.integrals(tf, false))).texels;
      tables += cache.last_update().tables_updated;
      return;
    }
    const PreintegrationTable* t = nullptr;
    PreintegrationTable rebuilt;
    if (table == Table::Preint) {
      t = &cache.table(tf, kSlabLength);
      tables += cache.last_update().tables_updated;
    } else {
      rebuilt = build_preintegration_table(tf, kSlabLength);
      t = &rebuilt;
      ++tables;
    }
    texels += g.renderer.set_preintegration(PreintegrationTexture::from_table(*t)).texels;
  };
  std::size_t texels = 0, tables = 0;
  upload(texels, tables);  // the tables before the first edit: allocated and uploaded once
  g.renderer.finish();
  texels = tables = 0;
  bool flip = false;
  for (auto _ : state) {
    flip = !flip;
    point.value = {flip ? b : a, flip ? b : a, flip ? b : a};
    upload(texels, tables);
    g.renderer.finish();
  }
  report(state, texels, tables, false);
}

// range(0): the widget whose opacity changes (1: the skull triangle, 2: the vessel Gaussian).
void BM_Edit2D(benchmark::State& state, Table table) {
  Gl& g = gl();
  TfDocument doc = preset_document("phantom_head.json");
  WidgetStyle& style = doc.widgets.at(static_cast<std::size_t>(state.range(0))).style;
  const double a = style.opacity, b = 0.8 * a;
  PreintegrationCache cache;
  // As the workbench (scene/document_scene.cpp): the texture it showed before the last one is
  // filled again (its memory recycled), the last one kept while the new one is made.
  PreintegrationTexture shown, spare;
  const auto upload = [&](std::size_t& texels, std::size_t& tables) {
    const TfTable2D tf = rasterize_2d(doc, doc.resolution.value_bins, doc.resolution.gradient_bins, kL0);
    texels += g.renderer.set_transfer_function(tf).texels;
    if (table == Table::Post) return;
    if (table == Table::Integrals) {
      PreintegrationTexture texture = PreintegrationTexture::from_integrals(cache.integrals(tf, false), std::move(spare));
      tables += cache.last_update().tables_updated;
      texels += g.renderer.set_preintegration(texture).texels;
      spare = std::exchange(shown, std::move(texture));
      return;
    }
    const PreintegrationTable3D* t = nullptr;
    PreintegrationTable3D rebuilt;
    if (table == Table::Preint) {
      t = &cache.table(tf, kSlabLength, tf.gradient_bins);
      tables += cache.last_update().tables_updated;
    } else {
      rebuilt = build_preintegration_table_2d(tf, kSlabLength, tf.gradient_bins);
      t = &rebuilt;
      tables += tf.gradient_bins;
    }
    PreintegrationTexture texture = PreintegrationTexture::from_table(*t, false, std::move(spare));
    texels += g.renderer.set_preintegration(texture).texels;
    spare = std::exchange(shown, std::move(texture));
  };
  std::size_t texels = 0, tables = 0;
  upload(texels, tables);
  // One edit there and back, untimed: as in a workbench session, a texture is shown and one
  // waits to be refilled (the first two have none to recycle).
  for (const double opacity : {b, a}) {
    style.opacity = opacity;
    upload(texels, tables);
  }
  g.renderer.finish();
  texels = tables = 0;
  bool flip = false;
  for (auto _ : state) {
    flip = !flip;
    style.opacity = flip ? b : a;
    upload(texels, tables);
    g.renderer.finish();
  }
  report(state, texels, tables, false);
}

// The upload alone: two pre-integration textures (before and after the edit) sent in turn, so
// only the comparison with the renderer's copy and the GL upload of the changed box are timed.
void BM_UploadPreint(benchmark::State& state, bool two_d) {
  Gl& g = gl();
  PreintegrationTexture before, after;
  if (two_d) {
    TfDocument doc = preset_document("phantom_head.json");
    const auto table = [&] {
      return PreintegrationTexture::from_table(build_preintegration_table_2d(
          rasterize_2d(doc, doc.resolution.value_bins, doc.resolution.gradient_bins, kL0), kSlabLength, doc.resolution.gradient_bins));
    };
    before = table();
    doc.widgets.at(1).style.opacity *= 0.8;
    after = table();
  } else {
    TfDocument doc = preset_document("engine_block.json");
    const auto table = [&] {
      return PreintegrationTexture::from_table(build_preintegration_table(rasterize_1d(doc, doc.resolution.entries_1d, kL0), kSlabLength));
    };
    before = table();
    doc.channels.opacity.at(2).value = {0.5, 0.5, 0.5};
    after = table();
  }
  g.renderer.set_preintegration(before);
  g.renderer.finish();
  std::size_t texels = 0;
  bool flip = false;
  for (auto _ : state) {
    flip = !flip;
    texels += g.renderer.set_preintegration(flip ? after : before).texels;
    g.renderer.finish();
  }
  report(state, texels, 0, false);
}

}  // namespace
}  // namespace tfwb

using tfwb::BM_Edit1D;
using tfwb::BM_Edit2D;
using tfwb::BM_UploadPreint;
using tfwb::Table;
BENCHMARK_CAPTURE(BM_Edit1D, post, Table::Post)->Arg(2)->Arg(6)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Edit1D, preint, Table::Preint)->Arg(2)->Arg(6)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Edit1D, preint_full_rebuild, Table::PreintFullRebuild)->Arg(2)->Arg(6)->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Edit1D, integrals, Table::Integrals)->Arg(2)->Arg(6)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Edit1D, post_corrected, Table::PostCorrected)->Arg(2)->Arg(6)->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Edit2D, integrals, Table::Integrals)->Arg(1)->Arg(2)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Edit2D, post, Table::Post)->Arg(1)->Arg(2)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Edit2D, preint, Table::Preint)->Arg(1)->Arg(2)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond)->Iterations(4);
BENCHMARK_CAPTURE(BM_Edit2D, preint_full_rebuild, Table::PreintFullRebuild)->Arg(1)->MeasureProcessCPUTime()
    ->Unit(benchmark::kMillisecond)->Iterations(2);

BENCHMARK_CAPTURE(BM_UploadPreint, table_1d, false)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_UploadPreint, table_2d, true)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond)->Iterations(6);

BENCHMARK_MAIN();
