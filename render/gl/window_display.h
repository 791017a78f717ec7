#pragma once
// What a window's user interface needs from GL to show tfwb's pictures, without including a GL
// header itself: 8-bit RGBA textures (histograms, TF overlays), the blend state for drawing a
// premultiplied image (a render target's texture) over what is there, and the window's pixels
// read back (screenshots).
#include <cstdint>
#include <memory>
#include <span>

#include "render/image/image.h"

namespace tfwb {

class GlContext;

// An RGBA8 2D texture, linear filtering, clamped at the edges. Pixels are non-associated RGBA,
// row 0 at the top (as the UI's texture coordinates (0, 0) expect).
class ImageTexture {
 public:
  // `context` must outlive the texture and be current whenever it is used.
  explicit ImageTexture(const GlContext& context);
  ~ImageTexture();
  ImageTexture(const ImageTexture&) = delete;
  ImageTexture& operator=(const ImageTexture&) = delete;

  // Replaces the contents (reallocating when the size changes). Throws std::invalid_argument
  // when rgba holds not width * height * 4 bytes or the size is not positive.
  void upload(int width, int height, std::span<const std::uint8_t> rgba);
  unsigned name() const;  // 0 before the first upload
  int width() const;
  int height() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Blending for premultiplied colour: C_dst = C_src + (1 - alpha_src) C_dst.
void blend_premultiplied(const GlContext& context);

// Clears framebuffer 0 (the window) of width x height pixels to an opaque colour.
void clear_window(const GlContext& context, int width, int height, const Rgbf& colour);

// The current framebuffer 0 (the window's back buffer) of width x height pixels, opaque,
// row 0 at the top. Call after drawing a frame and before swapping buffers.
RgbaImage read_window_pixels(const GlContext& context, int width, int height);

}  // namespace tfwb
