#pragma once
// The frame plan: every choice SliceRenderer::draw makes for one frame, computed from the
// settings and what is loaded, without a GL context (tests/render/test_frame_plan.cpp). Which
// compositor draws it (back to front, front to back with early ray termination, half-angle lit),
// the slice geometry, empty-space skipping and the three slab passes, the corrected TF table's
// read, the samples per slab, and the shader variant's switches.
#include <glm/glm.hpp>

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "classify/volume.h"
#include "render/camera.h"
#include "render/frame_settings.h"
#include "render/slicer/half_angle.h"
#include "render/slicer/slice_geometry.h"

namespace tfwb {

// What the renderer holds, as far as the plan needs to know.
struct LoadedScene {
  bool volume = false;
  Dims dims{};
  glm::dvec3 spacing_mm{1.0};
  bool tf = false;
  bool tf_2d = false;
  double tf_l0_mm = 1.0;
  bool uniform_shading_weight = false;  // every TF entry has the same shading weight
  bool gradients = false;         // a gradient texture
  bool shader_gradients = false;  // or gradients from the scalar texture (ShaderGradients)
  bool bspline_coefficients = false;  // the B-spline filter's, for the volume's dims
  bool preint = false;
  bool preint_indirect = false;
  bool preint_integrals = false;
  std::size_t preint_size = 0;
  std::size_t preint_gradient_bins = 0;
  double preint_length_mm = 0.0;
  double preint_l0_mm = 0.0;
  // What only the shaders read.
  double scalar_scale = 1.0;    // s per unit of the scalar texture
  bool y_axis = false;          // a multivariate 2D TF's y texture (2D TFs read y instead of g)
  double y_scale = 1.0;         // y per unit of the y texture
  glm::vec2 tf_size{0.f};       // entries along s (and g)
  float tf_shading_weight = 1.f;  // uniform_shading_weight: the weight every entry has
  glm::dvec3 gradient_factor{0.0};  // shader gradients: a texture difference -> grad f / g_max, per axis

  glm::dvec3 extent_mm() const { return {dims[0] * spacing_mm.x, dims[1] * spacing_mm.y, dims[2] * spacing_mm.z}; }
};

// The table of opacities corrected to the interior slabs' length (classify/tf/corrected_tf_table.h).
struct CorrectedTfTableChoice {
  std::size_t entries = 0;  // 0: none within its limits (corrected per fragment)
  bool nearest = false;     // read at the entry nearest s (else interpolated)
};

// What the plan asks of the renderer's caches, only where a choice depends on it (both build
// what they are asked for and keep it).
struct PlanLookups {
  // The fraction of bricks the TF leaves visible in `mode` with s reconstructed by `filter`;
  // null where it cannot be found.
  std::function<std::optional<double>(RenderMode, ReconstructionFilter)> visible_brick_fraction;
  // The corrected table for slabs of this length (mm).
  std::function<CorrectedTfTableChoice(double)> corrected_tf_table;
};

enum class Compositor {
  BackToFront,  // unlit: slices composited "over" (MIP: max)
  FrontToBack,  // unlit, early ray termination: "under", with masks of saturated pixels
  HalfAngle,    // lit: half-angle slices, eye pass and light pass per slice
};
const char* compositor_name(Compositor compositor);

// How the interior slabs of a post frame read the TF's opacity.
enum class CorrectedTfRead { PerFragment, Interpolated, Nearest };

// The passes a program serves; the eye's programs differ by the slab pass they draw.
enum class ShaderPass { Eye, SlabExit, SlabInterior, SlabEntry, Light, LightInit };

// The switches of the slice shader that hold for every program of a frame.
struct ShaderVariant {
  RenderMode mode = RenderMode::Post;
  bool tf_2d = false;
  bool y_axis = false;             // tf_2d looked up at (s, y) from the y texture (Y_AXIS)
  bool preint_integrals = false;
  bool shading = false;
  bool surface_scalar = false;
  bool needs_gradient = false;
  bool shader_gradients = false;   // needs_gradient, from the scalar texture (no gradient texture loaded)
  ReconstructionFilter filter = ReconstructionFilter::Trilinear;  // FILTER_BSPLINE, FILTER_CATMULL_ROM
  bool uniform_shading_weight = false;
  bool slice_depth_order = false;  // several polygons per slice, or front to back: depth per slice
  int samples_per_slab = 1;
  bool translucent = false;
  bool point_light = false;
  bool eye_lit = false;            // the eye pass reads the light buffer
  bool eye_perspective = false;    // the eye's rays start at a point
  bool light_perspective = false;  // the light's rays start at a point (a point light)
  bool ring_faces = false;         // the slab passes' rings are the box's faces
  CorrectedTfRead interior_read = CorrectedTfRead::PerFragment;
  bool clip = false;               // rays cut to the clip region (FrameSettings::clip)
  int extra_lights = 0;            // shaded frames: ShadingSettings::extra_lights (EXTRA_LIGHTS)
  bool environment = false;        // shaded frames with a reflection map (ENVIRONMENT)
};

struct FramePlan {
  RenderMode mode = RenderMode::Post;
  bool classifies = false;
  bool lit = false;
  bool translucent = false;
  Compositor compositor = Compositor::BackToFront;

  glm::dvec3 extent_mm{1.0};
  CameraFrame frame;                            // the eye's
  std::optional<HalfAngleSlicing> half_angle;   // lit frames
  double sample_spacing_mm = 1.0;               // along the view
  int samples_per_slab = 1;
  double view_spacing_mm = 1.0;                 // sample spacing * samples per slab
  double slice_spacing_mm = 1.0;                // along the slice axis
  glm::dvec3 axis{0.0, 0.0, 1.0};               // the slice axis
  SliceStack stack;
  double pixel_size_mm = 1.0;                   // the eye's pixel (at the box's far side in perspective)
  glm::dvec3 shading_light{0.0, 0.0, 1.0};      // toward the light, world space

  bool skip_empty_space = false;
  double visible_brick_fraction = 1.0;
  bool slab_passes = false;                     // the three passes of render/slicer/slab_passes.h
  bool ring_faces = false;                      // their rings from the box's faces
  std::size_t corrected_tf_entries = 0;
  CorrectedTfRead interior_read = CorrectedTfRead::PerFragment;

  std::size_t light_buffer_count = 0;           // 0 unlit, 1 shadows, 2 translucency
  int light_buffer_size = 0;

  ShaderVariant variant;
};

// The plan for `settings` over `loaded`. Throws std::invalid_argument for settings the loaded
// scene cannot serve, as SliceRenderer::draw documents.
FramePlan plan_frame(const FrameSettings& settings, const LoadedScene& loaded, const PlanLookups& lookups);

// The side of one pixel in mm at the far side of the box (perspective) or anywhere (orthographic).
double pixel_size_mm(const CameraFrame& frame);

// The fragment shader of `pass`'s program (render/slicer/shaders/<name>.parts).
const char* fragment_shader(ShaderPass pass);

// The #define lines (without "#define ") of the program for `pass` of a frame of `variant`: the
// switches of render/slicer/shaders/slice/inputs.glsl (MODE, SLAB_PASS and CORRECTED_TF_READ
// always, with values of render/slicer/shader_switches.h).
std::vector<std::string> shader_defines(const ShaderVariant& variant, ShaderPass pass);

}  // namespace tfwb
