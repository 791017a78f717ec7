#include "scene/error_target.h"

#include <cmath>
#include <map>
#include <optional>
#include <sstream>

#include "classify/error.h"
#include "render/image/image.h"
#include "scene/timed_frame.h"

namespace tfwb {
namespace {

// Rate k of the ladder: min_rate sqrt(2)^k (k + 2 is twice the rate).
double ladder_rate(const ErrorTarget& target, int k) { return target.min_rate * std::pow(2.0, 0.5 * k); }

}  // namespace

ErrorTargetChoice choose_for_error(DocumentScene& scene, SliceRenderer& renderer, const FrameSettings& base,
                                   const ErrorTarget& target) {
  if (!(target.max_rmse > 0.0) || !std::isfinite(target.max_rmse))
    throw Error("", "--max-error", "--max-error expects a positive RMSE");
  if (!(target.min_rate > 0.0) || !(target.max_rate >= 2.0 * target.min_rate))
    throw Error("", "--max-error", "the rate search needs 0 < min_rate <= max_rate / 2");
  ErrorTargetChoice choice;
  bool have_choice = false;
  std::string misses;
  for (const RenderMode mode : target.modes) {
    if (mode != RenderMode::Post && mode != RenderMode::Preint)
      throw Error("", "--max-error", std::string("--max-error chooses between post and preint, not ") + mode_name(mode));
    FrameSettings settings = base;
    settings.mode = mode;
    settings.slice_count = 0;
    std::map<int, RgbaImage> frames;  // by ladder index
    const auto frame = [&](int k) -> const RgbaImage& {
      auto it = frames.find(k);
      if (it == frames.end()) {
        settings.slices_per_voxel = ladder_rate(target, k);
        it = frames.emplace(k, draw_timed(scene, renderer, settings, 0).image).first;
      }
      return it->second;
    };
    std::optional<ErrorTargetRun> met;
    double best = INFINITY;
    for (int k = 0; ladder_rate(target, k + 2) <= target.max_rate * (1.0 + 1e-9); ++k) {
      const ErrorTargetRun run{mode, ladder_rate(target, k), 4.0 / 3.0 * compare_images(frame(k), frame(k + 2)).rmse};
      choice.runs.push_back(run);
      best = std::min(best, run.estimated_rmse);
      frames.erase(k);  // not needed again
      if (run.estimated_rmse <= target.max_rmse) {
        met = run;
        break;
      }
    }
    if (!met) {
      std::ostringstream miss;
      miss << (misses.empty() ? "" : "; ") << mode_name(mode) << ": best estimate " << best;
      misses += miss.str();
      continue;
    }
    settings.slices_per_voxel = met->slices_per_voxel;
    met->frame_ms = draw_timed(scene, renderer, settings, target.frames).frame_ms;
    choice.runs.back().frame_ms = met->frame_ms;  // the run that met the target was the last
    if (!have_choice || met->frame_ms < choice.chosen.frame_ms) {
      choice.chosen = *met;
      choice.settings = settings;
      have_choice = true;
    }
  }
  if (!have_choice) {
    std::ostringstream text;
    text << "no slice rate up to " << target.max_rate / 2.0 << " per voxel reaches an estimated RMSE of "
         << target.max_rmse << " (" << misses << ")";
    throw Error("", "--max-error", text.str());
  }
  return choice;
}

}  // namespace tfwb
