#pragma once
// The CPU reference integrator: the converged image every render error is measured against
// (DESIGN.md). Same camera, same textures (trilinear reconstruction of the same floats), same TF
// lookup and shading as the slice renderer, but each ray is integrated through the box over its
// exact entry and exit, in sub-steps of at most `step_voxels` of the smallest voxel spacing.
//
// Each sub-step is treated exactly as a homogeneous segment of its midpoint's optics:
// alpha = 1 - exp(-tau h), C = c' alpha, composited front to back (seed eq. 2.3-2.13). This is
// the midpoint rule for the optical depth and the emission, so the image error falls as h^2;
// docs/rendering.md and test_reference_integrator show halving h changes the image by < 1e-4 RMSE.
#include <functional>

#include "render/frame_settings.h"
#include "render/image/image.h"
#include "render/slicer/scene_data.h"

namespace tfwb {

struct ReferenceOptions {
  double step_voxels = 1.0 / 16.0;  // largest sub-step, in units of the smallest voxel spacing
  // Preclass: integrate the pre-classified field (interpolated voxel RGBA) instead of the true
  // one, to check the slice renderer's preclass mode against its own limit.
  bool integrate_preclassified = false;
  // Called with the fraction of rows done (0..1), possibly from worker threads.
  std::function<void(double)> progress = nullptr;
};

// Post and Preint give the exact post-classified volume rendering integral (pre-integration
// approximates that same integral); Preclass gives it too unless integrate_preclassified; Mip the
// maximum m of s along the ray as premultiplied grey (m, m, m, m); Iso the first crossing of iso_value,
// shaded. Multi-threaded over rows. Throws std::invalid_argument when the scene lacks what the
// mode needs.
RgbaImage render_reference(const SceneData& scene, const FrameSettings& settings, const ReferenceOptions& options = {});

}  // namespace tfwb
