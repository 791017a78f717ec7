#include "render/slicer/interactive_settings.h"

#include <algorithm>

namespace tfwb {

FrameSettings interactive_settings(const FrameSettings& full) {
  FrameSettings s = full;
  s.width = std::max(1, full.width / 2);
  s.height = std::max(1, full.height / 2);
  s.slices_per_voxel = std::min(full.slices_per_voxel / 4.0, 0.5);
  if (full.slice_count > 0) s.slice_count = std::max(1, full.slice_count / 4);
  if (s.mode == RenderMode::Preint) s.mode = RenderMode::Post;
  s.filter = ReconstructionFilter::Trilinear;
  return s;
}

}  // namespace tfwb
