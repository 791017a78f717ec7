// The frame plan (render/slicer/frame_plan.h): the checks and choices of a frame, without GL.
#include "render/slicer/frame_plan.h"

#include <cmath>
#include <stdexcept>

#include "render/optics.h"
#include "render/slicer/shader_switches.h"

namespace tfwb {
namespace {

std::string mode_error(RenderMode mode, const char* what) { return std::string(mode_name(mode)) + what; }

// What the loaded scene must hold for `settings`; throws what draw throws without it.
void check_loaded(const FrameSettings& settings, const LoadedScene& loaded) {
  if (!loaded.volume) throw std::invalid_argument("no volume loaded");
  const bool classifies = tfwb::classifies(settings.mode);
  if (classifies && !loaded.tf) throw std::invalid_argument(mode_error(settings.mode, " needs a transfer function"));
  const SceneNeeds needs = scene_needs(settings, loaded.tf && loaded.tf_2d);
  if (needs.gradients && !loaded.gradients && !loaded.shader_gradients) throw std::invalid_argument(mode_error(settings.mode, " with these settings needs gradients"));
  const ReconstructionFilter filter = frame_filter(settings);
  if (needs.bspline_coefficients && !loaded.bspline_coefficients)
    throw std::invalid_argument("the bspline filter needs the volume's B-spline coefficients (set_bspline_coefficients)");
  if (is_cubic(filter) && needs.gradients && !loaded.shader_gradients)
    throw std::invalid_argument(std::string("the ") + filter_name(filter) +
                                " filter's gradients are its derivative, scaled as shader gradients (set_shader_gradients)");
  if (settings.local_shading.extra_lights.size() > kMaxExtraLights)
    throw std::invalid_argument("local shading takes at most " + std::to_string(kMaxExtraLights) +
                                " lights besides the key light");
  if (settings.global_light.enabled() && !lightable(settings.mode))
    throw std::invalid_argument("lighting works in the " + mode_names("and", lightable) + " modes, not in " +
                                mode_name(settings.mode));
}

// Preint: a table (or integrals) of the TF's dimension, for this slab length (or the TF's l0).
void check_preint(const FramePlan& plan, const LoadedScene& loaded) {
  if (plan.mode != RenderMode::Preint) return;
  if (!loaded.preint) throw std::invalid_argument("preint needs a pre-integration table");
  if ((loaded.preint_gradient_bins > 1) != loaded.tf_2d)
    throw std::invalid_argument(loaded.tf_2d ? "preint with a 2D TF needs a table or integrals per gradient node"
                                             : "preint with a 1D TF needs a 2D pre-integration table or one row of integrals");
  const double spacing = plan.sample_spacing_mm;
  if (loaded.preint_integrals) {
    if (std::abs(loaded.preint_l0_mm - loaded.tf_l0_mm) > 1e-9 * loaded.tf_l0_mm)
      throw std::invalid_argument("the pre-integration integrals are for l0 = " + std::to_string(loaded.preint_l0_mm) +
                                  " mm but the TF's l0 is " + std::to_string(loaded.tf_l0_mm) + " mm");
  } else if (std::abs(loaded.preint_length_mm - spacing) > 1e-6 * spacing) {
    throw std::invalid_argument("the pre-integration table is for slabs of " + std::to_string(loaded.preint_length_mm) +
                                " mm but the samples are " + std::to_string(spacing) + " mm apart (slices " +
                                std::to_string(plan.view_spacing_mm) + " mm apart, " +
                                std::to_string(plan.samples_per_slab) + " per slab)");
  }
  if (plan.translucent && !loaded.preint_indirect)
    throw std::invalid_argument("translucent preint needs the pre-integration table's indirect channels");
}

// The slices: along the view, or (lit) along the half-angle axis.
void plan_geometry(FramePlan& plan, const FrameSettings& settings, const LoadedScene& loaded) {
  const glm::dvec3 extent = plan.extent_mm;
  plan.frame = make_camera_frame(settings.camera, extent, loaded.spacing_mm, settings.width, settings.height);
  plan.sample_spacing_mm = sample_spacing_mm(settings, extent, loaded.spacing_mm);
  plan.samples_per_slab = effective_samples_per_slab(settings, extent, loaded.spacing_mm);
  plan.view_spacing_mm = plan.sample_spacing_mm * plan.samples_per_slab;  // slice_spacing_mm
  check_preint(plan, loaded);
  const CameraFrame& frame = plan.frame;
  if (plan.lit && frame.projection == Projection::Perspective && glm::all(glm::lessThan(glm::abs(frame.eye), 0.5 * extent)))
    throw std::invalid_argument("shadows and translucency need the eye outside the volume (half-angle slices cannot "
                                "start at an eye inside the box)");
  if (plan.lit) plan.half_angle = half_angle_slicing(settings, frame, extent, plan.view_spacing_mm);
  plan.slice_spacing_mm = plan.lit ? plan.half_angle->slice_spacing_mm : plan.view_spacing_mm;
  plan.axis = plan.lit ? plan.half_angle->axis : -frame.forward;
  plan.pixel_size_mm = pixel_size_mm(frame);
  // One pixel of margin around each slab's cover polygon (at the far side of the box under
  // perspective) absorbs the rasterizer's sub-pixel rounding; the shader clips exactly.
  plan.stack = covering_slices_along(extent, frame, plan.axis, plan.slice_spacing_mm, plan.pixel_size_mm);
  plan.shading_light = plan.lit ? plan.half_angle->light_direction : light_direction(frame, settings.local_shading);
  plan.light_buffer_count = !plan.lit ? 0 : plan.translucent ? 2 : 1;
  plan.light_buffer_size = plan.lit ? plan.half_angle->light_frame.width : 0;
}

// The crop box's share of the box's volume (1 without a crop).
double crop_share(const ClipSettings& clip, const glm::dvec3& extent) {
  if (!clip.crop) return 1.0;
  const glm::dvec3 size = glm::max(glm::min(clip.crop_hi, 0.5 * extent) - glm::max(clip.crop_lo, -0.5 * extent), glm::dvec3(0.0));
  return size.x * size.y * size.z / (extent.x * extent.y * extent.z);
}

// Empty-space skipping, the slab passes and the corrected table.
void plan_skipping(FramePlan& plan, const FrameSettings& settings, const LoadedScene& loaded, const PlanLookups& lookups) {
  // Post interior slabs of a 1D TF all have the slab length: their opacities can come corrected
  // to it from a table (FrameSettings::corrected_tf_table), if the frame has the three passes.
  // (Not with clipping: a clipped interior slab is shorter than the cell the passes assume.)
  const bool passes_fit = !plan.lit && settings.interior_slabs && plan.frame.projection == Projection::Orthographic &&
                          !settings.clip.enabled();
  const bool table_fits =
      passes_fit && settings.corrected_tf_table && settings.mode == RenderMode::Post && loaded.tf && !loaded.tf_2d;
  // The table, built only for a frame that asks (it is kept).
  std::optional<CorrectedTfTableChoice> table;
  const auto corrected_table = [&] {
    if (!table)
      table = lookups.corrected_tf_table(plan.slice_spacing_mm / plan.samples_per_slab /
                                         std::abs(glm::dot(plan.frame.forward, plan.axis)));
    return *table;
  };
  // Empty-space skipping: unlit post / preint / preclass frames whose slices all stand in front
  // of the eye (an eye inside the box has a frustum-wide last slice). Above 90 % of the bricks
  // visible, only unshaded frames with the corrected table: their passes pay even then (6-8 %
  // on Marschner-Lobb, all visible), where shaded ones and whole slices lost (docs/speed.md).
  // With a cubic filter the bricks' ranges are that filter's: they bound what it returns in each
  // brick's region (classify/analysis/cubic_brick_ranges.h).
  const bool eye_cuts_box = plan.stack.last_is_frustum_section;
  if (!plan.lit && plan.classifies && !eye_cuts_box && settings.skipping != EmptySpaceSkipping::Off) {
    if (const std::optional<double> fraction = lookups.visible_brick_fraction(settings.mode, frame_filter(settings))) {
      plan.visible_brick_fraction = *fraction;
      // A crop box leaves out the bricks outside it too (about its share of the box).
      const double drawn = *fraction * crop_share(settings.clip, plan.extent_mm);
      plan.skip_empty_space = settings.skipping == EmptySpaceSkipping::On || drawn <= 0.9 ||
                              (table_fits && !settings.shading && corrected_table().entries > 0);
    }
  }
  // Only with skipping: whole slices, which need no depth test otherwise, were measured to lose
  // 1-4 % with the passes (docs/speed.md).
  plan.slab_passes = passes_fit && plan.skip_empty_space;
  if (plan.slab_passes && table_fits) {
    plan.corrected_tf_entries = corrected_table().entries;
    if (plan.corrected_tf_entries > 0)
      plan.interior_read = corrected_table().nearest ? CorrectedTfRead::Nearest : CorrectedTfRead::Interpolated;
  }
  // With every brick visible the rings come from the box's faces (render/slicer/slab_passes.h).
  plan.ring_faces = plan.slab_passes && plan.visible_brick_fraction >= 1.0;
}

ShaderVariant plan_variant(const FramePlan& plan, const FrameSettings& settings, const LoadedScene& loaded) {
  ShaderVariant v;
  v.mode = settings.mode;
  v.tf_2d = loaded.tf && loaded.tf_2d;
  v.y_axis = v.tf_2d && loaded.y_axis;
  v.preint_integrals = settings.mode == RenderMode::Preint && loaded.preint_integrals;
  v.shading = plan.classifies && settings.shading;
  v.surface_scalar = v.shading && settings.surface_scalar;
  v.needs_gradient = scene_needs(settings, v.tf_2d).gradients;
  // The gradient texture where one is loaded, else the scalar texture's differences.
  // (A cubic filter's gradients are its own derivative.)
  v.filter = frame_filter(settings);
  v.shader_gradients = v.needs_gradient && !is_cubic(v.filter) && !loaded.gradients && loaded.shader_gradients;
  v.uniform_shading_weight = v.shading && loaded.uniform_shading_weight;
  v.slice_depth_order = plan.skip_empty_space || plan.compositor == Compositor::FrontToBack || plan.slab_passes;
  v.samples_per_slab = plan.samples_per_slab;
  v.translucent = plan.lit && plan.translucent;
  v.point_light = plan.lit && plan.half_angle->point_light;
  v.eye_lit = plan.lit;
  v.eye_perspective = plan.frame.projection == Projection::Perspective;
  v.light_perspective = plan.lit && plan.half_angle->light_frame.projection == Projection::Perspective;
  v.ring_faces = plan.ring_faces;
  v.interior_read = plan.interior_read;
  v.clip = settings.clip.enabled();
  const bool shades = is_shaded(settings);
  v.extra_lights = shades ? static_cast<int>(settings.local_shading.extra_lights.size()) : 0;
  v.environment = shades && settings.local_shading.environment != nullptr;
  return v;
}

}  // namespace

double pixel_size_mm(const CameraFrame& frame) {
  return 2.0 * frame.half_width / frame.width * (frame.projection == Projection::Perspective ? frame.far_mm : 1.0);
}

const char* compositor_name(Compositor compositor) {
  switch (compositor) {
    case Compositor::BackToFront: return "back to front";
    case Compositor::FrontToBack: return "front to back";
    case Compositor::HalfAngle: return "half-angle";
  }
  return "?";
}

FramePlan plan_frame(const FrameSettings& settings, const LoadedScene& loaded, const PlanLookups& lookups) {
  check_loaded(settings, loaded);
  FramePlan plan;
  plan.mode = settings.mode;
  plan.classifies = classifies(settings.mode);
  plan.lit = settings.global_light.enabled();
  plan.translucent = settings.global_light.model == LightingModel::Translucent;
  plan.extent_mm = loaded.extent_mm();
  plan_geometry(plan, settings, loaded);
  const EarlyRayTermination& termination = settings.early_termination;
  const bool front_to_back = !plan.lit && plan.classifies && termination.enabled;
  plan.compositor = plan.lit ? Compositor::HalfAngle : front_to_back ? Compositor::FrontToBack : Compositor::BackToFront;
  plan_skipping(plan, settings, loaded, lookups);
  if (front_to_back && (!(termination.opacity > 0.0 && termination.opacity <= 1.0) || termination.check_every_samples < 1))
    throw std::invalid_argument("early ray termination needs an opacity in (0, 1] and checks every >= 1 samples");
  plan.variant = plan_variant(plan, settings, loaded);
  return plan;
}

const char* fragment_shader(ShaderPass pass) {
  switch (pass) {
    case ShaderPass::Light: return "slice_light.frag";
    case ShaderPass::LightInit: return "slice_light_init.frag";
    default: return "slice_eye.frag";
  }
}

std::vector<std::string> shader_defines(const ShaderVariant& v, ShaderPass pass) {
  const char* slab_pass = pass == ShaderPass::SlabExit       ? "SLAB_EXIT"
                          : pass == ShaderPass::SlabInterior ? "SLAB_INTERIOR"
                          : pass == ShaderPass::SlabEntry    ? "SLAB_ENTRY"
                                                             : "SLAB_WHOLE";
  const bool corrected = pass == ShaderPass::SlabInterior && v.interior_read != CorrectedTfRead::PerFragment;
  const char* read = !corrected                                   ? "CORRECTED_TF_NONE"
                     : v.interior_read == CorrectedTfRead::Nearest ? "CORRECTED_TF_NEAREST"
                                                                   : "CORRECTED_TF_INTERPOLATED";
  std::vector<std::string> d{"MODE " + shader_mode_value(v.mode), std::string("SLAB_PASS ") + slab_pass,
                             std::string("CORRECTED_TF_READ ") + read};
  if (pass == ShaderPass::LightInit) {
    if (v.translucent) d.push_back("TRANSLUCENT");
    return d;
  }
  if (v.tf_2d) d.push_back("TF_2D");
  if (v.y_axis) d.push_back("Y_AXIS");
  if (v.preint_integrals) d.push_back("PREINT_INTEGRALS");
  if (v.shading) d.push_back("SHADING");
  if (v.surface_scalar) d.push_back("SURFACE_SCALAR");
  if (v.needs_gradient) d.push_back("NEEDS_GRADIENT");
  if (v.shader_gradients) d.push_back("SHADER_GRADIENTS");
  if (v.filter == ReconstructionFilter::BSpline) d.push_back("FILTER_BSPLINE");
  if (v.filter == ReconstructionFilter::CatmullRom) d.push_back("FILTER_CATMULL_ROM");
  if (v.uniform_shading_weight) d.push_back("UNIFORM_SHADING_WEIGHT");
  if (v.slice_depth_order) d.push_back("SLICE_DEPTH_ORDER");
  if (v.samples_per_slab > 1) d.push_back("SLAB_SAMPLES " + std::to_string(v.samples_per_slab));
  if (v.translucent) d.push_back("TRANSLUCENT");
  if (v.point_light) d.push_back("POINT_LIGHT");
  if (v.clip) d.push_back("CLIP");
  if (pass == ShaderPass::Light) {
    if (v.light_perspective) d.push_back("PERSPECTIVE");
    return d;
  }
  if (v.eye_lit) d.push_back("EYE_LIT");
  if (v.extra_lights > 0) d.push_back("EXTRA_LIGHTS " + std::to_string(v.extra_lights));
  if (v.environment) d.push_back("ENVIRONMENT");
  if (v.eye_perspective) d.push_back("PERSPECTIVE");
  if (v.ring_faces && (pass == ShaderPass::SlabExit || pass == ShaderPass::SlabEntry)) d.push_back("RING_FACES");
  return d;
}

}  // namespace tfwb
