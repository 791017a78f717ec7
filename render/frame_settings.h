#pragma once
// What one image is made of besides the data: mode, shading, camera, image size, slice rate.
// Shared by the slice renderer and the CPU reference integrator. (Frame*, not Render*: a TF
// document's own RenderSettings live in widgets/render_settings.h; the scene translates them into
// these. The modes are classify/render_mode.h's, shared by both.)
#include <glm/glm.hpp>

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "classify/reconstruction_filter.h"
#include "classify/render_mode.h"
#include "render/camera.h"
#include "render/image/image.h"

namespace tfwb {

struct EnvironmentMap;

// A light of local shading besides the key light: a direction fixed relative to the camera and
// a colour (linear RGB intensity).
struct ShadingLight {
  glm::dvec3 direction_in_view{0.0, 0.0, 1.0};  // x right, y up, z toward the viewer; normalized on use
  glm::dvec3 color{1.0, 1.0, 1.0};
  bool operator==(const ShadingLight&) const = default;
};
// The key light and at most this many more: four lights in all.
inline constexpr std::size_t kMaxExtraLights = 3;

// Blinn-Phong, two-sided (seed ch. 8, 12), with a reflection map (seed ch. 13):
//   f_s = ka + kd |n.l| + ks |n.h|^shininess                      the key light (white)
//       + sum_i c_i (kd |n.l_i| + ks |n.h_i|^shininess)            the extra lights
//       + reflectivity E(R(v, n))                                  the environment
// with each light's direction fixed relative to the camera (the key light a head light from the
// upper left) and E the environment map's radiance along the view vector reflected about the
// normal that faces the viewer (in world space: the map stays with the volume's space). In
// half-angle lit frames the key light is the one that casts shadows; the extra lights and the
// environment light the samples unshadowed.
struct ShadingSettings {
  double ambient = 0.2;
  double diffuse = 0.6;
  double specular = 0.2;
  double shininess = 32.0;
  glm::dvec3 light_in_view{-0.35, 0.45, 1.0};  // the key light; x right, y up, z toward the viewer; normalized on use
  std::vector<ShadingLight> extra_lights;       // at most kMaxExtraLights
  std::shared_ptr<const EnvironmentMap> environment;  // null: no reflection map
  double reflectivity = 0.4;                          // with an environment: its weight
  bool operator==(const ShadingSettings&) const = default;  // the environment by identity
};

// Volumetric lighting by half-angle slicing (seed ch. 16.4-16.5, docs/rendering.md "Lighting").
// The light shines from ShadingSettings::light_in_view (eye space, toward the light), which local
// shading uses too.
enum class LightingModel {
  None,         // emission and absorption, optional local shading: no light buffer
  Shadows,      // direct light attenuated by the TF opacity toward the light: one light buffer
  Translucent,  // shadows plus blurred indirect light through the TF's indirect channel: two
};
const char* lighting_model_name(LightingModel model);
std::optional<LightingModel> parse_lighting_model(const std::string& name);

struct GlobalLightSettings {
  LightingModel model = LightingModel::None;
  glm::dvec3 color{1.0, 1.0, 1.0};  // linear RGB intensity of the light
  // Spotlight mask: the light's intensity across its view (row 0 at the light view's top,
  // premultiplied RGB used, alpha ignored) multiplies the colour; null for a uniform light.
  std::shared_ptr<const RgbaImage> light_map;
  // 0: a directional light. > 0: a point light at this distance (mm) from the box centre along
  // the light direction; it must see the whole box (outside its bounding sphere).
  double point_distance_mm = 0.0;
  double blur_angle_deg = 30.0;  // Translucent: apex angle theta of the indirect light's blur cone, [0, 90]
  double phase_g = 0.0;          // Translucent: Henyey-Greenstein asymmetry in [-0.99, 0.99]
  // The light buffer is square, light_buffer_scale * max(image width, height) texels across.
  double light_buffer_scale = 1.0;

  bool enabled() const { return model != LightingModel::None; }
  bool operator==(const GlobalLightSettings&) const = default;  // the light map by identity
};

// Empty-space skipping (docs/speed.md): slices drawn only over the bricks of the volume where the
// TF's opacity can be non-zero. The image is the same either way (to float rounding).
enum class EmptySpaceSkipping {
  // On when at most 90 % of the bricks are visible (else the bricks cost more than they save),
  // or for unshaded post frames whose interior slabs read the corrected TF table (corrected_tf_table).
  Auto,
  On,
  Off,
};
const char* skipping_name(EmptySpaceSkipping skipping);
std::optional<EmptySpaceSkipping> parse_skipping(const std::string& name);

// Early ray termination for slicing (docs/speed.md): slices drawn front to back, and whenever
// the slices drawn since the last check hold check_every_samples samples along the rays (at
// least one slice) the pixels whose opacity reached `opacity` are masked in the depth buffer, so
// later slices' fragments there are not shaded. What it leaves out is at most 1 - opacity per
// channel of a pixel (premultiplied colours behind it are at most 1). Used by unlit post, preint
// and preclass frames; others ignore it.
struct EarlyRayTermination {
  bool enabled = false;
  double opacity = 0.99;
  int check_every_samples = 16;
  bool operator==(const EarlyRayTermination&) const = default;
};

// Clipping: what lies outside an axis-aligned crop box or on the far side of one plane is left
// out of the image, by the slicer and the reference alike: each ray's interval through the box is
// cut to the clip region (render/clip.h), so slabs and steps end exactly at its faces. Both in the
// box frame: mm along the volume's index axes, the box centred at the origin (box corner voxel
// (0, 0, 0)'s cell starts at -extent / 2).
struct ClipSettings {
  bool crop = false;
  glm::dvec3 crop_lo{0.0}, crop_hi{0.0};  // with crop: the kept box, inside [-extent / 2, extent / 2]
  bool plane = false;
  glm::dvec3 plane_normal{0.0, 0.0, 1.0};  // with plane: keeps the points p with dot(n, p) <= offset
  double plane_offset = 0.0;
  bool enabled() const { return crop || plane; }
  bool operator==(const ClipSettings&) const = default;
};

// FrameSettings::samples_per_slab: at most 8; 0 chooses, keeping at least 16 slices.
inline constexpr int kMaxSamplesPerSlab = 8;
inline constexpr int kAutomaticSamplesPerSlab = 0;
inline constexpr int kMinAutomaticSlices = 16;

struct FrameSettings {
  RenderMode mode = RenderMode::Post;
  bool shading = false;
  // With shading: the shading weight is scaled by the surface scalar S = 1 - (1 - g)^2, so that
  // homogeneous regions (g near 0) stay unshaded. Off: the TF's shading weight alone blends in
  // Blinn-Phong, whatever g (seed ch. 16). Iso shades its surface fully either way.
  bool surface_scalar = true;
  CameraSpec camera;
  int width = 256;
  int height = 256;
  // The sampling along the view: samples spaced smallest voxel spacing / slices_per_voxel, or,
  // when slice_count > 0, that many over the box's depth range along the viewing axis. Each
  // slice's slab holds samples_per_slab of them (the slices are that many samples apart).
  double slices_per_voxel = 1.0;
  int slice_count = 0;
  double iso_value = 0.5;                 // Iso: the surface s = iso_value (s in [0, 1])
  glm::dvec3 iso_color{0.9, 0.85, 0.75};  // Iso: reflective colour of the surface
  ShadingSettings local_shading;
  GlobalLightSettings global_light;
  // Used by unlit post, preint and preclass frames with the eye outside the box; other frames
  // draw whole slices whatever it says.
  EmptySpaceSkipping skipping = EmptySpaceSkipping::Auto;
  EarlyRayTermination early_termination;
  // Orthographic frames drawn with empty-space skipping (back to front, or front to back with
  // early termination): the slabs wholly inside the box drawn by a shader that neither clips
  // them nor rescales table entries, each ray's first and last slab in passes of their own
  // (render/slicer/slab_passes.h). The image is the same (to float rounding); off draws every slab
  // with the clipping shader.
  bool interior_slabs = true;
  // Post, 1D TF, interior slabs: read the opacity already corrected to the slab length D from
  // a table instead of a log and an exp per sample (classify/tf/corrected_tf_table.h): at the
  // entry nearest s within 1e-3 min(1, (D / l0)^3) of correcting per sample where that fits in
  // 16384 entries, else interpolated within 1e-5 where that fits in 4096; a TF that needs more
  // (an opacity ramp into 1 at thin slabs) is corrected per fragment.
  bool corrected_tf_table = true;
  // Unlit post, preint and preclass frames: each slice's slab taken in this many equal sub-slabs
  // (1 to 8), each classified as a slab of its own and composited front to back in the fragment,
  // so that the rays are sampled as before from a stack of 1/samples_per_slab the slices: the
  // sub-slabs fall where the slabs of one sample each would (the image differs by float rounding),
  // and rasterizing and blending, on llvmpipe about half of an unshaded post frame, are paid per
  // slice (docs/speed.md). kAutomaticSamplesPerSlab: the most (up to 8) that leave at least
  // kMinAutomaticSlices slices over the box's depth. Lit, MIP and iso frames take one sample per
  // slab whatever it says.
  int samples_per_slab = 1;
  ClipSettings clip;
  // How s is reconstructed between the voxels (classify/reconstruction_filter.h), in every mode
  // but preclass (which interpolates the classified voxels): with a cubic filter the gradients
  // are the filter's own derivative (the scene's ShaderGradients scale them), and empty-space
  // skipping takes bricks whose ranges bound what the filter returns in them
  // (classify/analysis/cubic_brick_ranges.h).
  ReconstructionFilter filter = ReconstructionFilter::Trilinear;
  // Every field: two settings that compare equal draw the same image.
  bool operator==(const FrameSettings&) const = default;
};

// What a mode reads besides the scalar texture and the TF, so a scene computes only that.
struct SceneNeeds {
  bool gradients = false;          // shading (normals, surface scalar or not), 2D TF (g axis), iso normals
  bool preintegration_table = false;
  bool preintegration_indirect = false;  // preint + translucent: the table's indirect channels
  bool bspline_coefficients = false;     // the B-spline filter's prefiltered coefficients
};
SceneNeeds scene_needs(const FrameSettings& settings, bool tf_is_2d);

// The filter a frame of `settings` reconstructs s with: FrameSettings::filter, trilinear in
// preclass (which interpolates the classified voxels, whatever the filter).
inline ReconstructionFilter frame_filter(const FrameSettings& settings) {
  return mode_info(settings.mode).classifies_voxels ? ReconstructionFilter::Trilinear : settings.filter;
}

// Whether frames of `settings` are shaded (Blinn-Phong, the extra lights, the reflection map):
// the classifying modes with `shading`, and iso, which shades its surface whatever `shading` says.
bool is_shaded(const FrameSettings& settings);

// The spacing in mm of the samples along the view for a box of `extent_mm`, voxels of
// `spacing_mm` and the camera of `settings`: the slab length a pre-integration table for these
// settings is built for. Throws std::invalid_argument for a rate or count that is not positive.
double sample_spacing_mm(const FrameSettings& settings, const glm::dvec3& extent_mm, const glm::dvec3& spacing_mm);

// The sub-slabs per slab a frame of `settings` draws: FrameSettings::samples_per_slab where it
// applies (chosen for kAutomaticSamplesPerSlab), else 1. Throws std::invalid_argument when
// samples_per_slab is outside 0..8.
int effective_samples_per_slab(const FrameSettings& settings, const glm::dvec3& extent_mm, const glm::dvec3& spacing_mm);

// The slice spacing in mm: sample_spacing_mm * effective_samples_per_slab.
double slice_spacing_mm(const FrameSettings& settings, const glm::dvec3& extent_mm, const glm::dvec3& spacing_mm);

}  // namespace tfwb
