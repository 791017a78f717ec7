// 3D texture storage made on a worker thread (render/gl/texture_storage_worker.h).
#include "render/gl/texture_storage_worker.h"

#include <string>

#include "render/gl/gl_error.h"

namespace tfwb {

TextureStorageWorker::TextureStorageWorker(std::unique_ptr<SharedGlContext> context) : context_(std::move(context)) {
  thread_ = std::thread([this] { run(); });
}

TextureStorageWorker::~TextureStorageWorker() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  thread_.join();
}

std::future<GLuint> TextureStorageWorker::texture_3d(std::array<GLsizei, 3> dims, GLenum internal) {
  std::packaged_task<GLuint()> job([this, dims, internal] {
    const GlApi& gl = context_->gl();
    GLuint id = 0;
    gl.CreateTextures(GL_TEXTURE_3D, 1, &id);
    gl.TextureStorage3D(id, 1, internal, dims[0], dims[1], dims[2]);
    gl.Finish();  // made before the drawing context touches it
    if (const GLenum error = gl.GetError(); error != GL_NO_ERROR) {
      gl.DeleteTextures(1, &id);
      throw GlError("making a " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
                    std::to_string(dims[2]) + " texture: GL error " + std::to_string(error));
    }
    return id;
  });
  std::future<GLuint> made = job.get_future();
  {
    std::lock_guard lock(mutex_);
    jobs_.push_back(std::move(job));
  }
  wake_.notify_one();
  return made;
}

void TextureStorageWorker::run() {
  context_->make_current();
  for (;;) {
    std::packaged_task<GLuint()> job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !jobs_.empty(); });
      if (jobs_.empty()) break;  // stopping, and nothing left to make
      job = std::move(jobs_.front());
      jobs_.pop_front();
    }
    job();
  }
  context_->release_current();
}

}  // namespace tfwb
