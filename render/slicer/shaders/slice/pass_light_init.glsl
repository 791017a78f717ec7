// The light buffer initialised from a light map (LIGHT_INIT).
// The light buffer's initial value: the light's colour times its map (translucent: as the
// indirect light's optical depth), optical depth 0.
void main() {
  vec3 light = light_color * texture(light_map, gl_FragCoord.xy * light_buffer_texel).rgb;
#ifdef TRANSLUCENT
  light = -log(max(light, vec3(1e-30)));
#endif
  out_color = vec4(light, 0.0);
}
