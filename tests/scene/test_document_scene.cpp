// The scene a TF document makes (scene/document_scene.h): each part is computed once and again only
// when what it depends on changed, and what the renderer draws from it equals a scene loaded
// from scratch. With background tables, the table built on the worker is the synchronous one,
// and an edit during a build never lets the stale table through.
#include <gtest/gtest.h>

#include <atomic>
#include <condition_variable>
#include <future>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "classify/io/synthetic_volumes.h"
#include "render/gl/gl_context.h"
#include "render/slicer/slice_renderer.h"
#include "scene/document_scene.h"
#include "support/scene_documents.h"
#include "support/test_preintegration_support.h"
#include "scene/latest_job_worker.h"
#include "widgets/edit_action.h"
#include "widgets/rasterize.h"

namespace tfwb {
namespace {

using test::move_triangle;
using test::ramp_document;
using test::triangle_document;

// Tables for both TF kinds: what the tests of the table's background builds ask for (2D TFs
// default to integrals, which need no worker).
const PreintegrationSources kTables{.tf_1d = PreintegrationSource::Table, .tf_2d = PreintegrationSource::Table};

FrameSettings small_frame(RenderMode mode) {
  FrameSettings s;
  s.mode = mode;
  s.width = s.height = 24;
  return s;
}

TEST(DocumentScene, GradientsOnceAndThePreintegrationTableOnlyWhenTheTfOrTheSpacingChanged) {
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:24"));
  DocumentScene scene(analysis);
  scene.set_preintegration_sources(kTables);
  TfDocument doc = triangle_document();
  scene.set_document(doc);
  FrameSettings preint = small_frame(RenderMode::Preint);
  scene.prepare(preint);
  EXPECT_TRUE(scene.tf_is_2d());
  auto counts = scene.build_counts();
  EXPECT_EQ(counts.field, 1);
  EXPECT_EQ(counts.tf, 1);
  EXPECT_EQ(counts.gradients, 1);  // the 2D TF reads g
  EXPECT_EQ(counts.preintegration, 1);

  // The camera turns (the spacing of rate-based slices does not change), render settings change:
  // nothing is rebuilt.
  preint.camera.azimuth_deg += 40.0;
  apply(doc, SetRenderSettings{RenderSettings{.shading = false}});
  apply(doc, Select{{doc.widgets.back().id}});
  scene.set_document(doc);
  scene.prepare(preint);
  counts = scene.build_counts();
  EXPECT_EQ(counts.tf, 1);
  EXPECT_EQ(counts.preintegration, 1);
  EXPECT_EQ(counts.gradients, 1);

  // Another slice rate: a new table, same TF.
  preint.slices_per_voxel = 0.5;
  scene.prepare(preint);
  EXPECT_EQ(scene.build_counts().preintegration, 2);
  EXPECT_EQ(scene.build_counts().tf, 1);

  // A TF edit: the TF and the table are rebuilt, the gradients are not.
  Widget w = doc.widgets.back();
  std::get<Triangle2D>(w.shape).apex_s = 0.5;
  apply(doc, SetWidget{w});
  scene.set_document(doc);
  scene.prepare(preint);
  counts = scene.build_counts();
  EXPECT_EQ(counts.tf, 2);
  EXPECT_EQ(counts.preintegration, 3);
  EXPECT_EQ(counts.gradients, 1);
  EXPECT_EQ(counts.field, 1);

  // A new window rebuilds the field only.
  apply(doc, SetWindow{ValueWindow{-500.0, 1000.0}});
  scene.set_document(doc);
  scene.prepare(preint);
  counts = scene.build_counts();
  EXPECT_EQ(counts.field, 2);
  EXPECT_EQ(counts.tf, 2);
  EXPECT_EQ(counts.preintegration, 3);
}

TEST(DocumentScene, TheTableFollowsTheDocumentAndIsOneDimensionalWithoutTwoDimensionalWidgets) {
  VolumeAnalysis analysis(make_synthetic("synthetic:sphere:16"));
  DocumentScene scene(analysis);
  TfDocument doc = ramp_document();
  scene.set_document(doc);
  const SceneData& data = scene.prepare(small_frame(RenderMode::Post));
  ASSERT_NE(data.tf_1d, nullptr);
  EXPECT_EQ(data.tf_2d, nullptr);
  EXPECT_EQ(data.gradients, nullptr) << "unshaded post with a 1D TF needs no gradients";
  const TfTable1D expected = rasterize_1d(doc, doc.resolution.entries_1d, scene.l0_mm());
  ASSERT_EQ(data.tf_1d->entries.size(), expected.entries.size());
  for (std::size_t i = 0; i < expected.entries.size(); ++i) EXPECT_EQ(data.tf_1d->entries[i].alpha, expected.entries[i].alpha);
  EXPECT_EQ(data.tf_1d->l0, 1.0);
}

TEST(DocumentScene, UploadingOnlyTheChangesDrawsWhatAFreshSceneDraws) {
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:24"));
  const auto context = create_osmesa_context();
  DocumentScene scene(analysis);
  SliceRenderer renderer(*context);
  TfDocument doc = triangle_document();
  for (const RenderMode mode : {RenderMode::Preint, RenderMode::Post, RenderMode::Preclass, RenderMode::Preint}) {
    // Each pass edits the TF, then draws through the long-lived scene and renderer.
    Widget w = doc.widgets.back();
    std::get<Triangle2D>(w.shape).top_width += 0.05;
    apply(doc, SetWidget{w});
    FrameSettings settings = small_frame(mode);
    settings.shading = true;
    scene.set_document(doc);
    scene.prepare(settings);
    scene.upload(renderer, settings);
    const RgbaImage incremental = renderer.render(settings);

    DocumentScene fresh_scene(analysis);
    SliceRenderer fresh_renderer(*context);
    fresh_scene.set_document(doc);
    load_scene(fresh_renderer, fresh_scene.prepare(settings), settings);
    const RgbaImage fresh = fresh_renderer.render(settings);
    EXPECT_EQ(compare_images(incremental, fresh).max_abs, 0.0) << mode_name(mode);
    double sum = 0.0;
    for (float v : fresh.pixels) sum += v;
    EXPECT_GT(sum, 1.0) << mode_name(mode) << ": the triangle shows";
  }
}

// After a control point moves, the table the scene updates in place equals one built from scratch.
// The scene knows a renderer by its serial, not its address: a renderer made in the place of
// the one the scene uploaded to gets every part again.
TEST(DocumentScene, ARendererMadeWhereTheLastOneWasGetsEverything) {
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:24"));
  const auto context = create_osmesa_context();
  DocumentScene scene(analysis);
  scene.set_document(triangle_document());
  const FrameSettings settings = small_frame(RenderMode::Preclass);
  scene.prepare(settings);
  std::optional<SliceRenderer> renderer;
  renderer.emplace(*context);
  scene.upload(*renderer, settings);
  const RgbaImage first = renderer->render(settings);
  const SliceRenderer* address = &*renderer;
  renderer.emplace(*context);
  ASSERT_EQ(&*renderer, address);
  scene.upload(*renderer, settings);
  EXPECT_EQ(renderer->render(settings).pixels, first.pixels);
}

TEST(DocumentScene, PreintegrationTableAfterATfEditEqualsAFullBuild) {
  VolumeAnalysis analysis(make_synthetic("synthetic:sphere:16"));
  DocumentScene scene(analysis);
  TfDocument doc;
  doc.channels.opacity = {{0.2, {0.0, 0.0, 0.0}}, {0.5, {0.4, 0.4, 0.4}}, {0.9, {0.7, 0.7, 0.7}}};
  doc.channels.color = {{0.0, {0.2, 0.4, 1.0}}, {1.0, {1.0, 0.6, 0.1}}};
  const FrameSettings preint = small_frame(RenderMode::Preint);
  scene.set_document(doc);
  scene.prepare(preint);
  apply(doc, MoveControlPoint{.channel = Channel::Opacity, .index = 1, .point = {0.55, {0.9, 0.9, 0.9}}});
  scene.set_document(doc);
  const SceneData& data = scene.prepare(preint);
  ASSERT_NE(data.preintegration, nullptr);
  const double length = slice_spacing_mm(preint, scene.field().extent_mm(), scene.field().spacing_mm);
  const PreintegrationTable full = build_preintegration_table(rasterize_1d(doc, doc.resolution.entries_1d, scene.l0_mm()), length);
  EXPECT_EQ(data.preintegration->rgba, full.rgba);
  EXPECT_EQ(scene.build_counts().preintegration, 2);
}

TEST(DocumentScene, FrameSettingsComeFromTheDocumentsRenderSettings) {
  RenderSettings r;
  r.mode = RenderMode::Iso;
  r.shading = false;
  r.surface_scalar = false;
  r.slices_per_voxel = 3.0;
  r.iso_value = 0.25;
  r.light_direction = {0.0, 1.0, 0.0};
  const FrameSettings f = frame_settings_for(r);
  EXPECT_EQ(f.mode, RenderMode::Iso);
  EXPECT_FALSE(f.shading);
  EXPECT_FALSE(f.surface_scalar);
  EXPECT_EQ(f.slices_per_voxel, 3.0);
  EXPECT_EQ(f.iso_value, 0.25);
  EXPECT_EQ(f.local_shading.light_in_view, glm::dvec3(0.0, 1.0, 0.0));
  EXPECT_EQ(f.samples_per_slab, kAutomaticSamplesPerSlab);  // the document's rate is of samples
}

// With several samples per slab the table is for one sample's length, not the slices'.
TEST(DocumentScene, ThePreintegrationTableIsForTheSampleSpacing) {
  VolumeAnalysis analysis(make_synthetic("synthetic:sphere:16"));
  DocumentScene scene(analysis);
  TfDocument doc = ramp_document();
  scene.set_document(doc);
  FrameSettings preint = small_frame(RenderMode::Preint);
  preint.samples_per_slab = 4;
  const SceneData& data = scene.prepare(preint);
  ASSERT_NE(data.preintegration, nullptr);
  const glm::dvec3 extent = scene.field().extent_mm(), spacing = scene.field().spacing_mm;
  EXPECT_DOUBLE_EQ(data.preintegration->segment_length_mm, sample_spacing_mm(preint, extent, spacing));
  EXPECT_DOUBLE_EQ(4.0 * data.preintegration->segment_length_mm, slice_spacing_mm(preint, extent, spacing));
}

// The table a synchronous scene makes for `doc` and `settings`.
PreintegrationTexture synchronous_table(VolumeAnalysis& analysis, const TfDocument& doc, const FrameSettings& settings,
                                        PreintegrationSources sources = kTables) {
  DocumentScene scene(analysis);
  scene.set_preintegration_sources(sources);
  scene.set_document(doc);
  return *scene.prepare(settings).preintegration;
}

void expect_same_table(const PreintegrationTexture& a, const PreintegrationTexture& b) {
  EXPECT_EQ(a.integrals, b.integrals);
  EXPECT_EQ(a.size, b.size);
  EXPECT_EQ(a.gradient_bins, b.gradient_bins);
  EXPECT_EQ(a.segment_length_mm, b.segment_length_mm);
  EXPECT_TRUE(a.rgba == b.rgba) << "the tables differ";
  EXPECT_TRUE(a.indirect_rgba == b.indirect_rgba) << "the indirect tables differ";
}

// Moves the document's triangle: a 2D TF edit.
TEST(DocumentScene, ABackgroundTableIsPendingUntilBuiltAndThenEqualsTheSynchronousOne) {
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:24"));
  TfDocument doc_1d;
  doc_1d.channels.opacity = {{0.2, {0.0, 0.0, 0.0}}, {0.9, {0.7, 0.7, 0.7}}};
  FrameSettings translucent = small_frame(RenderMode::Preint);
  translucent.global_light.model = LightingModel::Translucent;  // the table with its indirect channels
  const struct {
    const char* name;
    TfDocument doc;
    FrameSettings settings;
  } cases[] = {{"2D TF", triangle_document(), small_frame(RenderMode::Preint)},
               {"2D TF, translucent", triangle_document(), translucent},
               {"1D TF", doc_1d, small_frame(RenderMode::Preint)}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    DocumentScene scene(analysis);
    scene.set_preintegration_sources(kTables);
    scene.set_background_tables(true);
    scene.set_document(c.doc);
    const SceneData& pending = scene.prepare(c.settings);
    EXPECT_TRUE(scene.preintegration_pending());
    EXPECT_EQ(pending.preintegration, nullptr);
    EXPECT_TRUE(pending.tf_1d || pending.tf_2d) << "the TF is there to draw post meanwhile";
    const std::uint64_t before = scene.generation();

    scene.wait_for_tables();
    const SceneData& built = scene.prepare(c.settings);
    EXPECT_FALSE(scene.preintegration_pending());
    ASSERT_NE(built.preintegration, nullptr);
    EXPECT_NE(scene.generation(), before) << "the installed table makes the view redraw";
    expect_same_table(*built.preintegration, synchronous_table(analysis, c.doc, c.settings));
    EXPECT_EQ(scene.build_counts().preintegration, 1);
    EXPECT_EQ(scene.build_counts().background_builds, 1u);

    // Nothing changed: nothing is built again; post needs no table and waits for none.
    scene.prepare(c.settings);
    scene.prepare(small_frame(RenderMode::Post));
    EXPECT_FALSE(scene.preintegration_pending());
    EXPECT_EQ(scene.build_counts().background_builds, 1u);
  }
}

TEST(DocumentScene, EditsDuringABackgroundBuildNeverInstallTheStaleTable) {
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:24"));
  const FrameSettings preint = small_frame(RenderMode::Preint);
  TfDocument doc = triangle_document();
  DocumentScene scene(analysis);
  scene.set_preintegration_sources(kTables);
  scene.set_background_tables(true);
  scene.set_document(doc);
  scene.prepare(preint);
  scene.wait_for_tables();  // the first TF's table is done but not installed yet

  // Two quick edits: the finished table and the one of the middle TF are stale.
  move_triangle(doc, 0.6);
  scene.set_document(doc);
  EXPECT_EQ(scene.prepare(preint).preintegration, nullptr) << "the table of the TF before the edit";
  EXPECT_TRUE(scene.preintegration_pending());
  move_triangle(doc, 0.5);
  scene.set_document(doc);
  EXPECT_EQ(scene.prepare(preint).preintegration, nullptr);
  EXPECT_TRUE(scene.preintegration_pending());

  scene.wait_for_tables();
  const SceneData& built = scene.prepare(preint);
  ASSERT_NE(built.preintegration, nullptr);
  expect_same_table(*built.preintegration, synchronous_table(analysis, doc, preint));
  const auto counts = scene.build_counts();
  EXPECT_EQ(counts.preintegration, 1) << "only the last TF's table was installed";
  // The first build ran to its end; the middle one ran only if the worker took it before the
  // last edit came.
  EXPECT_GE(counts.background_builds, 2u);
  EXPECT_LE(counts.background_builds, 3u);

  // A new slice rate while in post: the table is asked for when preint draws again.
  FrameSettings finer = preint;
  finer.slices_per_voxel = 2.0;
  scene.prepare(small_frame(RenderMode::Post));
  EXPECT_EQ(scene.prepare(finer).preintegration, nullptr);
  scene.wait_for_tables();
  expect_same_table(*scene.prepare(finer).preintegration, synchronous_table(analysis, doc, finer));
}

// Background builds update the scene's cache: after an edit that reaches a few gradient nodes,
// only those are recomputed, and the table is still the synchronous one bit for bit.
TEST(DocumentScene, ABackgroundBuildAfterAnEditRecomputesOnlyTheGradientNodesItReaches) {
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:24"));
  const FrameSettings preint = small_frame(RenderMode::Preint);
  TfDocument doc = triangle_document();
  apply(doc, AddWidget{Widget{.shape = Box2D{.s_lo = 0.3, .s_hi = 0.5, .g_lo = 0.6, .g_hi = 0.8, .softness = 0.1},
                              .style = {.opacity = 0.5}}});
  DocumentScene scene(analysis);
  scene.set_preintegration_sources(kTables);
  scene.set_background_tables(true);
  scene.set_document(doc);
  scene.prepare(preint);
  scene.wait_for_tables();
  ASSERT_NE(scene.prepare(preint).preintegration, nullptr);
  EXPECT_TRUE(scene.build_counts().last_preintegration.rebuilt) << "the first table is built whole";

  Widget box = doc.widgets.back();
  box.style.opacity = 0.3;
  apply(doc, SetWidget{box});
  scene.set_document(doc);
  scene.prepare(preint);
  scene.wait_for_tables();
  const SceneData& built = scene.prepare(preint);
  ASSERT_NE(built.preintegration, nullptr);
  const PreintegrationUpdate update = scene.build_counts().last_preintegration;
  EXPECT_FALSE(update.rebuilt);
  EXPECT_GT(update.tables_updated, 0u);
  EXPECT_LT(update.tables_updated, 12u) << "of 16 gradient nodes; the box spans g 0.6..0.8";
  expect_same_table(*built.preintegration, synchronous_table(analysis, doc, preint));
  EXPECT_EQ(scene.build_counts().background_builds, 2u);
}

// Each installed table's texture memory is recycled for the build after the next: tables built
// into it, 2D with and without the indirect channels and then 1D, equal a fresh scene's.
TEST(DocumentScene, TablesBuiltIntoRecycledTextureMemoryEqualFreshOnes) {
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:24"));
  FrameSettings translucent = small_frame(RenderMode::Preint);
  translucent.global_light.model = LightingModel::Translucent;
  TfDocument doc = triangle_document();
  TfDocument doc_1d;
  doc_1d.channels.opacity = {{0.2, {0.0, 0.0, 0.0}}, {0.9, {0.7, 0.7, 0.7}}};
  DocumentScene scene(analysis);
  scene.set_preintegration_sources(kTables);
  scene.set_background_tables(true);
  const auto build = [&](const TfDocument& d, const FrameSettings& settings, const std::string& what) {
    SCOPED_TRACE(what);
    scene.set_document(d);
    scene.prepare(settings);
    scene.wait_for_tables();
    const SceneData& built = scene.prepare(settings);
    ASSERT_NE(built.preintegration, nullptr);
    expect_same_table(*built.preintegration, synchronous_table(analysis, d, settings));
  };
  for (int edit = 0; edit < 4; ++edit) {
    Widget w = doc.widgets.back();
    w.style.opacity = 0.2 + 0.15 * edit;
    apply(doc, SetWidget{w});
    build(doc, edit % 2 ? translucent : small_frame(RenderMode::Preint), "2D edit " + std::to_string(edit));
  }
  build(doc_1d, small_frame(RenderMode::Preint), "1D");
  build(doc, small_frame(RenderMode::Preint), "2D again");
}

TEST(DocumentScene, DestroyingTheSceneWhileItBuildsATableIsClean) {
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:24"));
  TfDocument doc = triangle_document();
  apply(doc, SetResolution{TableResolution{.entries_1d = 256, .value_bins = 256, .gradient_bins = 64}});  // a slow table
  const FrameSettings preint = small_frame(RenderMode::Preint);
  for (int edits = 0; edits < 3; ++edits) {
    DocumentScene scene(analysis);
    scene.set_preintegration_sources(kTables);
    scene.set_background_tables(true);
    scene.set_document(doc);
    scene.prepare(preint);
    for (int i = 0; i < edits; ++i) {  // with a stopped build and a waiting one too
      move_triangle(doc, 0.5 + 0.05 * i);
      scene.set_document(doc);
      scene.prepare(preint);
    }
    EXPECT_TRUE(scene.preintegration_pending());
  }  // each scene goes with its build running: stopped and joined (ASan, valgrind: no error)
  // Switching background tables off stops a build too, and the scene builds synchronously again.
  DocumentScene scene(analysis);
  scene.set_preintegration_sources(kTables);
  scene.set_background_tables(true);
  scene.set_document(doc);
  scene.prepare(preint);
  scene.set_background_tables(false);
  const SceneData& built = scene.prepare(preint);
  EXPECT_FALSE(scene.preintegration_pending());
  ASSERT_NE(built.preintegration, nullptr);
  expect_same_table(*built.preintegration, synchronous_table(analysis, doc, preint));
}

TEST(DocumentScene, TwoDimensionalTfsTakeIntegralsAtOnceForEveryRateAndAnEditRecomputesOnlyItsRows) {
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:24"));
  DocumentScene scene(analysis);
  EXPECT_EQ(scene.preintegration_sources().tf_2d, PreintegrationSource::Auto);
  scene.set_background_tables(true);  // the workbench's mode: integrals are still built at once
  TfDocument doc = triangle_document();
  scene.set_document(doc);
  EXPECT_EQ(scene.preintegration_source(small_frame(RenderMode::Preint)), PreintegrationSource::Integrals);
  FrameSettings preint = small_frame(RenderMode::Preint);
  const SceneData& data = scene.prepare(preint);
  EXPECT_FALSE(scene.preintegration_pending());
  ASSERT_NE(data.preintegration, nullptr);
  EXPECT_TRUE(data.preintegration->integrals);
  EXPECT_EQ(data.preintegration->size, (64u - 1) * integral_subdivision(64) + 1);
  EXPECT_EQ(data.preintegration->gradient_bins, 16u);
  EXPECT_TRUE(data.preintegration->indirect_rgba.empty());
  EXPECT_EQ(scene.build_counts().background_builds, 0u);
  EXPECT_EQ(scene.build_counts().preintegration, 1);

  // Another sample rate: the same integrals serve it.
  preint.slices_per_voxel = 0.5;
  scene.prepare(preint);
  EXPECT_EQ(scene.build_counts().preintegration, 1);

  // A TF edit recomputes the rows it reaches and equals integrals built from scratch.
  Widget w = doc.widgets.back();
  w.style.opacity = 0.4;
  apply(doc, SetWidget{w});
  scene.set_document(doc);
  const SceneData& edited = scene.prepare(preint);
  const auto counts = scene.build_counts();
  EXPECT_EQ(counts.preintegration, 2);
  EXPECT_FALSE(counts.last_preintegration.rebuilt);
  EXPECT_GT(counts.last_preintegration.tables_updated, 0u);
  EXPECT_LT(counts.last_preintegration.tables_updated, 16u) << "the triangle does not reach every gradient row";
  expect_same_table(*edited.preintegration, synchronous_table(analysis, doc, preint, PreintegrationSources{}));

  // Translucency asks for the indirect channels: integrals with them.
  FrameSettings translucent = preint;
  translucent.global_light.model = LightingModel::Translucent;
  const SceneData& lit = scene.prepare(translucent);
  ASSERT_NE(lit.preintegration, nullptr);
  EXPECT_EQ(lit.preintegration->indirect_rgba.size(), lit.preintegration->rgba.size());

  // Tables asked for instead: the table for the sample spacing, on the worker.
  scene.set_preintegration_sources(kTables);
  scene.prepare(preint);
  EXPECT_TRUE(scene.preintegration_pending());
  scene.wait_for_tables();
  const SceneData& table = scene.prepare(preint);
  ASSERT_NE(table.preintegration, nullptr);
  EXPECT_FALSE(table.preintegration->integrals);
}

TEST(DocumentScene, OneDimensionalTfsTakeIntegralsWhenAskedAndDrawWhatTheTableDraws) {
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:24"));
  const TfDocument doc = ramp_document();
  const FrameSettings preint = small_frame(RenderMode::Preint);
  const PreintegrationSources integrals{.tf_1d = PreintegrationSource::Integrals};
  const PreintegrationTexture t = synchronous_table(analysis, doc, preint, integrals);
  EXPECT_TRUE(t.integrals);
  EXPECT_EQ(t.gradient_bins, 1u);
  // The same frame from the table and from the integrals: the same image to the method's error.
  auto context = create_osmesa_context();
  const auto draw = [&](PreintegrationSources sources) {
    DocumentScene scene(analysis);
    scene.set_preintegration_sources(sources);
    scene.set_document(doc);
    scene.prepare(preint);
    SliceRenderer renderer(*context);
    scene.upload(renderer, preint);
    return renderer.render(preint);
  };
  const RgbaImage from_table = draw(kTables), from_integrals = draw(integrals);
  double peak = 0.0;
  for (float v : from_table.pixels) peak = std::max(peak, double(v));
  EXPECT_GT(peak, 0.05);
  EXPECT_LT(compare_images(from_integrals, from_table).max_abs, 2e-3);
}

// Auto: a sharp 1D TF (a one-node spike) takes its finely subdivided integrals from 2 samples per
// voxel on, where the table's lookup would blur it, and a table below; a smooth one a table.
TEST(DocumentScene, ASharpOneDimensionalTfTakesFineIntegralsFromTwoSamplesPerVoxelOn) {
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:24"));
  DocumentScene scene(analysis);
  EXPECT_EQ(scene.preintegration_sources().tf_1d, PreintegrationSource::Auto);
  TfTable1D spike = test::spike_tf(256);
  spike.l0 = scene.l0_mm();
  scene.set_table(spike);
  FrameSettings s = small_frame(RenderMode::Preint);
  s.slices_per_voxel = 2.0;
  EXPECT_EQ(scene.preintegration_source(s), PreintegrationSource::Integrals);
  const SceneData& fine = scene.prepare(s);
  ASSERT_NE(fine.preintegration, nullptr);
  EXPECT_TRUE(fine.preintegration->integrals);
  EXPECT_EQ(fine.preintegration->size, 255u * sharp_integral_subdivision(256) + 1u);
  s.slices_per_voxel = 1.0;
  EXPECT_EQ(scene.preintegration_source(s), PreintegrationSource::Table);
  const SceneData& coarse = scene.prepare(s);
  ASSERT_NE(coarse.preintegration, nullptr);
  EXPECT_FALSE(coarse.preintegration->integrals);

  TfTable1D ramp = test::ramp_tf(256);
  for (TfSample& e : ramp.entries) e.alpha *= 0.9f;  // not reaching the clamp
  ramp.l0 = scene.l0_mm();
  scene.set_table(ramp);
  s.slices_per_voxel = 8.0;
  EXPECT_EQ(scene.preintegration_source(s), PreintegrationSource::Table);
  // Asked for, a source is kept whatever the TF.
  scene.set_table(spike);
  scene.set_preintegration_sources(kTables);
  EXPECT_EQ(scene.preintegration_source(s), PreintegrationSource::Table);
}

TEST(LatestJobWorker, RunsOnlyTheNewestOfTheJobsSubmittedWhileOneRuns) {
  LatestJobWorker<int> worker;
  std::mutex mutex;
  std::vector<int> ran;
  const auto record = [&](int job) {
    std::lock_guard lock(mutex);
    ran.push_back(job);
  };
  std::promise<void> first_started, release_first;
  std::future<void> started = first_started.get_future();
  std::shared_future<void> release = release_first.get_future().share();
  std::atomic<bool> first_asked_to_stop{false};
  worker.submit([&](std::stop_token stop) -> std::optional<int> {
    first_started.set_value();
    release.wait();  // ignores the stop: a build that cannot be interrupted
    first_asked_to_stop = stop.stop_requested();
    record(1);
    return 1;
  });
  started.wait();
  worker.submit([&](std::stop_token) -> std::optional<int> { record(2); return 2; });
  worker.submit([&](std::stop_token) -> std::optional<int> { record(3); return 3; });
  release_first.set_value();
  worker.wait_idle();
  EXPECT_TRUE(first_asked_to_stop) << "a newer job asks the running one to stop";
  EXPECT_EQ(ran, (std::vector<int>{1, 3})) << "the waiting job 2 was replaced by 3";
  EXPECT_EQ(worker.started(), 2u);
  EXPECT_EQ(worker.take(), std::optional<int>(3)) << "the superseded job's result is dropped";
  EXPECT_EQ(worker.take(), std::nullopt) << "a result is handed over once";

  // What a job throws comes out of take().
  worker.submit([](std::stop_token) -> std::optional<int> { throw std::runtime_error("cannot build"); });
  worker.wait_idle();
  EXPECT_THROW(worker.take(), std::runtime_error);
  EXPECT_EQ(worker.take(), std::nullopt);
}

// A job that runs until it is asked to stop, then returns `value`; `started` is set when it runs.
LatestJobWorker<int>::Job job_until_stopped(std::promise<void>& started, std::atomic<bool>& stopped, int value = 0) {
  return [&started, &stopped, value](std::stop_token stop) -> std::optional<int> {
    started.set_value();
    std::mutex m;
    std::condition_variable_any cv;
    std::unique_lock lock(m);
    cv.wait(lock, stop, [] { return false; });
    stopped = stop.stop_requested();
    return value;
  };
}

TEST(LatestJobWorker, CancelStopsTheRunningJobAndLeavesNoResult) {
  LatestJobWorker<int> worker;
  std::promise<void> job_started;
  std::future<void> started = job_started.get_future();
  std::atomic<bool> stopped{false};
  worker.submit(job_until_stopped(job_started, stopped, 7));
  started.wait();
  worker.cancel();
  worker.wait_idle();
  EXPECT_TRUE(stopped);
  EXPECT_EQ(worker.take(), std::nullopt) << "the cancelled job's result is dropped";
  worker.submit([](std::stop_token) -> std::optional<int> { return 8; });
  worker.wait_idle();
  EXPECT_EQ(worker.take(), std::optional<int>(8)) << "the worker goes on with the next job";
}

TEST(LatestJobWorker, DestructionStopsTheRunningJobAndWaitsForIt) {
  std::promise<void> job_started;
  std::future<void> started = job_started.get_future();
  std::atomic<bool> stopped{false};
  {
    LatestJobWorker<int> worker;
    worker.submit(job_until_stopped(job_started, stopped));
    started.wait();
  }
  EXPECT_TRUE(stopped) << "the destructor asked the job to stop and joined the worker after it returned";
}

}  // namespace
}  // namespace tfwb
