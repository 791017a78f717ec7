// Early ray termination's mask (render/slicer/compositor_front_to_back.cpp): drawn into the depth buffer alone
// between chunks of front-to-back slices, it sets the depth of every pixel whose opacity reached
// saturated_opacity to the far end, so that no later slice's fragment passes GL_GREATER there.
layout(binding = UNIT_COMPOSITED) uniform sampler2D composited;  // the target's premultiplied RGBA so far
uniform float saturated_opacity;

void main() {
  if (texelFetch(composited, ivec2(gl_FragCoord.xy), 0).a < saturated_opacity) discard;
  gl_FragDepth = 1.0;
}
