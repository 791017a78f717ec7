#include "scene/document_scene.h"

#include "scene/render_lighting.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <utility>

#include "classify/error.h"
#include "classify/preintegration/preintegration_2d.h"
#include "classify/preintegration/preintegration_table.h"
#include "classify/render_mode.h"
#include "scene/progress.h"
#include "widgets/rasterize.h"

namespace tfwb {
namespace {

// The parts of a document its TF tables depend on (not the window: the tables are over s).
TfDocument tf_content(const TfDocument& doc) {
  TfDocument content;
  content.channels = doc.channels;
  content.widgets = doc.widgets;
  content.paint = doc.paint;
  content.resolution = doc.resolution;
  content.faux_shading = doc.faux_shading;
  return content;
}

bool same_window(const ValueWindow& a, const ValueWindow& b) { return a.lo == b.lo && a.hi == b.hi; }

// The pre-integration table of the 1D or the 2D TF as the renderer holds it, for slabs of
// `length_mm`, or its integrals (`source`), brought up to date in `cache` (only what changed
// since its last table is recomputed); nullopt when `stop` was requested before it was done (the
// cache then holds no table). The synchronous and the background builds both come here, so their tables are the same.
// A 2D TF's texture is filled in `recycled`'s memory (the texture the scene showed before).
std::optional<PreintegrationTexture> preintegration_texture(PreintegrationCache& cache, const TfTable1D* tf_1d,
                                                            const TfTable2D* tf_2d, double length_mm, bool indirect,
                                                            PreintegrationSource source, PreintegrationTexture&& recycled,
                                                            std::stop_token stop = {}) {
  if (source == PreintegrationSource::Integrals)
    return PreintegrationTexture::from_integrals(
        tf_2d ? cache.integrals(*tf_2d, indirect) : cache.integrals(*tf_1d, indirect), std::move(recycled));
  if (tf_2d) {
    const PreintegrationTable3D* table = cache.table(*tf_2d, length_mm, tf_2d->gradient_bins, stop);
    if (!table) return std::nullopt;
    return PreintegrationTexture::from_table(*table, indirect, std::move(recycled));
  }
  return PreintegrationTexture::from_table(cache.table(*tf_1d, length_mm), indirect);
}

}  // namespace

// The scene's PreintegrationCache, lent to one build at a time: a background job takes it on the
// worker and gives it back when it ends, stopped or not (a stopped build leaves it empty, a
// throw leaves it rebuilding: it never holds a table that does not match its TF). Whoever finds
// it lent (never expected) builds with a fresh one. It also keeps the texture the scene last
// replaced, whose memory the next build fills (2D TFs: 128 MiB that need no new pages).
class DocumentScene::CacheLender {
 public:
  void recycle(PreintegrationTexture texture) {
    std::lock_guard lock(mutex_);
    spare_ = std::move(texture);
  }
  PreintegrationTexture take_spare() {
    std::lock_guard lock(mutex_);
    return std::exchange(spare_, PreintegrationTexture{});
  }

  class Loan {
   public:
    explicit Loan(std::shared_ptr<CacheLender> lender) : lender_(std::move(lender)), cache_(lender_->take()) {}
    Loan(const Loan&) = delete;
    Loan& operator=(const Loan&) = delete;
    ~Loan() { lender_->give_back(std::move(cache_)); }
    PreintegrationCache& operator*() { return *cache_; }

   private:
    std::shared_ptr<CacheLender> lender_;
    std::unique_ptr<PreintegrationCache> cache_;
  };

 private:
  std::unique_ptr<PreintegrationCache> take() {
    std::lock_guard lock(mutex_);
    return cache_ ? std::move(cache_) : std::make_unique<PreintegrationCache>();
  }
  void give_back(std::unique_ptr<PreintegrationCache> cache) {
    std::lock_guard lock(mutex_);
    cache_ = std::move(cache);
  }

  std::mutex mutex_;
  std::unique_ptr<PreintegrationCache> cache_ = std::make_unique<PreintegrationCache>();
  PreintegrationTexture spare_;
};

FrameSettings frame_settings_for(const RenderSettings& render) {
  FrameSettings settings;
  settings.mode = render.mode;
  settings.shading = render.shading;
  settings.surface_scalar = render.surface_scalar;
  settings.slices_per_voxel = render.slices_per_voxel;
  settings.samples_per_slab = kAutomaticSamplesPerSlab;  // the document's rate is of samples
  settings.iso_value = render.iso_value;
  settings.filter = render.filter;
  apply_render_lighting(render, settings);  // the light: direction, colour, model, blur, phase
  // Half-angle lighting exists for the lightable modes; the others are drawn unlit.
  if (!lightable(settings.mode)) settings.global_light.model = LightingModel::None;
  return settings;
}

DocumentScene::DocumentScene(VolumeAnalysis& analysis, bool progress_lines)
    : analysis_(analysis),
      progress_lines_(progress_lines),
      window_(analysis.default_window()),
      preintegration_cache_(std::make_shared<CacheLender>()) {}

DocumentScene::~DocumentScene() = default;

void DocumentScene::set_background_tables(bool on) {
  if (on == static_cast<bool>(worker_)) return;
  worker_ = on ? std::make_unique<LatestJobWorker<PreintegrationBuild>>() : nullptr;
  requested_.reset();
  requested_error_ = nullptr;
  preintegration_pending_ = false;
}

void DocumentScene::wait_for_tables() {
  if (worker_) worker_->wait_idle();
}

DocumentScene::BuildCounts DocumentScene::build_counts() const {
  BuildCounts counts = counts_;
  counts.background_builds = worker_ ? worker_->started() : 0;
  return counts;
}

bool DocumentScene::preintegration_is(const PreintegrationInputs& inputs) const {
  return preintegration_ && preint_made_from_ == inputs;
}

void DocumentScene::install(PreintegrationBuild build) {
  if (preintegration_) preintegration_cache_->recycle(std::move(*preintegration_));
  preintegration_ = std::move(build.texture);
  preint_made_from_ = build.inputs;
  counts_.last_preintegration = build.update;
  ++counts_.preintegration;
  versions_.preintegration = versions_.preintegration + 1;
}

void DocumentScene::request_background_build(const PreintegrationInputs& inputs) {
  if (requested_ == inputs) {  // being built already, or its build failed
    if (requested_error_) std::rethrow_exception(requested_error_);
    return;
  }
  requested_ = inputs;
  requested_error_ = nullptr;
  // The job gets copies: the scene replaces its tables when the TF changes during the build.
  std::optional<TfTable1D> tf_1d = tf_2d_ ? std::nullopt : tf_1d_;
  std::optional<TfTable2D> tf_2d = tf_2d_;
  worker_->submit([tf_1d = std::move(tf_1d), tf_2d = std::move(tf_2d), inputs,
                   lender = preintegration_cache_](std::stop_token stop) -> std::optional<PreintegrationBuild> {
    CacheLender::Loan cache(lender);
    PreintegrationTexture spare = lender->take_spare();
    auto texture = preintegration_texture(*cache, tf_1d ? &*tf_1d : nullptr, tf_2d ? &*tf_2d : nullptr, inputs.length_mm,
                                          inputs.indirect, inputs.source, std::move(spare), stop);
    if (!texture) {  // stopped before the texture was made: `spare` was not used
      lender->recycle(std::move(spare));
      return std::nullopt;
    }
    return PreintegrationBuild{inputs, std::move(*texture), (*cache).last_update()};
  });
}

void DocumentScene::install_finished_background_build() {
  if (!worker_) return;
  std::optional<PreintegrationBuild> build;
  try {
    build = worker_->take();
  } catch (...) {
    requested_error_ = std::current_exception();  // thrown by prepare() while these inputs are asked for
    return;
  }
  // A TF edited after the request (without asking for a table since) makes the result stale.
  if (!build) return;
  if (build->inputs.tf_version == versions_.tf)
    install(std::move(*build));
  else
    preintegration_cache_->recycle(std::move(build->texture));
}

double DocumentScene::l0_mm() const {
  const auto& sp = analysis_.volume().spacing_mm();
  return std::min({sp[0], sp[1], sp[2]});
}

const ScalarField& DocumentScene::field() const {
  if (!field_) throw std::logic_error("DocumentScene::field: prepare() first");
  return *field_;
}

void DocumentScene::set_window(const std::optional<ValueWindow>& window) {
  const ValueWindow w = window ? *window : analysis_.default_window();
  if (field_ && same_window(w, window_)) return;
  window_ = w;
  cancel_upload();  // its steps read the field
  field_.reset();
  bspline_.reset();
}

void DocumentScene::tf_changed() {
  ++counts_.tf;
  versions_.tf = versions_.tf + 1;
}

void DocumentScene::set_document(const TfDocument& doc) {
  set_window(doc.window);
  document_filter_ = doc.render.filter;
  if (tf_source_ && source_address_ == &doc && source_revision_ == doc.revision) return;
  source_address_ = &doc;
  source_revision_ = doc.revision;
  TfDocument content = tf_content(doc);
  if (tf_source_ && *tf_source_ == content) return;
  const double l0 = l0_mm();
  if (needs_2d_table(doc)) {
    tf_2d_ = rasterize_2d(doc, doc.resolution.value_bins, doc.resolution.gradient_bins, l0);
    tf_1d_.reset();
  } else {
    tf_1d_ = rasterize_1d(doc, doc.resolution.entries_1d, l0);
    tf_2d_.reset();
  }
  tf_source_ = std::move(content);
  tf_changed();
}

void DocumentScene::set_table(TfTable1D tf, std::optional<ValueWindow> window) {
  set_window(window);
  tf_1d_ = std::move(tf);
  tf_2d_.reset();
  tf_source_.reset();
  tf_changed();
}

void DocumentScene::set_table(TfTable2D tf, std::optional<ValueWindow> window) {
  set_window(window);
  tf_2d_ = std::move(tf);
  tf_1d_.reset();
  tf_source_.reset();
  tf_changed();
}

const SceneData& DocumentScene::prepare(const FrameSettings& settings) {
  if (!tf_1d_ && !tf_2d_) throw std::logic_error("DocumentScene::prepare: no transfer function set");
  preintegration_pending_ = false;
  install_finished_background_build();
  if (!field_) {
    field_ = ScalarField::view_of(analysis_.volume(), window_);  // no copy: the textures read the volume
    ++counts_.field;
    versions_.field = versions_.field + 1;
  }
  scene_ = SceneData{.volume = &*field_, .tf_1d = tf_1d_ ? &*tf_1d_ : nullptr, .tf_2d = tf_2d_ ? &*tf_2d_ : nullptr};

  if (tf_2d_) prepare_y_axis();
  // Only what the mode needs: gradients for shading, a 2D TF or iso; a table for preint.
  const SceneNeeds needs = scene_needs(settings, tf_2d_.has_value());
  if (needs.gradients) prepare_gradients(settings);
  if (needs.bspline_coefficients) prepare_bspline();

  if (needs.preintegration_table) {
    // Translucency reads the indirect channels.
    // Integrals serve every slab length: only the TF (and the indirect channels) make them.
    const PreintegrationSource source = preintegration_source(settings);
    const bool integrals = source == PreintegrationSource::Integrals;
    const PreintegrationInputs inputs{
        versions_.tf, integrals ? 0.0 : sample_spacing_mm(settings, field_->extent_mm(), field_->spacing_mm),
        needs.preintegration_indirect, source};
    if (!preintegration_is(inputs)) {
      if (worker_ && !integrals) {  // integrals take well under a millisecond: no worker
        request_background_build(inputs);
      } else {
        std::unique_ptr<ProgressLine> progress;
        if (progress_lines_) progress = std::make_unique<ProgressLine>("pre-integration table");
        // The cache recomputes only what a TF edit changed (a new length or size rebuilds).
        CacheLender::Loan cache(preintegration_cache_);
        install({inputs,
                 *preintegration_texture(*cache, tf_1d_ ? &*tf_1d_ : nullptr, tf_2d_ ? &*tf_2d_ : nullptr, inputs.length_mm,
                                         inputs.indirect, inputs.source, preintegration_cache_->take_spare()),
                 (*cache).last_update()});
      }
    }
    if (preintegration_is(inputs)) scene_.preintegration = &*preintegration_;
    else preintegration_pending_ = true;
  } else {
    // Nothing asks for the table of a TF edited since (a drag draws post): stop its build.
    if (worker_ && requested_ && requested_->tf_version != versions_.tf) {
      worker_->cancel();
      requested_.reset();
      requested_error_ = nullptr;
    }
    if (preintegration_ && preint_made_from_.tf_version == versions_.tf) scene_.preintegration = &*preintegration_;
  }
  return scene_;
}

void DocumentScene::set_y_range(std::optional<ValueWindow> range) {
  const auto same = [](const std::optional<ValueWindow>& a, const std::optional<ValueWindow>& b) {
    return a.has_value() == b.has_value() && (!a || (a->lo == b->lo && a->hi == b->hi));
  };
  if (same(range, y_range_)) return;
  y_range_ = range;
  cancel_upload();  // its steps read the y field
  y_field_.reset();
}

std::optional<ValueWindow> DocumentScene::y_range() const {
  if (!analysis_.y_volume()) return std::nullopt;
  return y_range_ ? *y_range_ : analysis_.default_y_range();
}

void DocumentScene::prepare_y_axis() {
  if (!analysis_.y_volume()) return;
  if (!y_field_ || y_field_->dims != analysis_.volume().dims()) {
    std::unique_ptr<ProgressLine> progress;
    if (progress_lines_) progress = std::make_unique<ProgressLine>("y axis");
    y_field_ = ScalarField::from_volume(*analysis_.y_volume(), *y_range());
    ++counts_.y_axis;
    versions_.y_axis = versions_.y_axis + 1;
  }
  scene_.y_axis = &*y_field_;
}

void DocumentScene::prepare_bspline() {
  if (!bspline_) {
    std::unique_ptr<ProgressLine> progress;
    if (progress_lines_) progress = std::make_unique<ProgressLine>("B-spline coefficients");
    bspline_ = field_->bspline_coefficients();
    versions_.bspline = versions_.bspline + 1;
  }
  scene_.bspline_coefficients = &*bspline_;
}

PreintegrationSource DocumentScene::preintegration_source(const FrameSettings& settings) const {
  const PreintegrationSource chosen = tf_2d_ ? sources_.tf_2d : sources_.tf_1d;
  if (chosen != PreintegrationSource::Auto) return chosen;
  if (tf_2d_) return PreintegrationSource::Integrals;
  if (!tf_1d_) return PreintegrationSource::Table;
  const Volume& volume = analysis_.volume();
  const Vec3d& sp = volume.spacing_mm();
  const glm::dvec3 spacing{sp[0], sp[1], sp[2]};
  const glm::dvec3 extent{volume.dims()[0] * sp[0], volume.dims()[1] * sp[1], volume.dims()[2] * sp[2]};
  const bool fine_samples = sample_spacing_mm(settings, extent, spacing) <= 0.5 * tf_1d_->l0 * (1 + 1e-9);
  return fine_samples && is_sharp_for_a_table(*tf_1d_) ? PreintegrationSource::Integrals : PreintegrationSource::Table;
}

bool DocumentScene::uses_shader_gradients(const FrameSettings& settings) const {
  // A cubic filter's gradients are its derivative, scaled as the shaders' own; the document's
  // filter counts too, so that the trilinear interactive frames of a cubic document keep the
  // shader's (no gradient texture made and dropped for every drag).
  return is_cubic(frame_filter(settings)) || is_cubic(document_filter_) ||
         tfwb::uses_shader_gradients(gradient_source_, analysis_.volume().dims());
}

void DocumentScene::prepare_gradients(const FrameSettings& settings) {
  if (!g_max_) {
    // g_max from the analysis: its magnitudes where the histograms made them, else streamed.
    std::unique_ptr<ProgressLine> line;
    if (progress_lines_) line = std::make_unique<ProgressLine>("g_max");
    const double g_max = analysis_.gradient_max();
    g_max_ = g_max > 0.0 ? g_max : 1.0;
    ++counts_.gradients;
    versions_.gradients = 1;
  }
  if (uses_shader_gradients(settings)) {
    shader_gradients_ = ShaderGradients::for_window(*g_max_, window_);
    scene_.shader_gradients = &*shader_gradients_;
    return;
  }
  if (!gradients_ && gradients_on_cpu_) {
    // The texels straight from the volume: no full-size field of vectors.
    std::unique_ptr<ProgressLine> progress;
    if (progress_lines_) progress = std::make_unique<ProgressLine>("gradients");
    gradients_ = std::make_shared<const GradientVolume>(GradientVolume::from_volume(
        analysis_.volume(), *g_max_, progress ? progress->callback() : std::function<void(double)>{}));
  }
  scene_.gradients = gradients_.get();
}

}  // namespace tfwb
