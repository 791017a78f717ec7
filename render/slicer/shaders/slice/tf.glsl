// TF lookups: colour and opacity, the shading weight, the indirect channels.
// Where (s, g) lies in the TF tables (their nodes at the texel centres).
#ifdef TF_2D
vec2 tf_coordinate(float s, float g) { return vec2(node_coordinate(s, tf_size.x), node_coordinate(g, tf_size.y)); }
#else
float tf_coordinate(float s, float g) { return node_coordinate(s, tf_size.x); }
#endif

vec4 tf_lookup(float s, float g) { return texture(tf_color, tf_coordinate(s, g)); }
vec4 tf_extra_lookup(float s, float g) { return texture(tf_extra, tf_coordinate(s, g)); }

#ifdef UNIFORM_SHADING_WEIGHT
// Every TF entry has this shading weight: no lookup, and (preint) no fetch of s for it.
float shading_weight(float s, float g) { return tf_shading_weight; }
#else
float shading_weight(float s, float g) { return tf_extra_lookup(s, g).a; }
#endif
