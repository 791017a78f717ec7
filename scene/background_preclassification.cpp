#include "scene/background_preclassification.h"

#include <mutex>
#include <utility>

#include "render/slicer/preclassification.h"

namespace tfwb {

// The gradients the builds share: made by the first build that needs them (on the worker), read
// by the later ones and handed to the scene.
struct BackgroundPreclassification::GradientSlot {
  mutable std::mutex mutex;
  std::shared_ptr<const GradientVolume> gradients;

  std::shared_ptr<const GradientVolume> get() const {
    std::lock_guard lock(mutex);
    return gradients;
  }
  std::shared_ptr<const GradientVolume> get_or_make(const Volume& volume, double g_max) {
    if (auto made = get()) return made;
    // Only the worker makes them: no second build can race this one.
    auto made = std::make_shared<const GradientVolume>(GradientVolume::from_volume(volume, g_max));
    std::lock_guard lock(mutex);
    gradients = made;
    return made;
  }
};

BackgroundPreclassification::BackgroundPreclassification() : gradients_(std::make_shared<GradientSlot>()) {}

BackgroundPreclassification::~BackgroundPreclassification() = default;

void BackgroundPreclassification::request(const Inputs& inputs, const std::function<Sources()>& make_sources) {
  if (requested_ == inputs) {  // being built already, or its build failed
    if (requested_error_) std::rethrow_exception(requested_error_);
    return;
  }
  requested_ = inputs;
  requested_error_ = nullptr;
  worker_.submit([inputs, sources = make_sources(), slot = gradients_](std::stop_token stop) -> std::optional<Result> {
    std::shared_ptr<const GradientVolume> gradients = sources.gradients;
    if (sources.tf_2d && !sources.y && !gradients && sources.gradients_of)
      gradients = slot->get_or_make(*sources.gradients_of, sources.g_max);
    const SceneData scene{.volume = &sources.field,
                          .gradients = gradients.get(),
                          .y_axis = sources.y ? &*sources.y : nullptr,
                          .tf_1d = sources.tf_1d ? &*sources.tf_1d : nullptr,
                          .tf_2d = sources.tf_2d ? &*sources.tf_2d : nullptr};
    auto voxels = preclassify(scene, stop);
    if (!voxels) return std::nullopt;
    return Result{inputs, std::move(*voxels)};
  });
}

void BackgroundPreclassification::drop_unless(const Inputs& current) {
  if (!requested_ || *requested_ == current) return;
  worker_.cancel();
  requested_.reset();
  requested_error_ = nullptr;
}

std::optional<BackgroundPreclassification::Result> BackgroundPreclassification::take() {
  try {
    return worker_.take();
  } catch (...) {
    requested_error_ = std::current_exception();  // thrown by request() while these inputs are asked for
    return std::nullopt;
  }
}

std::shared_ptr<const GradientVolume> BackgroundPreclassification::gradients() const { return gradients_->get(); }

}  // namespace tfwb
