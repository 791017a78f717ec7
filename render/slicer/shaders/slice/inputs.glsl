// One fragment of one slice: the contribution of the slab of thickness slice_spacing_mm (along
// the slice axis) centred on the slice. Unlit, the axis is the viewing axis and slices are
// composited back to front with glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA):
// C = C_i + (1 - alpha_i) C_behind (seed eq. 2.11). The first and last slab on each ray reach
// exactly to where the ray enters and leaves the box, so the slabs of a ray tile its box
// interval with no gap and no overlap.
// Variants by a few switches (#defines that render/slicer/frame_plan.cpp shader_defines() makes;
// the values of MODE, SLAB_PASS and CORRECTED_TF_READ come from render/slicer/shader_switches.h):
//   MODE: MODE_POST, MODE_PREINT, MODE_PRECLASS, MODE_MIP, MODE_ISO; TF_2D (Y_AXIS: its second
//     coordinate is the y texture's y instead of g, sampling.glsl tf_y_at); PREINT_INTEGRALS (preint:
//     the slab from the TF's integral functions along s, classify/preintegration/
//     preintegration_integrals.h, instead of a table per slab length);
//   FILTER_BSPLINE, FILTER_CATMULL_ROM: s reconstructed by a cubic (filters.glsl), gradients
//     from its derivative; else the texture's trilinear reconstruction;
//   SHADING (with SURFACE_SCALAR unless the surface scalar is switched off, UNIFORM_SHADING_WEIGHT
//     when every TF entry has the same shading weight); NEEDS_GRADIENT; SHADER_GRADIENTS (the
//     gradients from the scalar texture's differences, sampling.glsl gradient_at, instead of
//     the gradient texture);
//   PERSPECTIVE when the pass's rays (the eye's, or the light's in the light pass) start at a
//     point; orthographic passes take their ray's direction, its reciprocal and the slab length
//     from uniforms, so that a fragment does no division for them;
//   half-angle lighting (seed ch. 16.4-16.5, docs/rendering.md), in the programs of
//     render/slicer/shaders/*.parts: slice_eye.frag (EYE_LIT: the eye pass, lit by the light
//     buffer), slice_light.frag (the same slice seen from the light, attenuating the light
//     buffer), slice_light_init.frag (a light map into the light buffer); TRANSLUCENT; POINT_LIGHT;
//   SLAB_PASS: orthographic frames with empty-space skipping in three passes
//     (render/slicer/slab_passes.h): SLAB_EXIT draws only each ray's last slab, SLAB_INTERIOR
//     slabs that are whole cells (no clipping, no rescaling), SLAB_ENTRY only each ray's first
//     slab; SLAB_WHOLE every slab, clipped; RING_FACES: the rings are the box's faces;
//   CORRECTED_TF_READ (post, 1D TF, interior slabs): CORRECTED_TF_INTERPOLATED or _NEAREST, the
//     TF's opacity already corrected to the (sub-)slab length from a table; CORRECTED_TF_NONE;
//   SLAB_SAMPLES m (post, preint, preclass, unlit): each slab in m sub-slabs composited in the
//     fragment; SLICE_DEPTH_ORDER (slice.vert.glsl): each slice at a depth of its own.
// The C++ mirror of every formula is render/optics.h.
//
// This part: the fragment's inputs and output, the textures (bound at the units of
// render/slicer/texture_units.h) and the uniforms that follow the pass's rays.
in vec3 world_mm;
layout(location = 0) out vec4 out_color;

layout(binding = UNIT_SCALAR) uniform sampler3D scalar_volume;    // s in [0, 1]
layout(binding = UNIT_GRADIENT) uniform sampler3D gradient_volume;  // (grad f / g_max, g)
#ifdef Y_AXIS
layout(binding = UNIT_Y_AXIS) uniform sampler3D y_axis_volume;      // a multivariate 2D TF's y in [0, 1]
#endif
#ifdef TF_2D
layout(binding = UNIT_TF_COLOR) uniform sampler2D tf_color;         // (c, alpha at l0) over (s, g)
layout(binding = UNIT_TF_EXTRA) uniform sampler2D tf_extra;         // (indirect, shading weight)
#else
layout(binding = UNIT_TF_COLOR) uniform sampler1D tf_color;
layout(binding = UNIT_TF_EXTRA) uniform sampler1D tf_extra;
#endif
layout(binding = UNIT_PREINT) uniform sampler2D preint_table;     // (C, alpha or depth: preint_entry_depth) over (s_front, s_back)
#ifdef FILTER_BSPLINE
layout(binding = UNIT_FILTER_COEFFICIENTS) uniform sampler3D filter_coefficients;  // B-spline coefficients of s
#endif
#ifdef ENVIRONMENT
layout(binding = UNIT_ENVIRONMENT) uniform sampler2D environment_map;  // latitude-longitude radiance (render/environment_map.h)
#endif
layout(binding = UNIT_PREINT_3D) uniform sampler3D preint_table_3d;    // 2D TF: the same over (s_front, s_back, g)
layout(binding = UNIT_LIGHT_BUFFER) uniform sampler2D light_buffer;       // (light colour | indirect light's optical depth, optical depth)
layout(binding = UNIT_LIGHT_MAP) uniform sampler2D light_map;          // the light's intensity across its view (white without one)
layout(binding = UNIT_PREINT_INDIRECT) uniform sampler2D preint_indirect;    // (indirect alpha RGB, alpha) over (s_front, s_back)
layout(binding = UNIT_PREINT_INDIRECT_3D) uniform sampler3D preint_indirect_3d;  // 2D TF: the same per gradient node
layout(binding = UNIT_CORRECTED_TF) uniform sampler1D corrected_tf;  // (c, alpha for the slab length) on a finer grid
layout(binding = UNIT_PREINT_INTEGRALS) uniform sampler2D preint_integrals;           // (T, K_rgb) over (s, g)
layout(binding = UNIT_PREINT_INTEGRALS_INDIRECT) uniform sampler2D preint_integrals_indirect;  // (T of the indirect RGB, 0) over (s, g)

// The frame's shared uniforms are the FrameUniforms block (render/slicer/frame_uniforms_fields.h),
// prepended with the texture units' UNIT_* numbers (render/slicer/texture_units.h). Per pass:
uniform vec3 eye_mm;         // the rays' origin under perspective (the light's, in the light pass)
uniform vec3 view_forward;   // unit, into the scene
uniform vec3 view_forward_inv;  // orthographic: 1 / view_forward (components near 0 taken as 1e-20)
uniform float view_step_length_mm;  // orthographic: step_length(view_forward)
uniform vec3 view_half_vector;  // orthographic, directional light: Blinn-Phong's h for every fragment
uniform int slice_index;           // the light pass's slice, seeds the blur's jitter
uniform bool copy_only;            // translucent light pass: copy the current buffer (ping-pong upkeep)
