// OSMesa backend: an offscreen OpenGL 4.5 core context. The renderer draws into framebuffer
// objects, so the context's own buffer is a single pixel.
#include "render/gl/gl_api.h"  // glcorearb.h first: gl.h's GL 1.1 section would hide its 1.x types
#ifndef GLAPIENTRY
#define GLAPIENTRY
#endif
#define __gl_h_  // osmesa.h needs only the GL types, which glcorearb.h already declared
#include <GL/osmesa.h>

#include <array>

#include "render/gl/gl_context.h"
#include "render/gl/gl_error.h"

namespace tfwb {

extern const bool kLsanSuppressionsLinked;  // render/gl/lsan_suppressions.cpp.in

namespace {

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext() {
    const int attributes[] = {OSMESA_FORMAT,        OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,    0,
                              OSMESA_STENCIL_BITS,  0,
                              OSMESA_ACCUM_BITS,    0,
                              OSMESA_PROFILE,       OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION, 4,
                              OSMESA_CONTEXT_MINOR_VERSION, 5,
                              0};
    context_ = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context_) throw GlError("OSMesa could not create an OpenGL 4.5 core profile context");
    make_current();
    load_gl_api(api_, [](const char* name) -> GlProc { return OSMesaGetProcAddress(name); });
    // Mesa reports errors of earlier calls lazily; start clean.
    while (api_.GetError() != GL_NO_ERROR) {
    }
  }
  ~OsmesaContext() override {
    // Release the context first: Mesa frees a framebuffer only once nothing is bound to it.
    if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context_);
  }

  void make_current() override {
    if (!OSMesaMakeCurrent(context_, pixel_.data(), GL_UNSIGNED_BYTE, 1, 1))
      throw GlError("OSMesaMakeCurrent failed");
  }
  const GlApi& gl() const override { return api_; }
  std::string backend_name() const override { return "OSMesa"; }

 private:
  OSMesaContext context_ = nullptr;
  std::array<unsigned char, 4> pixel_{};
  GlApi api_;
};

}  // namespace

std::unique_ptr<GlContext> create_osmesa_context() {
  // Referencing the flag links Mesa's leak suppressions into every binary that uses OSMesa.
  if (!kLsanSuppressionsLinked) throw GlError("sanitizer suppressions missing");
  return std::make_unique<OsmesaContext>();
}

}  // namespace tfwb
