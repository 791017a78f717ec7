#include "render/gl/gl_api.h"

#include <string>

#include "render/gl/gl_error.h"

namespace tfwb {

void load_gl_api(GlApi& api, const std::function<GlProc(const char* name)>& lookup) {
#define TFWB_GL_LOAD(name, stem)                                                        \
  api.name = reinterpret_cast<PFNGL##stem##PROC>(lookup("gl" #name));                   \
  if (!api.name) throw GlError("the OpenGL implementation lacks gl" #name " (OpenGL 4.5 core needed)");
  TFWB_GL_FUNCTIONS(TFWB_GL_LOAD)
#undef TFWB_GL_LOAD
}

void check_gl_error(const GlApi& gl, const char* what) {
  const GLenum e = gl.GetError();
  if (e == GL_NO_ERROR) return;
  while (gl.GetError() != GL_NO_ERROR) {
  }
  const char* name = e == GL_INVALID_ENUM                        ? "GL_INVALID_ENUM"
                     : e == GL_INVALID_VALUE                     ? "GL_INVALID_VALUE"
                     : e == GL_INVALID_OPERATION                 ? "GL_INVALID_OPERATION"
                     : e == GL_OUT_OF_MEMORY                     ? "GL_OUT_OF_MEMORY"
                     : e == GL_INVALID_FRAMEBUFFER_OPERATION     ? "GL_INVALID_FRAMEBUFFER_OPERATION"
                                                                 : "an unknown GL error";
  throw GlError(std::string(what) + " failed with " + name);
}

}  // namespace tfwb
