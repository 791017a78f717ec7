// View-aligned slice polygons, given in world space (mm, box centred at the origin).
layout(location = 0) in vec3 position_mm;
uniform mat4 world_to_clip;
out vec3 world_mm;

void main() {
  world_mm = position_mm;
  gl_Position = world_to_clip * vec4(position_mm, 1.0);
}
