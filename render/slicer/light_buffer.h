#pragma once
// An offscreen float buffer in the light's view for half-angle lighting: an RGBA32F texture,
// linearly filtered and clamped at its edges (the eye pass reads it between texels), attached to
// a framebuffer. Internal to render/.
#include "render/gl/gl_api.h"
#include "render/gl/gl_objects.h"

namespace tfwb {

class LightBuffer {
 public:
  // Throws GlError when the framebuffer cannot be made complete.
  LightBuffer(const GlApi& gl, int size);

  int size() const { return size_; }
  GLuint texture() const { return texture_.id(); }
  // Binds the framebuffer for drawing and sets the viewport to the whole buffer.
  void bind() const;

 private:
  const GlApi* gl_ = nullptr;
  int size_ = 0;
  GlTexture texture_;
  GlFramebuffer framebuffer_;
};

}  // namespace tfwb
