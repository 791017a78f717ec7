// TF lookups: colour and opacity, the shading weight, the indirect channels.
vec4 tf_lookup(float s, float g) {
#ifdef TF_2D
  return texture(tf_color, vec2(node_coordinate(s, tf_size.x), node_coordinate(g, tf_size.y)));
#else
  return texture(tf_color, node_coordinate(s, tf_size.x));
#endif
}

#ifdef UNIFORM_SHADING_WEIGHT
// Every TF entry has this shading weight: no lookup, and (preint) no fetch of s for it.
float shading_weight(float s, float g) { return tf_shading_weight; }
#else
float shading_weight(float s, float g) {
#ifdef TF_2D
  return texture(tf_extra, vec2(node_coordinate(s, tf_size.x), node_coordinate(g, tf_size.y))).a;
#else
  return texture(tf_extra, node_coordinate(s, tf_size.x)).a;
#endif
}
#endif

vec4 tf_extra_lookup(float s, float g) {
#ifdef TF_2D
  return texture(tf_extra, vec2(node_coordinate(s, tf_size.x), node_coordinate(g, tf_size.y)));
#else
  return texture(tf_extra, node_coordinate(s, tf_size.x));
#endif
}
