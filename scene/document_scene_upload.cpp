// DocumentScene's uploads (scene/document_scene.h): the parts a renderer does not hold yet, the
// volume textures slab by slab.
#include <memory>
#include <stdexcept>
#include <string>

#include "classify/error.h"
#include "classify/render_mode.h"
#include "render/slicer/slice_renderer.h"
#include "scene/document_scene.h"
#include "scene/progress.h"

namespace tfwb {

UploadSteps DocumentScene::upload_gradients(SliceRenderer& renderer, const FrameSettings& settings) {
  if (!g_max_) throw std::logic_error("DocumentScene::upload: prepare() with these settings first");
  if (uses_shader_gradients(settings)) {
    const ShaderGradients sg = ShaderGradients::for_window(*g_max_, window_);
    if (!uploaded_shader_gradients_ || uploaded_shader_gradients_->g_max != sg.g_max ||
        uploaded_shader_gradients_->data_per_s != sg.data_per_s) {
      renderer.set_shader_gradients(sg);  // no texture: a held one is released
      uploaded_shader_gradients_ = sg;
      uploaded_.gradients = 0;
    }
    co_return;
  }
  if (uploaded_.gradients == versions_.gradients) co_return;
  const std::uint64_t version = versions_.gradients;
  try {
    if (gradients_) {
      renderer.set_gradients(*gradients_);
    } else {
      std::unique_ptr<ProgressLine> progress;
      if (progress_lines_) progress = std::make_unique<ProgressLine>("gradient texture");
      // Made slab by slab as they are sent.
      UploadSteps steps = renderer.gradient_upload(analysis_.volume(), *g_max_, upload_slab_bytes_);
      while (!steps.resume()) co_yield SlabSent{};
    }
  } catch (const std::invalid_argument& e) {
    throw Error(analysis_.volume().source(), "",
                std::string("the gradient texture that shading, 2D TFs and iso read: ") + e.what() +
                    "; --gradients shader computes them from the scalar texture instead, unshaded 1D TFs need none, "
                    "or a coarser copy fits: tfwb convert VOLUME OUT.nrrd --downsample 2");
  }
  uploaded_.gradients = version;
  uploaded_shader_gradients_.reset();
}

void DocumentScene::upload(SliceRenderer& renderer, const FrameSettings& settings) {
  begin_upload(renderer, settings, kUploadSlabBytes);
  upload_steps_.finish();
}

void DocumentScene::begin_upload(SliceRenderer& renderer, const FrameSettings& settings, std::size_t slab_bytes) {
  if (!field_) throw std::logic_error("DocumentScene::upload: prepare() first");
  if (uploaded_to_ != renderer.serial()) {
    cancel_upload();
    uploaded_to_ = renderer.serial();
    uploaded_ = Versions{};
    uploaded_shader_gradients_.reset();
    renderer.clear_y_axis();  // one another scene left there (a volume opened in its place)
  }
  upload_settings_ = settings;
  if (upload_steps_.done()) {
    upload_slab_bytes_ = slab_bytes;
    upload_steps_ = upload_parts(renderer);
  }
}

bool DocumentScene::upload_step() { return upload_steps_.resume(); }

UploadSteps DocumentScene::upload_parts(SliceRenderer& renderer) {
  // Until the renderer holds all that the latest settings need (begin_upload may ask for more
  // between the steps): the volume textures slab by slab, each followed by another look.
  for (;;) {
    if (uploaded_.field != versions_.field) {
      const std::uint64_t version = versions_.field;
      try {
        std::unique_ptr<ProgressLine> progress;
        if (progress_lines_) progress = std::make_unique<ProgressLine>("scalar texture");
        UploadSteps steps = renderer.volume_upload(*field_, upload_slab_bytes_);
        while (!steps.resume()) co_yield SlabSent{};
      } catch (const std::invalid_argument& e) {
        throw Error(analysis_.volume().source(), "",
                    std::string("the scalar texture: ") + e.what() + "; a coarser copy fits: tfwb convert VOLUME OUT.nrrd --downsample 2");
      }
      uploaded_.field = version;
      continue;
    }
    if (uploaded_.tf != versions_.tf) {
      if (tf_2d_) renderer.set_transfer_function(*tf_2d_);
      else renderer.set_transfer_function(*tf_1d_);
      uploaded_.tf = versions_.tf;
    }
    if (tf_2d_ && y_field_ && uploaded_.y_axis != versions_.y_axis) {
      const std::uint64_t version = versions_.y_axis;
      UploadSteps steps = renderer.y_axis_upload(*y_field_, upload_slab_bytes_);
      while (!steps.resume()) co_yield SlabSent{};
      uploaded_.y_axis = version;
      continue;
    }
    const FrameSettings settings = upload_settings_;
    const SceneNeeds needs = scene_needs(settings, tf_2d_.has_value());
    if (needs.gradients) {
      UploadSteps steps = upload_gradients(renderer, settings);
      bool stepped = false;
      while (!steps.resume()) {
        stepped = true;
        co_yield SlabSent{};
      }
      if (stepped) continue;
    }
    if (needs.bspline_coefficients && uploaded_.bspline != versions_.bspline) {
      if (!bspline_) throw std::logic_error("DocumentScene::upload: prepare() with these settings first");
      renderer.set_bspline_coefficients(*bspline_);
      uploaded_.bspline = versions_.bspline;
    }
    if (needs.preintegration_table) {
      if (!scene_.preintegration) throw std::logic_error("DocumentScene::upload: prepare() with these settings first");
      if (uploaded_.preintegration != versions_.preintegration) {
        renderer.set_preintegration(*preintegration_);
        uploaded_.preintegration = versions_.preintegration;
      }
    }
    co_return;
  }
}

}  // namespace tfwb
