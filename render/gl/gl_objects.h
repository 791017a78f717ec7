#pragma once
// Move-only owners of GL object names (textures, framebuffers, buffers, vertex arrays,
// programs), deleted through the context's function table. Internal to render/.
#include <utility>

#include "render/gl/gl_api.h"

namespace tfwb {

template <class Deleter>
class GlName {
 public:
  GlName() = default;
  GlName(const GlApi* gl, GLuint id) : gl_(gl), id_(id) {}
  ~GlName() { reset(); }
  GlName(GlName&& o) noexcept : gl_(o.gl_), id_(std::exchange(o.id_, 0)) {}
  GlName& operator=(GlName&& o) noexcept {
    if (this != &o) {
      reset();
      gl_ = o.gl_;
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  GlName(const GlName&) = delete;
  GlName& operator=(const GlName&) = delete;

  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }
  void reset() {
    if (id_) Deleter{}(*gl_, id_);
    id_ = 0;
  }

 private:
  const GlApi* gl_ = nullptr;
  GLuint id_ = 0;
};

struct GlTextureDeleter {
  void operator()(const GlApi& gl, GLuint id) const { gl.DeleteTextures(1, &id); }
};
struct GlFramebufferDeleter {
  void operator()(const GlApi& gl, GLuint id) const { gl.DeleteFramebuffers(1, &id); }
};
struct GlBufferDeleter {
  void operator()(const GlApi& gl, GLuint id) const { gl.DeleteBuffers(1, &id); }
};
struct GlVertexArrayDeleter {
  void operator()(const GlApi& gl, GLuint id) const { gl.DeleteVertexArrays(1, &id); }
};
struct GlProgramDeleter {
  void operator()(const GlApi& gl, GLuint id) const { gl.DeleteProgram(id); }
};

using GlTexture = GlName<GlTextureDeleter>;
using GlFramebuffer = GlName<GlFramebufferDeleter>;
using GlBuffer = GlName<GlBufferDeleter>;
using GlVertexArray = GlName<GlVertexArrayDeleter>;
using GlProgram = GlName<GlProgramDeleter>;

inline GlTexture make_texture(const GlApi& gl, GLenum target) {
  GLuint id = 0;
  gl.CreateTextures(target, 1, &id);
  return {&gl, id};
}
inline GlFramebuffer make_framebuffer(const GlApi& gl) {
  GLuint id = 0;
  gl.CreateFramebuffers(1, &id);
  return {&gl, id};
}
inline GlBuffer make_buffer(const GlApi& gl) {
  GLuint id = 0;
  gl.CreateBuffers(1, &id);
  return {&gl, id};
}
inline GlVertexArray make_vertex_array(const GlApi& gl) {
  GLuint id = 0;
  gl.CreateVertexArrays(1, &id);
  return {&gl, id};
}

// Linear filtering, clamped to the edge texels: how every volume and table texture is sampled
// (texel centres are the samples, DESIGN.md's clamp at the outermost voxel centres).
inline void set_linear_clamped(const GlApi& gl, GLuint texture) {
  gl.TextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.TextureParameteri(texture, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
}

}  // namespace tfwb
