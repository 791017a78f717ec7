// EGL backend: a headless OpenGL 4.5 core context without a display server. On a GPU server the
// device platform (EGL_EXT_device_enumeration + EGL_EXT_platform_device) reaches the GPU directly;
// on Mesa without a GPU the surfaceless platform (EGL_MESA_platform_surfaceless) gives llvmpipe.
// The renderer draws into framebuffer objects, so the context needs no surface at all
// (EGL_KHR_surfaceless_context); where that is missing, a 1x1 pbuffer is made current instead.
#include "render/gl/gl_api.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "render/gl/gl_context.h"
#include "render/gl/gl_error.h"
#include "render/gl/leak_check_support.h"

namespace tfwb {
namespace {

bool has_extension(const char* list, const std::string& name) {
  if (!list) return false;
  const std::string all = std::string(" ") + list + " ";
  return all.find(" " + name + " ") != std::string::npos;
}

std::string egl_error_name(EGLint e) {
  switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    default: return "EGL error " + std::to_string(e);
  }
}

// eglInitialize/eglTerminate act on the display, which EGL shares between everyone who asks for
// the same platform and device: count our contexts per display and terminate with the last one.
std::mutex display_mutex;
std::map<EGLDisplay, int> display_users;

bool acquire_display(EGLDisplay display) {
  std::lock_guard lock(display_mutex);
  int& users = display_users[display];
  if (users == 0) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
      display_users.erase(display);
      return false;
    }
    // eglTerminate unloads the DRI driver, whose static allocations would then be reported
    // by LeakSanitizer from an unknown module (render/gl/leak_check_support.h).
    keep_gl_drivers_loaded_for_leak_checks();
  }
  ++users;
  return true;
}

void release_display(EGLDisplay display) {
  std::lock_guard lock(display_mutex);
  auto it = display_users.find(display);
  if (it == display_users.end()) return;
  if (--it->second == 0) {
    eglTerminate(display);
    display_users.erase(it);
  }
}

// One display to try: how it is reached and what it is called.
struct Candidate {
  EGLDisplay display = EGL_NO_DISPLAY;
  std::string name;
};

std::vector<Candidate> candidate_displays(bool hardware_only, std::string& reasons) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  std::vector<Candidate> hardware, software;
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (has_extension(client, "EGL_EXT_device_enumeration") && has_extension(client, "EGL_EXT_platform_device") &&
      get_platform_display) {
    auto query_devices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto query_device_string =
        reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(eglGetProcAddress("eglQueryDeviceStringEXT"));
    EGLint count = 0;
    if (query_devices && query_devices(0, nullptr, &count) && count > 0) {
      std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
      query_devices(count, devices.data(), &count);
      for (EGLint i = 0; i < count; ++i) {
        const char* extensions = query_device_string ? query_device_string(devices[i], EGL_EXTENSIONS) : nullptr;
        const bool is_software = has_extension(extensions, "EGL_MESA_device_software");
        Candidate c{get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr),
                    "device " + std::to_string(i) + (is_software ? " (software)" : "")};
        if (c.display == EGL_NO_DISPLAY) continue;
        (is_software ? software : hardware).push_back(c);
      }
    } else {
      reasons += "; the device platform lists no devices";
    }
  } else {
    reasons += "; no device platform (EGL_EXT_platform_device)";
  }
  std::vector<Candidate> out = hardware;
  if (hardware_only) {
    if (out.empty()) reasons += "; no hardware EGL device";
    return out;
  }
  if (has_extension(client, "EGL_MESA_platform_surfaceless") && get_platform_display) {
    const EGLDisplay d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d != EGL_NO_DISPLAY) out.push_back({d, "surfaceless"});
  } else {
    reasons += "; no surfaceless platform (EGL_MESA_platform_surfaceless)";
  }
  out.insert(out.end(), software.begin(), software.end());
  return out;
}

class EglContext final : public GlContext {
 public:
  explicit EglContext(bool hardware_only) {
    std::string reasons;
    for (const Candidate& c : candidate_displays(hardware_only, reasons)) {
      std::string why;
      if (try_display(c, why)) return;
      reasons += "; " + c.name + ": " + why;
    }
    throw GlError("EGL could not create an OpenGL 4.5 core profile context" +
                  (reasons.empty() ? std::string(": no EGL platform") : reasons));
  }
  ~EglContext() override { destroy(); }

  void make_current() override {
    // Another backend in this process (OSMesa) may have switched Mesa's dispatch since EGL last
    // bound this context, and EGL skips re-binding a context it believes current: release first.
    if (eglGetCurrentContext() == context_) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (!eglMakeCurrent(display_, surface_, surface_, context_))
      throw GlError("eglMakeCurrent failed with " + egl_error_name(eglGetError()));
  }
  const GlApi& gl() const override { return api_; }
  std::string backend_name() const override { return "EGL (" + name_ + ")"; }

 private:
  bool try_display(const Candidate& c, std::string& why) {
    if (!acquire_display(c.display)) {
      why = "eglInitialize failed with " + egl_error_name(eglGetError());
      return false;
    }
    display_ = c.display;
    name_ = c.name;
    try {
      create_on_display();
      return true;
    } catch (const GlError& e) {
      why = e.what();
      destroy();
      return false;
    }
  }

  void create_on_display() {
    if (!eglBindAPI(EGL_OPENGL_API)) throw GlError("eglBindAPI(EGL_OPENGL_API) failed");
    const char* extensions = eglQueryString(display_, EGL_EXTENSIONS);
    const bool surfaceless = has_extension(extensions, "EGL_KHR_surfaceless_context");
    const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE,
                                        surfaceless ? 0 : EGL_PBUFFER_BIT, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint configs = 0;
    if (!eglChooseConfig(display_, config_attributes, &config, 1, &configs) || configs < 1)
      throw GlError("no EGL config renders OpenGL");
    const EGLint context_attributes[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                         EGL_NONE};
    context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attributes);
    if (context_ == EGL_NO_CONTEXT)
      throw GlError("eglCreateContext (OpenGL 4.5 core) failed with " + egl_error_name(eglGetError()));
    if (!surfaceless) {
      const EGLint pbuffer_attributes[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
      surface_ = eglCreatePbufferSurface(display_, config, pbuffer_attributes);
      if (surface_ == EGL_NO_SURFACE) throw GlError("eglCreatePbufferSurface failed with " + egl_error_name(eglGetError()));
    }
    make_current();
    load_gl_api(api_, [](const char* name) -> GlProc { return eglGetProcAddress(name); });
    while (api_.GetError() != GL_NO_ERROR) {
    }
  }

  void destroy() {
    if (display_ == EGL_NO_DISPLAY) return;
    if (eglGetCurrentContext() == context_) eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
    if (context_ != EGL_NO_CONTEXT) eglDestroyContext(display_, context_);
    release_display(display_);
    display_ = EGL_NO_DISPLAY;
    surface_ = EGL_NO_SURFACE;
    context_ = EGL_NO_CONTEXT;
  }

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLSurface surface_ = EGL_NO_SURFACE;
  EGLContext context_ = EGL_NO_CONTEXT;
  std::string name_;
  GlApi api_;
};

}  // namespace

std::unique_ptr<GlContext> create_egl_context(bool hardware_only) { return std::make_unique<EglContext>(hardware_only); }

}  // namespace tfwb
