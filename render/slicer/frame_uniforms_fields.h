// The members of the FrameUniforms block (std140), the one list from which both the C++ struct
// (render/slicer/frame_uniforms.h) and the GLSL block declaration are made: X(glsl type, name).
// No include guard: included with X defined. Ordered so that C++'s packing is std140's (every
// vec3 starts a 16-byte row and a float fills it); frame_uniforms.h checks that at compile time.
X(mat4, light_world_to_clip)  // the light's view (orthographic or perspective)
X(vec4, lighting)             // Blinn-Phong: ambient, diffuse, specular, shininess
X(vec3, box_extent_mm)
X(float, slice_spacing_mm)
X(vec3, inv_box_extent_mm)    // 1 / box_extent_mm
X(float, min_slice_depth)     // depth of the slice with the smallest depth
X(vec3, slice_axis)           // unit; depth = dot(p, slice_axis). Unlit: -view_forward
X(float, max_slice_depth)     // ... and of the one with the largest
X(vec3, light_dir)            // unit, toward the light, world space
X(float, slice_count)         // slices in the stack
X(vec3, iso_color)
X(float, iso_value)
X(vec3, light_pos_mm)         // POINT_LIGHT: where the light is
X(float, scalar_scale)        // s = the scalar texture's value * scalar_scale (1 for a float texture)
X(vec3, light_color)
X(float, inv_tf_l0_mm)        // 1 / the TF's l0 (the length its opacities are for)
X(vec3, gradient_offset)      // SHADER_GRADIENTS: one voxel in texture coordinates per axis (1 / dims)
X(float, preint_size)
X(vec3, gradient_factor)      // SHADER_GRADIENTS: s difference -> grad f / g_max (scalar_scale width / (2 h g_max))
X(float, preint_gradient_bins)
X(vec3, clip_lo)               // CLIP: the crop box (the whole box without a crop)
X(float, clip_plane_offset)    // CLIP: keeps dot(clip_plane_normal, p) <= clip_plane_offset
X(vec3, clip_hi)
X(float, y_scale)               // Y_AXIS: y = the y texture's value * y_scale (as scalar_scale)
X(vec3, clip_plane_normal)     // CLIP: 0 without a plane
X(float, clip_pad1)
X(vec2, tf_size)              // entries along s (and g)
X(vec2, light_buffer_texel)   // 1 / light buffer size
X(float, preint_length_mm)
X(float, preint_node_spacing)  // PREINT_INTEGRALS: 1 / (preint_size - 1), the narrowest window
X(float, corrected_tf_size)    // entries of corrected_tf
X(float, tf_shading_weight)    // UNIFORM_SHADING_WEIGHT: every TF entry's shading weight
X(float, light_half_extent)    // the light view's half width: mm (orthographic) or tan (perspective)
X(float, blur_tan_half)        // tan(theta / 2) of the blur cone
X(float, phase_g)              // Henyey-Greenstein asymmetry
X(float, reflectivity)         // ENVIRONMENT: the reflection map's weight
X(vec4, extra_light_dir_0)     // EXTRA_LIGHTS: xyz unit, toward each extra light, world space
X(vec4, extra_light_dir_1)
X(vec4, extra_light_dir_2)
X(vec4, extra_light_color_0)   // EXTRA_LIGHTS: rgb each light's colour
X(vec4, extra_light_color_1)
X(vec4, extra_light_color_2)
X(mat4, world_from_box)        // ENVIRONMENT: directions of the box frame in the map's world space
