// Empty-space skipping: what a TF change costs (brick visibility + boxes), what a frame's
// geometry costs, and frame time with skipping off and on, at 512 x 512 on the engine CT
// (presets/engine_block.json, 1D) and on synthetic:phantom at 256^3 (presets/phantom_head.json,
// its 2D TF), with and without early ray termination. Frames are medians of 5 (glFinish).
//   build/bench/bench_skipping --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "classify/analysis/brick_occupancy.h"
#include "classify/analysis/gradient.h"
#include "classify/io/synthetic_volumes.h"
#include "classify/io/volume_io.h"
#include "classify/preintegration/preintegration_2d.h"
#include "classify/preintegration/preintegration_table.h"
#include "render/gl/gl_context.h"
#include "render/slicer/brick_boxes.h"
#include "render/slicer/slab_passes.h"
#include "render/slicer/slice_geometry.h"
#include "render/slicer/slice_renderer.h"
#include "widgets/preset_json.h"
#include "widgets/rasterize.h"

namespace tfwb {
namespace {

constexpr int kImageSize = 512;

struct SkipScene {
  std::string skip;  // why the scene is missing, if it is
  std::optional<Volume> volume;
  ScalarField field;
  GradientVolume gradients;
  std::optional<TfTable1D> tf_1d;
  std::optional<TfTable2D> tf_2d;
  std::optional<BrickRanges> bricks;

  SceneData scene(const PreintegrationTexture* table = nullptr) const {
    return {.volume = &field, .gradients = &gradients, .tf_1d = tf_1d ? &*tf_1d : nullptr,
            .tf_2d = tf_2d ? &*tf_2d : nullptr, .preintegration = table};
  }
  FrameSettings settings(RenderMode mode, bool shading, double rate, EmptySpaceSkipping skipping) const {
    FrameSettings s;
    s.mode = mode;
    s.shading = shading;
    s.width = s.height = kImageSize;
    s.slices_per_voxel = rate;
    s.skipping = skipping;
    return s;
  }
};

SkipScene load_scene_from(const std::string& volume_spec, const char* preset_name, bool two_d) {
  SkipScene s;
  if (volume_spec.rfind("synthetic:", 0) != 0 && !std::filesystem::exists(volume_spec)) {
    s.skip = volume_spec + " not found";
    return s;
  }
  s.volume = load_volume(volume_spec);
  const Preset preset = load_preset(std::filesystem::path(TFWB_SOURCE_DIR) / "presets" / preset_name);
  s.field = ScalarField::from_volume(*s.volume, preset.document.window ? *preset.document.window : s.volume->default_window());
  const double l0 = s.field.min_spacing_mm();
  const auto& r = preset.document.resolution;
  if (two_d) s.tf_2d = rasterize_2d(preset.document, r.value_bins, r.gradient_bins, l0);
  else s.tf_1d = rasterize_1d(preset.document, r.entries_1d, l0);
  const GradientField g = GradientField::compute(*s.volume);
  s.gradients = GradientVolume::from_field(g, g.percentile(kDefaultGradientPercentile));
  s.bricks = brick_ranges(s.field.dims, s.field.s);
  add_gradient_ranges(*s.bricks, s.gradients.texels);
  return s;
}

SkipScene& engine() {
  static SkipScene s =
      load_scene_from((std::filesystem::path(TFWB_SHARED_DATA_DIR) / "engine" / "engine.nii.gz").string(), "engine_block.json", false);
  return s;
}
SkipScene& phantom() {
  static SkipScene s = load_scene_from("synthetic:phantom:256", "phantom_head.json", true);
  return s;
}
SkipScene& scene_of(int index) { return index == 0 ? engine() : phantom(); }
const char* scene_label(int index) { return index == 0 ? "engine" : "phantom256-2d"; }

// A TF change: the bricks' visibility and the boxes made of them.
void BM_VisibilityAfterTfChange(benchmark::State& state) {
  SkipScene& s = scene_of(static_cast<int>(state.range(0)));
  if (!s.skip.empty()) return state.SkipWithError(s.skip.c_str());
  std::size_t boxes = 0;
  double fraction = 0.0;
  for (auto _ : state) {
    const auto visible = s.tf_2d ? visible_bricks(*s.bricks, *s.tf_2d) : visible_bricks(*s.bricks, *s.tf_1d);
    const auto b = visible_boxes(*s.bricks, visible, s.field.spacing_mm);
    boxes = b.size();
    fraction = double(std::count(visible.begin(), visible.end(), 1)) / double(visible.size());
    benchmark::DoNotOptimize(b.data());
  }
  state.SetLabel(scene_label(static_cast<int>(state.range(0))));
  state.counters["bricks"] = double(s.bricks->brick_count());
  state.counters["visible"] = fraction;
  state.counters["boxes"] = double(boxes);
}
BENCHMARK(BM_VisibilityAfterTfChange)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// A frame's slice polygons: whole slices, and cut to the visible boxes (1 slice per voxel);
// range(2) 1: the boxes' polygons split into the three passes' ring and interior
// (render/slicer/slab_passes.h).
void BM_FrameGeometry(benchmark::State& state) {
  SkipScene& s = scene_of(static_cast<int>(state.range(0)));
  if (!s.skip.empty()) return state.SkipWithError(s.skip.c_str());
  const bool boxed = state.range(1) != 0, passes = state.range(2) != 0;
  const FrameSettings settings = s.settings(RenderMode::Post, false, 1.0, EmptySpaceSkipping::On);
  const glm::dvec3 extent = s.field.extent_mm();
  const CameraFrame frame = make_camera_frame(settings.camera, extent, s.field.spacing_mm, kImageSize, kImageSize);
  const double spacing = slice_spacing_mm(settings, extent, s.field.spacing_mm);
  const auto visible = s.tf_2d ? visible_bricks(*s.bricks, *s.tf_2d) : visible_bricks(*s.bricks, *s.tf_1d);
  const auto boxes = visible_boxes(*s.bricks, visible, s.field.spacing_mm);
  const double margin = 2.0 * frame.half_width / frame.width;
  std::size_t vertices = 0;
  for (auto _ : state) {
    const SliceStack stack = covering_slices(extent, frame, spacing, margin);
    if (passes) {
      const SlabPassTriangles split = split_slab_passes(extent, stack, box_slice_polygons(extent, frame, stack, boxes, margin), margin / 8.0);
      vertices = (split.exit_ring.size() + split.interior.size() + split.entry_ring.size()) / 3;
    } else {
      vertices = boxed ? box_slice_triangles(extent, frame, stack, boxes, margin).xyz.size() / 3 : slice_triangles(stack).size() / 3;
    }
    benchmark::DoNotOptimize(vertices);
  }
  state.SetLabel(std::string(scene_label(static_cast<int>(state.range(0)))) + (boxed ? " boxes" : " whole") +
                 (passes ? ", three passes" : ""));
  state.counters["vertices"] = double(vertices);
}
// The passes split only skipping frames' polygons (boxed).
BENCHMARK(BM_FrameGeometry)->ArgsProduct({{0, 1}, {0, 1}, {0}})->Args({0, 1, 1})->Args({1, 1, 1})->Unit(benchmark::kMillisecond);

// Frame time at 1 slice per voxel, post and preint, unshaded and shaded, skipping off and on,
// early ray termination off and on; range(5) 0 turns the three passes of whole-cell slabs off
// (FrameSettings::interior_slabs), 2 keeps them but corrects every interior post fragment's
// opacity instead of reading it from the corrected table (FrameSettings::corrected_tf_table);
// both registered for the A/B only; range(6) 0 draws several samples per slab
// (kAutomaticSamplesPerSlab, at 1 sample per voxel), 1 one. "CPU" is the whole process's CPU
// time (llvmpipe's threads included): steadier than wall time on a loaded machine.
void BM_Frame(benchmark::State& state) {
  SkipScene& s = scene_of(static_cast<int>(state.range(0)));
  if (!s.skip.empty()) return state.SkipWithError(s.skip.c_str());
  const auto mode = state.range(1) == 0 ? RenderMode::Post : RenderMode::Preint;
  const bool shading = state.range(2) != 0;
  const auto skipping = state.range(3) != 0 ? EmptySpaceSkipping::On : EmptySpaceSkipping::Off;
  FrameSettings settings = s.settings(mode, shading, 1.0, skipping);
  settings.early_termination.enabled = state.range(4) != 0;
  settings.interior_slabs = state.range(5) != 0;
  settings.corrected_tf_table = state.range(5) != 2;
  settings.samples_per_slab = state.range(6) == 0 ? kAutomaticSamplesPerSlab : 1;
  const double spacing = sample_spacing_mm(settings, s.field.extent_mm(), s.field.spacing_mm);
  std::optional<PreintegrationTexture> table;
  if (mode == RenderMode::Preint)
    table = s.tf_2d ? PreintegrationTexture::from_table(build_preintegration_table_2d(*s.tf_2d, spacing, 32))
                    : PreintegrationTexture::from_table(build_preintegration_table(*s.tf_1d, spacing));
  const auto context = create_osmesa_context();
  SliceRenderer renderer(*context);
  load_scene(renderer, s.scene(table ? &*table : nullptr), settings);
  FrameInfo info = renderer.draw(settings);  // compiles the shader variant
  renderer.finish();
  for (auto _ : state) {
    info = renderer.draw(settings);
    renderer.finish();
  }
  // Appended piece by piece: GCC 12 warns (-Wrestrict, falsely) on a literal + a temporary string.
  std::string label = scene_label(static_cast<int>(state.range(0)));
  label += std::string(" ") + mode_name(mode);
  if (shading) label += " shaded";
  label += info.skipped_empty_space ? " skipping" : " whole";
  if (info.termination_checks > 0) label += " early-termination";
  if (!info.interior_slab_passes) label += " clipping every slab";
  if (info.corrected_tf_entries > 0) label += " corrected TF table";
  if (info.samples_per_slab > 1) {
    label += ' ';
    label += std::to_string(info.samples_per_slab);
    label += " samples per slab";
  }
  state.SetLabel(label);
  state.counters["slices"] = info.slice_count;
  state.counters["samples_per_slab"] = info.samples_per_slab;
  state.counters["visible"] = info.visible_brick_fraction;
}
void frame_options(benchmark::internal::Benchmark* b) {
  b->Iterations(1)->Repetitions(5)->ReportAggregatesOnly(true)->MeasureProcessCPUTime()->UseRealTime()->Unit(
      benchmark::kMillisecond);
}
BENCHMARK(BM_Frame)->ArgsProduct({{0, 1}, {0, 1}, {0, 1}, {0, 1}, {0, 1}, {1}, {1}})->Apply(frame_options);
// The three passes off, for the A/B: both scenes, post and preint shaded, whole and skipping.
BENCHMARK(BM_Frame)->ArgsProduct({{0, 1}, {0, 1}, {0, 1}, {0, 1}, {0}, {0}, {1}})->Apply(frame_options);
// Post with the passes but per-fragment opacity correction, for the A/B.
BENCHMARK(BM_Frame)->ArgsProduct({{0, 1}, {0}, {0, 1}, {1}, {0}, {2}, {1}})->Apply(frame_options);
// Several samples per slab against one, skipping on, for the A/B (with the rows of range(6) 1).
BENCHMARK(BM_Frame)->ArgsProduct({{0, 1}, {0, 1}, {0, 1}, {0, 1}, {0}, {1}, {0}})->Apply(frame_options);

}  // namespace
}  // namespace tfwb

BENCHMARK_MAIN();
