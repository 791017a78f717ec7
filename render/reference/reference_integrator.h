#pragma once
// The CPU reference integrator: the converged image every render error is measured against
// (DESIGN.md). Same camera, same textures (the same floats), same TF
// lookup and shading as the slice renderer, the same reconstruction filter (FrameSettings::filter:
// render/reference/cubic_sampler.h for the cubics), but each ray is integrated through the box over its
// exact entry and exit, in sub-steps of at most `step_voxels` of the smallest voxel spacing.
//
// With a tolerance (the default) the emission-absorption modes integrate each ray by adaptive
// Simpson quadrature of the optical depth and the emission, cut at the cells' faces and refined
// until the segments' error estimates sum to at most the tolerance (render/reference/adaptive_ray.h),
// so a sharp TF (a narrow peak, a one-node spike) is integrated as exactly as a smooth one. With
// tolerance 0 (the fixed rule) each sub-step is a homogeneous segment of its midpoint's optics:
// alpha = 1 - exp(-tau h), C = c' alpha, composited front to back (seed eq. 2.3-2.13), the
// midpoint rule, whose error falls as h^2. Shadow rays keep fixed sub-steps (docs/rendering.md).
#include <functional>
#include <vector>

#include "render/frame_settings.h"
#include "render/image/image.h"
#include "render/slicer/scene_data.h"

namespace tfwb {

struct ReferenceOptions {
  double step_voxels = 1.0 / 16.0;  // largest sub-step, in units of the smallest voxel spacing
  // Post, preint, preclass: the largest estimated error a pixel may keep, in premultiplied colour
  // and opacity (its estimates summed over the ray's sub-steps); 0 integrates in fixed sub-steps
  // of step_voxels, the rule this reference had before it refined.
  double tolerance = 1e-6;
  double min_step_voxels = 1.0 / 65536.0;  // no sub-step is refined below this
  // Preclass: integrate the pre-classified field (interpolated voxel RGBA) instead of the true
  // one, to check the slice renderer's preclass mode against its own limit.
  bool integrate_preclassified = false;
  // The continuous field itself instead of a reconstruction of the voxels (an image of the truth,
  // for volumes with a known field: classify/io/synthetic_volumes.h SyntheticField): s at a point
  // of the box frame (mm, centred at the origin), in the scene's s units. Where the frame reads
  // gradients, its central differences over 1e-4 of the smallest spacing, scaled as the scene's
  // ShaderGradients (which it must have). Not with integrate_preclassified.
  std::function<double(const glm::dvec3&)> analytic = nullptr;
  // Called with the fraction of rows done (0..1), possibly from worker threads.
  std::function<void(double)> progress = nullptr;
};

// Post and Preint give the exact post-classified volume rendering integral (pre-integration
// approximates that same integral); Preclass gives it too unless integrate_preclassified; Mip the
// maximum m of s along the ray as premultiplied grey (m, m, m, m); Iso the first crossing of iso_value,
// shaded. Multi-threaded over rows. Throws std::invalid_argument when the scene lacks what the
// mode needs.
RgbaImage render_reference(const SceneData& scene, const FrameSettings& settings, const ReferenceOptions& options = {});

// The reference image with its own error estimate: per pixel the sum over its ray's sub-steps of
// the estimated error (at most the tolerance unless a sub-step reached min_step_voxels or a ray
// its segment limit; 0 in MIP and iso, and in fixed sub-steps, which estimate nothing).
struct ReferenceResult {
  RgbaImage image;
  std::vector<float> pixel_error;  // width * height, row-major as the image
  double max_error = 0.0;          // the largest and the RMS of pixel_error
  double rms_error = 0.0;
  double mean_segments = 0.0;      // sub-steps per pixel whose ray meets the box, on average
};
ReferenceResult render_reference_estimated(const SceneData& scene, const FrameSettings& settings,
                                           const ReferenceOptions& options = {});

}  // namespace tfwb
