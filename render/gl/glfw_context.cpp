// GLFW backend: a window with an OpenGL 4.5 core context. glfwInit is reference counted so
// several windows (or a window opened twice in tests) share one initialisation.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <mutex>

#include "render/gl/gl_api.h"
#include "render/gl/gl_context.h"
#include "render/gl/gl_error.h"

namespace tfwb {
namespace {

std::mutex glfw_mutex;
int glfw_users = 0;
std::string glfw_last_error;

void record_glfw_error(int code, const char* description) {
  glfw_last_error = std::string(description ? description : "unknown error") + " (GLFW error " +
                    std::to_string(code) + ")";
}

void acquire_glfw() {
  std::lock_guard lock(glfw_mutex);
  if (glfw_users == 0) {
    glfwSetErrorCallback(record_glfw_error);
    glfw_last_error.clear();
    if (!glfwInit()) throw GlError("cannot open a window: " + (glfw_last_error.empty() ? std::string("glfwInit failed") : glfw_last_error));
  }
  ++glfw_users;
}

void release_glfw() {
  std::lock_guard lock(glfw_mutex);
  if (--glfw_users == 0) glfwTerminate();
}

// A window with a 4.5 core context (hidden where `visible` is false), sharing `share`'s objects
// when given; GLFW must be acquired. Throws GlError, releasing GLFW, when it cannot be made.
GLFWwindow* open_window(int width, int height, const char* title, bool visible, GLFWwindow* share) {
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  {
    std::lock_guard lock(glfw_mutex);
    glfw_last_error.clear();
  }
  GLFWwindow* window = glfwCreateWindow(width, height, title, nullptr, share);
  if (!window) {
    const std::string reason = glfw_last_error.empty() ? "glfwCreateWindow failed" : glfw_last_error;
    release_glfw();
    throw GlError("cannot open an OpenGL 4.5 core " + std::string(share ? "shared context" : "window") + ": " + reason);
  }
  return window;
}

GlProc glfw_proc(const char* name) { return glfwGetProcAddress(name); }

// A hidden window's context that shares another window's objects.
class SharedGlfwContext final : public SharedGlContext {
 public:
  explicit SharedGlfwContext(GLFWwindow* share) {
    acquire_glfw();
    window_ = open_window(1, 1, "tfwb worker", false, share);
  }
  ~SharedGlfwContext() override {
    glfwDestroyWindow(window_);
    release_glfw();
  }
  void make_current() override {
    glfwMakeContextCurrent(window_);
    if (!loaded_) {
      load_gl_api(api_, glfw_proc);
      loaded_ = true;
    }
  }
  void release_current() override { glfwMakeContextCurrent(nullptr); }
  const GlApi& gl() const override { return api_; }
  std::string backend_name() const override { return "GLFW (shared)"; }

 private:
  GLFWwindow* window_ = nullptr;
  GlApi api_;
  bool loaded_ = false;
};

class GlfwContext final : public GlfwWindowContext {
 public:
  explicit GlfwContext(const WindowOptions& options) {
    acquire_glfw();
    window_ = open_window(options.width, options.height, options.title.c_str(), options.visible, nullptr);
    make_current();
    glfwSwapInterval(options.vsync ? 1 : 0);
    try {
      load_gl_api(api_, glfw_proc);
    } catch (...) {
      glfwDestroyWindow(window_);
      release_glfw();
      throw;
    }
  }
  ~GlfwContext() override {
    glfwDestroyWindow(window_);
    release_glfw();
  }

  void make_current() override { glfwMakeContextCurrent(window_); }
  const GlApi& gl() const override { return api_; }
  std::string backend_name() const override { return "GLFW"; }
  std::unique_ptr<SharedGlContext> create_shared_context() override {
    return std::make_unique<SharedGlfwContext>(window_);
  }
  GLFWwindow* window() const override { return window_; }
  bool should_close() const override { return glfwWindowShouldClose(window_); }
  void swap_buffers() override { glfwSwapBuffers(window_); }
  void poll_events() override { glfwPollEvents(); }
  void framebuffer_size(int& width, int& height) const override { glfwGetFramebufferSize(window_, &width, &height); }

 private:
  GLFWwindow* window_ = nullptr;
  GlApi api_;
};

}  // namespace

std::unique_ptr<GlfwWindowContext> create_glfw_window(const WindowOptions& options) {
  return std::make_unique<GlfwContext>(options);
}

}  // namespace tfwb
