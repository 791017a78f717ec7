#pragma once
// The scene a transfer function makes on one volume, for the slice renderer and the CPU
// reference: the scalar field through the value window, the TF table for l0 = the smallest voxel
// spacing (DESIGN.md), gradients when the mode needs them and the pre-integration table for
// preint (preclass classifies the voxels in the shader: nothing of its own to build). `tfwb
// render` and the workbench share it.
//
// Each part is computed lazily and cached by what it depends on:
//   field            <- value window
//   TF table         <- the document's TF content (channels, widgets, paint, resolution, faux
//                       shading; not its render settings or selection); 2D when a 2D widget or
//                       the paint layer contributes, else 1D
//   gradients        <- computed once, the first time a mode needs them
//   pre-integration  <- TF table and slab length (the slice spacing); after a TF edit only the
//                       entries the edit can change are recomputed (classify/preintegration/preintegration_update.h)
//   y axis           <- the analysis' y volume and the y range: with a 2D TF, y per voxel
//                       (SceneData::y_axis, docs/multivariate.md), which the 2D TF reads for g
// upload() sends a renderer only the parts that changed since its last upload.
//
// Background tables (set_background_tables, the workbench's mode): a 2D TF's pre-integration
// table takes seconds, so it is then built on a worker thread from copies of its inputs (the TF
// table and the slab length) while prepare() returns at once without it (preintegration_pending;
// the caller draws the TF another way meanwhile). A later prepare() installs the finished table
// (generation() changes). A TF edit during a build asks that build to stop and drops its result;
// at most one build runs and the newest inputs are built next. Builds update the same
// PreintegrationCache as the synchronous path (lent to the running build), so a build after an
// edit recomputes only what the edit changed since the last build that ran to its end. No GL is involved off the
// caller's thread: upload() stays on it. Off by default (`tfwb render`, tests): prepare() builds
// every part before it returns. The other parts are always built in prepare().
#include <cstdint>
#include <exception>
#include <memory>
#include <optional>

#include "classify/analysis/volume_analysis.h"
#include "classify/preintegration/preintegration_update.h"
#include "classify/tf/tf_table.h"
#include "render/frame_settings.h"
#include "render/slicer/gradient_source.h"
#include "render/slicer/scene_data.h"
#include "render/slicer/upload_steps.h"
#include "scene/latest_job_worker.h"
#include "widgets/render_settings.h"
#include "widgets/tf_document.h"

namespace tfwb {
class SliceRenderer;
}

namespace tfwb {

// Where preint's slabs come from: a table per slab length (classify/preintegration/preintegration_table.h,
// preintegration_2d.h), or the TF's integrals evaluated per slab by the renderer
// (classify/preintegration/preintegration_integrals.h), which a TF edit updates in well under a millisecond.
// Auto: integrals for a 2D TF; for a 1D TF a table, unless the TF is sharp (is_sharp_for_a_table)
// and samples are at most l0 / 2 apart: then its finely subdivided integrals. Measured on the
// nucleon (docs/preintegration.md "Sharp 1D TFs"), the table's error stays or grows as the rate
// rises while the integrals' falls; below 2 samples per l0 the table's was as low or lower.
enum class PreintegrationSource { Table, Integrals, Auto };
struct PreintegrationSources {
  PreintegrationSource tf_1d = PreintegrationSource::Auto;
  PreintegrationSource tf_2d = PreintegrationSource::Auto;
  bool operator==(const PreintegrationSources&) const = default;
};


// The frame settings a document's render settings ask for: mode, local shading, slice rate, iso
// value and the lighting (model, light direction in eye space, colour, blur angle, phase g; the
// model only in post and preint, which half-angle slicing serves). Camera and image size stay
// the caller's.
FrameSettings frame_settings_for(const RenderSettings& render);

class DocumentScene {
 public:
  // `analysis` must outlive the scene.
  explicit DocumentScene(VolumeAnalysis& analysis, bool progress_lines = false);
  DocumentScene(const DocumentScene&) = delete;
  DocumentScene& operator=(const DocumentScene&) = delete;
  ~DocumentScene();  // a background build still running is stopped and joined

  // Builds the pre-integration table on a worker thread (above); off stops a running build.
  void set_background_tables(bool on);
  // Whether the gradient texels are kept on the CPU (default) for the CPU readers (the reference,
  // scene exports). Off (`tfwb render` drawing with OpenGL only): prepare() finds g_max only,
  // upload() makes the texels from the volume slab by slab as it sends them (8 bytes per voxel
  // less), and the scene's `gradients` stays null. Set before the first prepare().
  void set_gradients_on_cpu(bool on) { gradients_on_cpu_ = on; }

  // Where gradients come from (render/slicer/gradient_source.h): the gradient texture, the
  // shaders' differences of the scalar texture (no texels made, on the CPU or in GL; the scene's
  // shader_gradients is set instead of its gradients), or auto (default): the shader above
  // kShaderGradientVoxels. A frame or a document with a cubic filter takes the shader's
  // (the filter's derivative).
  void set_gradient_source(GradientSource source) { gradient_source_ = source; }
  GradientSource gradient_source() const { return gradient_source_; }
  // Whether frames of `settings` get shader gradients from this scene.
  bool uses_shader_gradients(const FrameSettings& settings) const;

  // Table or integrals, per TF kind (default: auto for both, above).
  void set_preintegration_sources(PreintegrationSources sources) { sources_ = sources; }
  PreintegrationSources preintegration_sources() const { return sources_; }
  // Where preint's slabs come from for the TF now set and frames of `settings` (Table or
  // Integrals, auto resolved).
  PreintegrationSource preintegration_source(const FrameSettings& settings) const;

  // The TF and window come from a document (rasterized when its TF content changed)...
  void set_document(const TfDocument& doc);
  // ...or are given as a table for l0_mm() (window: `window`, else the volume's min..max).
  void set_table(TfTable1D tf, std::optional<ValueWindow> window = std::nullopt);
  void set_table(TfTable2D tf, std::optional<ValueWindow> window = std::nullopt);

  // Brings every part `settings` needs up to date and returns the scene (valid until the next
  // set_* or prepare). Throws std::logic_error when no TF was set. With background tables, the
  // scene has no pre-integration table while it is built (preintegration_pending()), and what
  // its build threw is thrown here.
  const SceneData& prepare(const FrameSettings& settings);
  // Whether the last prepare() needed a pre-integration table that is still being built.
  bool preintegration_pending() const { return preintegration_pending_; }
  // Blocks until the background builds (if any) have finished; the next prepare() installs them.
  void wait_for_tables();
  // Uploads to `renderer` what `settings` needs and the renderer does not hold yet; prepare()
  // with the same settings first. Finishes unfinished upload steps (below) first.
  void upload(SliceRenderer& renderer, const FrameSettings& settings);
  // upload() in steps (render/slicer/upload_steps.h), for a view that answers input while a
  // volume's textures go up: begin_upload asks for what `settings` need (called again before the
  // steps are done, it keeps them and adds what its settings need); each upload_step() makes and
  // sends one slab of at most `slab_bytes` of the scalar, gradient or y texture, or the small
  // parts (tables) at once, and returns true once the renderer holds all
  // that was asked for. A new value window or y range drops unfinished steps, and the renderer
  // keeps what it held before them. `renderer` must outlive the steps: cancel_upload() before it goes.
  void begin_upload(SliceRenderer& renderer, const FrameSettings& settings, std::size_t slab_bytes);
  bool upload_step();
  bool upload_pending() const { return !upload_steps_.done(); }
  void cancel_upload() { upload_steps_.reset(); }

  // The y range of the analysis' y volume (a multivariate 2D TF's y axis; default: the y volume's
  // min..max, VolumeAnalysis::default_y_range). Without a y volume there is no y axis.
  void set_y_range(std::optional<ValueWindow> range);
  std::optional<ValueWindow> y_range() const;  // the one in use; none without a y volume

  double l0_mm() const;  // the volume's smallest spacing: the TF tables' reference length
  bool tf_is_2d() const { return tf_2d_.has_value(); }
  const ScalarField& field() const;
  ValueWindow window() const { return window_; }

  // Changes whenever any part changed (a view redraws when it differs from the one it drew).
  std::uint64_t generation() const {
    return versions_.field + versions_.tf + versions_.gradients + versions_.preintegration + versions_.y_axis;
  }

  // How often each part was computed (for tests of the cache); background tables count when
  // they are installed; background_builds counts the builds started on the worker.
  struct BuildCounts {
    int field = 0, tf = 0, gradients = 0, preintegration = 0, y_axis = 0;
    std::uint64_t background_builds = 0;
    PreintegrationUpdate last_preintegration;  // what the installed table's build recomputed
  };
  BuildCounts build_counts() const;

 private:
  // What a pre-integration table is made from (besides the TF's content, named by its version).
  struct PreintegrationInputs {
    std::uint64_t tf_version = 0;
    double length_mm = 0.0;
    bool indirect = false;  // with the indirect channels (translucency)
    PreintegrationSource source = PreintegrationSource::Table;
    bool operator==(const PreintegrationInputs&) const = default;
  };
  struct PreintegrationBuild {
    PreintegrationInputs inputs;
    PreintegrationTexture texture;
    PreintegrationUpdate update;
  };
  class CacheLender;

  void set_window(const std::optional<ValueWindow>& window);
  void prepare_gradients(const FrameSettings& settings);
  void prepare_y_axis();
  // The B-spline filter's coefficients of the field (made once per field, 4 bytes per voxel).
  void prepare_bspline();
  UploadSteps upload_parts(SliceRenderer& renderer);
  UploadSteps upload_gradients(SliceRenderer& renderer, const FrameSettings& settings);
  void tf_changed();
  bool preintegration_is(const PreintegrationInputs& inputs) const;
  void install(PreintegrationBuild build);
  void request_background_build(const PreintegrationInputs& inputs);
  void install_finished_background_build();

  VolumeAnalysis& analysis_;
  bool progress_lines_ = false;
  PreintegrationSources sources_;

  ValueWindow window_{};
  std::optional<ScalarField> field_;

  // The document's TF content when the table was rasterized from it, and the document's
  // address and revision then (a quick test that nothing changed).
  std::optional<TfDocument> tf_source_;
  const TfDocument* source_address_ = nullptr;
  std::uint64_t source_revision_ = 0;
  std::optional<TfTable1D> tf_1d_;
  std::optional<TfTable2D> tf_2d_;

  std::shared_ptr<const GradientVolume> gradients_;  // the CPU texels, when the scene made them
  bool gradients_on_cpu_ = true;
  std::optional<double> g_max_;  // what the gradients are normalized by, once a mode needed them
  GradientSource gradient_source_ = GradientSource::Auto;
  std::optional<ShaderGradients> shader_gradients_;           // for the scene (the reference reads it)
  std::optional<ShaderGradients> uploaded_shader_gradients_;  // what the renderer was last given
  std::optional<PreintegrationTexture> preintegration_;
  // The table(s) preintegration_ was made from, and their TF: a TF edit recomputes only what it
  // changed. Lent to the build that uses it (the synchronous path, or the background job).
  std::shared_ptr<CacheLender> preintegration_cache_;
  std::optional<ValueWindow> y_range_;  // set_y_range's
  std::optional<ScalarField> bspline_;  // the field's B-spline coefficients, once a frame asks
  ReconstructionFilter document_filter_ = ReconstructionFilter::Trilinear;  // the last set_document's
  std::optional<ScalarField> y_field_;   // y per voxel, for a 2D TF and a y volume

  // Versions of the parts: bumped when a part is rebuilt; a renderer holds the versions it got.
  struct Versions {
    std::uint64_t field = 0, tf = 0, gradients = 0, preintegration = 0, y_axis = 0, bspline = 0;
  };
  Versions versions_;
  PreintegrationInputs preint_made_from_;  // inputs of the cached derived parts
  std::uint64_t uploaded_to_ = 0;  // the renderer's serial()
  Versions uploaded_;
  // Unfinished upload steps, and what they were last asked for.
  UploadSteps upload_steps_;
  FrameSettings upload_settings_;
  std::size_t upload_slab_bytes_ = kUploadSlabBytes;

  SceneData scene_;
  BuildCounts counts_;

  // Background tables: the inputs of the last build asked for, what it threw, and the worker
  // (last, so that it is stopped and joined before the rest goes).
  bool preintegration_pending_ = false;
  std::optional<PreintegrationInputs> requested_;
  std::exception_ptr requested_error_;
  std::unique_ptr<LatestJobWorker<PreintegrationBuild>> worker_;
};

}  // namespace tfwb
