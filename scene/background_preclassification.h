#pragma once
// DocumentScene's pre-classified voxels built on a worker thread (its background mode, the
// workbench's), so that switching to preclass or editing its TF never holds the window: on the
// engine CT (256 x 256 x 128, a 2D TF) the voxels take 330 ms and the CPU gradients a 2D TF reads
// 200 ms more, here. The scene draws another mode meanwhile and installs the result when it is
// done (docs/gui.md).
//
// A build gets copies of what it reads, so that the scene may change or drop its own while it
// runs: the TF table, the field and the y axis as views of their volumes (the same numbers as the
// scene's, computed when read; the volumes are the analysis', which outlives the scene), and the
// gradients, which the first build that needs them makes from the volume and keeps for the next
// ones (a build stopped after making them keeps them too). At most one build runs; a request
// for other inputs stops it (LatestJobWorker).
#include <array>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "classify/tf/tf_table.h"
#include "classify/volume.h"
#include "render/slicer/scene_data.h"
#include "scene/latest_job_worker.h"

namespace tfwb {

class BackgroundPreclassification {
 public:
  // What the voxels are made from, named by the versions of the scene's parts.
  struct Inputs {
    std::uint64_t tf = 0, field = 0, y_axis = 0;
    bool operator==(const Inputs&) const = default;
  };
  // Copies of the data behind those versions. A 2D TF reads `y` where given, else `gradients`,
  // else the gradients made from `gradients_of` (normalized by `g_max`; it must outlive this
  // object) by the first build that needs them.
  struct Sources {
    std::optional<TfTable1D> tf_1d;
    std::optional<TfTable2D> tf_2d;
    ScalarField field;             // a view (ScalarField::view_of)
    std::optional<ScalarField> y;  // a view, with its volume held
    std::shared_ptr<const Volume> y_volume;
    std::shared_ptr<const GradientVolume> gradients;
    const Volume* gradients_of = nullptr;
    double g_max = 1.0;
  };
  struct Result {
    Inputs inputs;
    std::vector<std::array<float, 4>> voxels;
  };

  BackgroundPreclassification();
  ~BackgroundPreclassification();  // a running build is stopped and joined

  // Builds the voxels of `inputs` from what `sources()` returns unless they are being built
  // already (then `sources` is not called; what that build threw is rethrown here); a build of
  // other inputs is stopped.
  void request(const Inputs& inputs, const std::function<Sources()>& sources);
  // Stops a build of other inputs than `current` (nothing asks for its voxels any more).
  void drop_unless(const Inputs& current);
  // The latest request's voxels once built, handed over once; nullopt while it runs.
  std::optional<Result> take();
  void wait_idle() { worker_.wait_idle(); }
  std::uint64_t started() const { return worker_.started(); }
  // The gradients a build made (null before): the scene's, from then on.
  std::shared_ptr<const GradientVolume> gradients() const;

 private:
  struct GradientSlot;
  std::shared_ptr<GradientSlot> gradients_;
  std::optional<Inputs> requested_;
  std::exception_ptr requested_error_;
  LatestJobWorker<Result> worker_;  // last: stopped and joined before the rest goes
};

}  // namespace tfwb
