#include "render/gl_context.h"

#include "render/gl_api.h"

namespace tfwb {

GlContextInfo GlContext::info() const {
  const GlApi& api = gl();
  auto text = [&](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(api.GetString(name));
    return std::string(s ? s : "");
  };
  GlContextInfo info;
  info.version = text(GL_VERSION);
  info.renderer = text(GL_RENDERER);
  info.glsl = text(GL_SHADING_LANGUAGE_VERSION);
  GLint value = 0;
  api.GetIntegerv(GL_MAJOR_VERSION, &value);
  info.major = value;
  api.GetIntegerv(GL_MINOR_VERSION, &value);
  info.minor = value;
  value = 0;
  api.GetIntegerv(GL_CONTEXT_PROFILE_MASK, &value);
  info.core_profile = (value & GL_CONTEXT_CORE_PROFILE_BIT) != 0;
  return info;
}

}  // namespace tfwb
