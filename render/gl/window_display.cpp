#include "render/gl/window_display.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "render/gl/gl_api.h"
#include "render/gl/gl_context.h"
#include "render/gl/gl_error.h"
#include "render/gl/gl_objects.h"

namespace tfwb {

struct ImageTexture::Impl {
  const GlApi* gl = nullptr;
  GlTexture texture;
  int width = 0, height = 0;
};

ImageTexture::ImageTexture(const GlContext& context) : impl_(std::make_unique<Impl>()) { impl_->gl = &context.gl(); }

ImageTexture::~ImageTexture() = default;

void ImageTexture::upload(int width, int height, std::span<const std::uint8_t> rgba) {
  if (width <= 0 || height <= 0 || rgba.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4)
    throw std::invalid_argument("ImageTexture::upload: " + std::to_string(rgba.size()) + " bytes for " +
                                std::to_string(width) + "x" + std::to_string(height) + " RGBA pixels");
  const GlApi& gl = *impl_->gl;
  if (!impl_->texture || impl_->width != width || impl_->height != height) {
    impl_->texture = make_texture(gl, GL_TEXTURE_2D);
    gl.TextureStorage2D(impl_->texture.id(), 1, GL_RGBA8, width, height);
    gl.TextureParameteri(impl_->texture.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    gl.TextureParameteri(impl_->texture.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    gl.TextureParameteri(impl_->texture.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    gl.TextureParameteri(impl_->texture.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    impl_->width = width;
    impl_->height = height;
  }
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);
  gl.TextureSubImage2D(impl_->texture.id(), 0, 0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  check_gl_error(gl, "uploading an image texture");
}

unsigned ImageTexture::name() const { return impl_->texture.id(); }
int ImageTexture::width() const { return impl_->width; }
int ImageTexture::height() const { return impl_->height; }

void blend_premultiplied(const GlContext& context) {
  const GlApi& gl = context.gl();
  gl.Enable(GL_BLEND);
  gl.BlendEquation(GL_FUNC_ADD);
  gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
}

void clear_window(const GlContext& context, int width, int height, const Rgbf& colour) {
  const GlApi& gl = context.gl();
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.Viewport(0, 0, width, height);
  gl.ClearColor(colour[0], colour[1], colour[2], 1.f);
  gl.Clear(GL_COLOR_BUFFER_BIT);
}

RgbaImage read_window_pixels(const GlContext& context, int width, int height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("read_window_pixels: the size must be positive");
  const GlApi& gl = context.gl();
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<std::uint8_t> bottom_up(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  gl.ReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, bottom_up.data());
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  check_gl_error(gl, "reading the window back");
  RgbaImage image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* p = bottom_up.data() + 4 * (static_cast<std::size_t>(height - 1 - y) * width + x);
      float* q = image.pixel(x, y);
      for (int c = 0; c < 3; ++c) q[c] = p[c] / 255.f;
      q[3] = 1.f;
    }
  return image;
}

}  // namespace tfwb
