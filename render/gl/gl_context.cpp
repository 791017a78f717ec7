#include "render/gl/gl_context.h"

#include "render/gl/gl_api.h"
#include "render/gl/gl_error.h"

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

std::optional<HeadlessBackend> parse_headless_backend(const std::string& name) {
  if (name == "osmesa") return HeadlessBackend::OSMesa;
  if (name == "egl") return HeadlessBackend::Egl;
  if (name == "auto") return HeadlessBackend::Auto;
  return std::nullopt;
}

std::unique_ptr<GlContext> create_headless_context(HeadlessBackend backend) {
  switch (backend) {
    case HeadlessBackend::OSMesa: return create_osmesa_context();
    case HeadlessBackend::Egl: return create_egl_context();
    case HeadlessBackend::Auto:
      try {
        return create_egl_context(true);
      } catch (const GlError&) {
        return create_osmesa_context();
      }
  }
  return create_osmesa_context();
}

}  // namespace tfwb
