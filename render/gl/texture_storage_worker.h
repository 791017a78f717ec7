#pragma once
// 3D texture storage made on a worker thread, in a context that shares objects with the drawing
// one: the driver's allocation of a large texture (llvmpipe clears its memory, about 4 ms per
// MiB here, 280 ms for a 256 x 256 x 128 gradient texture) then does not hold the drawing
// thread, which fills the texture slab by slab (render/slicer/upload_steps.h) once it is made.
#include <array>
#include <condition_variable>
#include <deque>
#include <future>
#include <memory>
#include <mutex>
#include <thread>

#include "render/gl/gl_api.h"
#include "render/gl/gl_context.h"

namespace tfwb {

class TextureStorageWorker {
 public:
  // `context` shares objects with the drawing context (GlfwWindowContext::create_shared_context);
  // it is current on the worker thread while the worker lives.
  explicit TextureStorageWorker(std::unique_ptr<SharedGlContext> context);
  ~TextureStorageWorker();  // makes what was asked for, then joins
  TextureStorageWorker(const TextureStorageWorker&) = delete;
  TextureStorageWorker& operator=(const TextureStorageWorker&) = delete;

  // A 3D texture of one level of `internal` format, finished on the worker (glFinish) before the
  // future is ready; get() throws GlError where the GL refused it. The name is then the drawing
  // context's to fill, use and delete (names are shared).
  std::future<GLuint> texture_3d(std::array<GLsizei, 3> dims, GLenum internal);

 private:
  void run();

  std::unique_ptr<SharedGlContext> context_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::packaged_task<GLuint()>> jobs_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace tfwb
