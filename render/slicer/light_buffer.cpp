#include "render/slicer/light_buffer.h"

#include <string>

#include "render/gl/gl_error.h"

namespace tfwb {

LightBuffer::LightBuffer(const GlApi& gl, int size) : gl_(&gl), size_(size) {
  texture_ = make_texture(gl, GL_TEXTURE_2D);
  gl.TextureStorage2D(texture_.id(), 1, GL_RGBA32F, size, size);
  gl.TextureParameteri(texture_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TextureParameteri(texture_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TextureParameteri(texture_.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TextureParameteri(texture_.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  framebuffer_ = make_framebuffer(gl);
  gl.NamedFramebufferTexture(framebuffer_.id(), GL_COLOR_ATTACHMENT0, texture_.id(), 0);
  gl.NamedFramebufferDrawBuffer(framebuffer_.id(), GL_COLOR_ATTACHMENT0);
  const GLenum status = gl.CheckNamedFramebufferStatus(framebuffer_.id(), GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw GlError("the RGBA32F light buffer is incomplete (status " + std::to_string(status) + ")");
  check_gl_error(gl, "creating a light buffer");
}

void LightBuffer::bind() const {
  gl_->BindFramebuffer(GL_FRAMEBUFFER, framebuffer_.id());
  gl_->Viewport(0, 0, size_, size_);
}

}  // namespace tfwb
