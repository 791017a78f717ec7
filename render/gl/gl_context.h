#pragma once
// An OpenGL 4.5 core context, behind one interface for every backend: OSMesa (offscreen, for
// batch images, tests and benchmarks), EGL (headless on a GPU server, or Mesa's surfaceless
// platform) and GLFW (a window, for the workbench). The renderer only
// needs `gl()` and `make_current()`; it always draws into its own framebuffer object.
#include <memory>
#include <optional>
#include <string>

struct GLFWwindow;

namespace tfwb {

struct GlApi;

struct GlContextInfo {
  std::string version;   // GL_VERSION
  std::string renderer;  // GL_RENDERER
  std::string glsl;      // GL_SHADING_LANGUAGE_VERSION
  int major = 0, minor = 0;
  bool core_profile = false;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread. Throws GlError on failure.
  virtual void make_current() = 0;
  // The GL functions, loaded once for this context.
  virtual const GlApi& gl() const = 0;
  virtual std::string backend_name() const = 0;

  GlContextInfo info() const;
};

// An offscreen OSMesa context (llvmpipe here). Throws GlError when no 4.5 core context can be
// made. The context is current on the calling thread when this returns.
std::unique_ptr<GlContext> create_osmesa_context();

// A headless EGL context: the device platform (EGL_EXT_platform_device, a GPU without a display
// server, preferring hardware devices) when the EGL library offers it, otherwise Mesa's
// surfaceless platform (EGL_MESA_platform_surfaceless). backend_name() says which: "EGL (device
// N)" or "EGL (surfaceless)". With hardware_only, only hardware devices of the device platform
// are tried (no software rasterizer). Throws GlError with every platform's reason when none
// gives a 4.5 core context. The context is current on the calling thread when this returns.
std::unique_ptr<GlContext> create_egl_context(bool hardware_only = false);

// The headless backends tfwb render and the benchmarks choose from. Auto: EGL on a hardware
// device where there is one (a GPU server), else OSMesa (llvmpipe either way without a GPU).
enum class HeadlessBackend { OSMesa, Egl, Auto };
std::optional<HeadlessBackend> parse_headless_backend(const std::string& name);  // osmesa | egl | auto
std::unique_ptr<GlContext> create_headless_context(HeadlessBackend backend);

// A context that shares objects (textures, buffers) with another, for a worker thread: current
// there after make_current(), which loads its functions the first time; release_current() before
// the thread ends.
class SharedGlContext : public GlContext {
 public:
  virtual void release_current() = 0;
};

// A GLFW window with its own 4.5 core context, for the interactive workbench.
class GlfwWindowContext : public GlContext {
 public:
  // A hidden context sharing this window's objects. Create and destroy it on this window's thread.
  virtual std::unique_ptr<SharedGlContext> create_shared_context() = 0;
  virtual GLFWwindow* window() const = 0;
  virtual bool should_close() const = 0;
  virtual void swap_buffers() = 0;
  virtual void poll_events() = 0;
  virtual void framebuffer_size(int& width, int& height) const = 0;
};

struct WindowOptions {
  int width = 1280;
  int height = 800;
  std::string title = "tfwb";
  bool visible = true;
  bool vsync = true;
};

// Throws GlError with GLFW's reason (for example no display) when no window can be opened.
std::unique_ptr<GlfwWindowContext> create_glfw_window(const WindowOptions& options);

}  // namespace tfwb
