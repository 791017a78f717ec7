#pragma once
// `tfwb render --max-error E`: the cheapest slab mode (post or preint) and slice rate whose
// image is within E of the converged image (RMSE over premultiplied RGBA), found without a
// reference. Both modes converge with the square of the slice spacing (bench/RESULTS.md: the
// error falls about 4x per doubling of the rate), so the error of the frame I_r at rate r is
// estimated from the frame at twice the rate (Richardson extrapolation):
//   err(r) = |I_r - I_inf| ~ |I_r - I_2r| / (1 - 1/4) = 4/3 RMSE(I_r, I_2r).
// Per mode, rates rise by a factor sqrt(2) from min_rate until the estimate is at most E; the
// rate found for each mode is timed and the faster frame wins. The estimate assumes that
// asymptotic regime: a feature thinner than both slab spacings that neither frame resolves
// (a narrow TF peak in post) is invisible to it; min_rate keeps the search above the rates
// where that is common. tests/test_error_target.cpp checks the estimate against the CPU
// reference.
#include <vector>

#include "render/frame_settings.h"
#include "render/slicer/slice_renderer.h"
#include "scene/document_scene.h"

namespace tfwb {

struct ErrorTarget {
  double max_rmse = 1e-3;
  std::vector<RenderMode> modes{RenderMode::Post, RenderMode::Preint};  // the candidates
  double min_rate = 0.25;   // slices per voxel
  double max_rate = 16.0;   // the finer frame of an estimate may reach this rate
  int frames = 3;           // timed frames for each mode's choice (median)
};

struct ErrorTargetRun {
  RenderMode mode = RenderMode::Post;
  double slices_per_voxel = 0.0;
  double estimated_rmse = 0.0;  // 4/3 RMSE against the frame at twice the rate
  double frame_ms = 0.0;        // 0 unless this run was timed (a mode's choice)
};

struct ErrorTargetChoice {
  FrameSettings settings;              // the caller's, with the chosen mode and rate
  ErrorTargetRun chosen;
  std::vector<ErrorTargetRun> runs;    // every estimate made, per mode by rising rate
};

// Throws tfwb::Error (naming --max-error) when the target is not positive, a candidate mode is
// not post or preint, or no rate up to max_rate / 2 meets the target.
ErrorTargetChoice choose_for_error(DocumentScene& scene, SliceRenderer& renderer, const FrameSettings& base,
                                   const ErrorTarget& target);

}  // namespace tfwb
