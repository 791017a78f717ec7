#pragma once
// A float offscreen render target (an RGBA32F texture and a depth texture in a framebuffer
// object) and its readback
// into a linear premultiplied RgbaImage.
#include <memory>

#include "render/image/image.h"

namespace tfwb {

class GlContext;

class RenderTarget {
 public:
  // Throws GlError when the framebuffer cannot be made complete; std::invalid_argument for a
  // size that is not positive or exceeds GL_MAX_TEXTURE_SIZE.
  RenderTarget(const GlContext& context, int width, int height);
  ~RenderTarget();
  RenderTarget(RenderTarget&&) noexcept;
  RenderTarget& operator=(RenderTarget&&) noexcept;

  int width() const;
  int height() const;
  // Binds the framebuffer for drawing and sets the viewport to the whole target.
  void bind() const;
  // Binds a framebuffer of the depth texture alone (no colour), so that a pass can write depth
  // from the colour drawn so far, sampled as a texture (texture_name()).
  void bind_depth_only() const;
  // Clears the colour to the given premultiplied RGBA and the depth to 1.
  void clear(const Rgbaf& rgba) const;
  // Waits for drawing to finish and reads the target back, row 0 at the top.
  RgbaImage read() const;
  // Copies `source`'s colour (a target of the same size, on the same context) into this one.
  void copy_color_from(const RenderTarget& source) const;
  // The colour texture's GL name, for a view that wants to show it.
  unsigned texture_name() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tfwb
