#include "render/frame_settings.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "render/slicer/slice_geometry.h"

namespace tfwb {

const char* lighting_model_name(LightingModel model) {
  switch (model) {
    case LightingModel::None: return "none";
    case LightingModel::Shadows: return "shadows";
    case LightingModel::Translucent: return "translucent";
  }
  return "?";
}

std::optional<LightingModel> parse_lighting_model(const std::string& name) {
  for (LightingModel m : {LightingModel::None, LightingModel::Shadows, LightingModel::Translucent})
    if (name == lighting_model_name(m)) return m;
  return std::nullopt;
}

const char* skipping_name(EmptySpaceSkipping skipping) {
  switch (skipping) {
    case EmptySpaceSkipping::Auto: return "auto";
    case EmptySpaceSkipping::On: return "on";
    case EmptySpaceSkipping::Off: return "off";
  }
  return "?";
}

std::optional<EmptySpaceSkipping> parse_skipping(const std::string& name) {
  for (EmptySpaceSkipping k : {EmptySpaceSkipping::Auto, EmptySpaceSkipping::On, EmptySpaceSkipping::Off})
    if (name == skipping_name(k)) return k;
  return std::nullopt;
}

SceneNeeds scene_needs(const FrameSettings& settings, bool tf_is_2d) {
  SceneNeeds needs;
  const RenderModeInfo& mode = mode_info(settings.mode);
  needs.gradients = mode.needs_gradients || (mode.classifies && (settings.shading || tf_is_2d));
  needs.preintegration_table = mode.needs_preintegration;
  needs.preintegration_indirect = needs.preintegration_table && settings.global_light.model == LightingModel::Translucent;
  needs.bspline_coefficients = frame_filter(settings) == ReconstructionFilter::BSpline;
  return needs;
}

namespace {

// The depth range of the box along the viewing axis.
double view_depth_mm(const FrameSettings& settings, const glm::dvec3& extent_mm, const glm::dvec3& spacing_mm) {
  const CameraFrame frame = make_camera_frame(settings.camera, extent_mm, spacing_mm, settings.width, settings.height);
  const glm::dvec2 range = box_depth_range(extent_mm, -frame.forward);
  return range.y - range.x;
}

}  // namespace

bool is_shaded(const FrameSettings& settings) {
  return (classifies(settings.mode) && settings.shading) || settings.mode == RenderMode::Iso;
}

double sample_spacing_mm(const FrameSettings& settings, const glm::dvec3& extent_mm, const glm::dvec3& spacing_mm) {
  if (settings.slice_count > 0) return view_depth_mm(settings, extent_mm, spacing_mm) / settings.slice_count;
  if (settings.slice_count < 0) throw std::invalid_argument("the slice count must be positive");
  if (!(settings.slices_per_voxel > 0.0) || !std::isfinite(settings.slices_per_voxel))
    throw std::invalid_argument("slices per voxel must be positive");
  return std::min({spacing_mm.x, spacing_mm.y, spacing_mm.z}) / settings.slices_per_voxel;
}

int effective_samples_per_slab(const FrameSettings& settings, const glm::dvec3& extent_mm, const glm::dvec3& spacing_mm) {
  if (settings.samples_per_slab < 0 || settings.samples_per_slab > kMaxSamplesPerSlab)
    throw std::invalid_argument("samples per slab must be 1 to " + std::to_string(kMaxSamplesPerSlab) + " (or " +
                                std::to_string(kAutomaticSamplesPerSlab) + ", automatic), not " +
                                std::to_string(settings.samples_per_slab));
  if (!classifies(settings.mode) || settings.global_light.enabled()) return 1;
  if (settings.samples_per_slab != kAutomaticSamplesPerSlab) return settings.samples_per_slab;
  const double samples = settings.slice_count > 0
                             ? settings.slice_count
                             : view_depth_mm(settings, extent_mm, spacing_mm) / sample_spacing_mm(settings, extent_mm, spacing_mm);
  return static_cast<int>(std::clamp(std::floor(samples / kMinAutomaticSlices), 1.0, double(kMaxSamplesPerSlab)));
}

double slice_spacing_mm(const FrameSettings& settings, const glm::dvec3& extent_mm, const glm::dvec3& spacing_mm) {
  return sample_spacing_mm(settings, extent_mm, spacing_mm) * effective_samples_per_slab(settings, extent_mm, spacing_mm);
}

}  // namespace tfwb
