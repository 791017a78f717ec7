#include "render/slicer/interactive_settings.h"

#include <algorithm>
#include <cmath>

namespace tfwb {
namespace {

// `size` scaled by `factor`, rounded, but not below min(size, floor) nor above size.
int scaled_at_least(int size, double factor, int floor) {
  const int scaled = static_cast<int>(std::lround(size * factor));
  return std::clamp(scaled, std::min(size, floor), size);
}

}  // namespace

FrameSettings interactive_settings(const FrameSettings& full, double load) {
  FrameSettings s = full;
  s.width = std::max(1, full.width / 2);
  s.height = std::max(1, full.height / 2);
  s.slices_per_voxel = std::min(full.slices_per_voxel / 4.0, 0.5);
  if (full.slice_count > 0) s.slice_count = std::max(1, full.slice_count / 4);
  if (s.mode == RenderMode::Preint) s.mode = RenderMode::Post;
  s.filter = ReconstructionFilter::Trilinear;
  if (load > 1.0) {
    const double per_factor = 1.0 / std::sqrt(std::min(load, kMaxInteractiveLoad));  // pixels, samples
    const double side = std::sqrt(per_factor);
    s.width = scaled_at_least(s.width, side, 64);
    s.height = scaled_at_least(s.height, side, 64);
    s.slices_per_voxel = std::max(s.slices_per_voxel * per_factor, std::min(s.slices_per_voxel, 1.0 / 32.0));
    if (s.slice_count > 0) s.slice_count = scaled_at_least(s.slice_count, per_factor, 8);
  }
  return s;
}

double next_interactive_load(double load, double frame_ms, double target_ms) {
  if (!(frame_ms > 0.0) || !(target_ms > 0.0) || !std::isfinite(frame_ms)) return std::clamp(load, 1.0, kMaxInteractiveLoad);
  return std::clamp(load * std::pow(frame_ms / target_ms, 0.75), 1.0, kMaxInteractiveLoad);
}

}  // namespace tfwb
