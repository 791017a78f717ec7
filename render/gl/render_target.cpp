#include "render/gl/render_target.h"

#include <stdexcept>
#include <string>

#include "render/gl/gl_api.h"
#include "render/gl/gl_context.h"
#include "render/gl/gl_error.h"
#include "render/gl/gl_objects.h"

namespace tfwb {

struct RenderTarget::Impl {
  const GlApi* gl = nullptr;
  int width = 0, height = 0;
  GlTexture color;
  GlTexture depth;  // one depth value per slice orders empty-space skipping's overlapping polygons
  GlFramebuffer framebuffer;
  GlFramebuffer depth_only;  // the depth texture alone: a pass may then sample the colour
};

namespace {

// The largest width and height this OpenGL lets a render target have: the least of its texture,
// renderbuffer, framebuffer and viewport limits, with the limit that binds named for the message.
struct SizeLimit {
  int width = 0, height = 0;
  std::string text;
};
SizeLimit size_limit(const GlApi& gl) {
  GLint texture = 0, renderbuffer = 0, framebuffer_w = 0, framebuffer_h = 0, viewport[2] = {0, 0};
  gl.GetIntegerv(GL_MAX_TEXTURE_SIZE, &texture);
  gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &renderbuffer);
  gl.GetIntegerv(GL_MAX_FRAMEBUFFER_WIDTH, &framebuffer_w);
  gl.GetIntegerv(GL_MAX_FRAMEBUFFER_HEIGHT, &framebuffer_h);
  gl.GetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  gl.GetError();  // a limit this implementation does not report stays 0 and is ignored below
  SizeLimit limit{texture, texture, ""};
  const auto bound = [](int& value, int by) {
    if (by > 0 && by < value) value = by;
  };
  bound(limit.width, renderbuffer), bound(limit.height, renderbuffer);
  bound(limit.width, framebuffer_w), bound(limit.height, framebuffer_h);
  bound(limit.width, viewport[0]), bound(limit.height, viewport[1]);
  limit.text = "GL_MAX_TEXTURE_SIZE " + std::to_string(texture) + ", GL_MAX_RENDERBUFFER_SIZE " +
               std::to_string(renderbuffer) + ", GL_MAX_FRAMEBUFFER_WIDTH/HEIGHT " + std::to_string(framebuffer_w) + "x" +
               std::to_string(framebuffer_h) + ", GL_MAX_VIEWPORT_DIMS " + std::to_string(viewport[0]) + "x" +
               std::to_string(viewport[1]);
  return limit;
}

std::string size_text(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

}  // namespace

RenderTarget::RenderTarget(const GlContext& context, int width, int height) : impl_(std::make_unique<Impl>()) {
  const GlApi& gl = context.gl();
  const SizeLimit limit = size_limit(gl);
  if (width <= 0 || height <= 0 || width > limit.width || height > limit.height)
    throw std::invalid_argument("image size " + size_text(width, height) + " is outside what this OpenGL renders, 1x1 to " +
                                size_text(limit.width, limit.height) + " (" + limit.text + ")");
  impl_->gl = &gl;
  impl_->width = width;
  impl_->height = height;
  impl_->color = make_texture(gl, GL_TEXTURE_2D);
  gl.TextureStorage2D(impl_->color.id(), 1, GL_RGBA32F, width, height);
  impl_->depth = make_texture(gl, GL_TEXTURE_2D);
  gl.TextureStorage2D(impl_->depth.id(), 1, GL_DEPTH_COMPONENT24, width, height);
  if (gl.GetError() == GL_OUT_OF_MEMORY) {
    const double mib = static_cast<double>(width) * height * (16 + 4) / (1 << 20);
    throw std::invalid_argument("image size " + size_text(width, height) + ": OpenGL has no memory for its " +
                                std::to_string(static_cast<long long>(mib)) +
                                " MiB float colour and depth buffers (GL_OUT_OF_MEMORY); give a smaller image size");
  }
  gl.TextureParameteri(impl_->color.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl.TextureParameteri(impl_->color.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  impl_->framebuffer = make_framebuffer(gl);
  gl.NamedFramebufferTexture(impl_->framebuffer.id(), GL_COLOR_ATTACHMENT0, impl_->color.id(), 0);
  gl.NamedFramebufferTexture(impl_->framebuffer.id(), GL_DEPTH_ATTACHMENT, impl_->depth.id(), 0);
  gl.NamedFramebufferDrawBuffer(impl_->framebuffer.id(), GL_COLOR_ATTACHMENT0);
  gl.NamedFramebufferReadBuffer(impl_->framebuffer.id(), GL_COLOR_ATTACHMENT0);
  const GLenum status = gl.CheckNamedFramebufferStatus(impl_->framebuffer.id(), GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw GlError("the RGBA32F + depth framebuffer of " + size_text(width, height) + " is incomplete (status " +
                  std::to_string(status) + "); this OpenGL allows at most " + size_text(limit.width, limit.height) +
                  " (" + limit.text + ")");
  impl_->depth_only = make_framebuffer(gl);
  gl.NamedFramebufferTexture(impl_->depth_only.id(), GL_DEPTH_ATTACHMENT, impl_->depth.id(), 0);
  gl.NamedFramebufferDrawBuffer(impl_->depth_only.id(), GL_NONE);
  gl.NamedFramebufferReadBuffer(impl_->depth_only.id(), GL_NONE);
  if (gl.CheckNamedFramebufferStatus(impl_->depth_only.id(), GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw GlError("the depth-only framebuffer is incomplete");
  check_gl_error(gl, "creating the render target");
}

RenderTarget::~RenderTarget() = default;
RenderTarget::RenderTarget(RenderTarget&&) noexcept = default;
RenderTarget& RenderTarget::operator=(RenderTarget&&) noexcept = default;

int RenderTarget::width() const { return impl_->width; }
int RenderTarget::height() const { return impl_->height; }
unsigned RenderTarget::texture_name() const { return impl_->color.id(); }

void RenderTarget::copy_color_from(const RenderTarget& source) const {
  if (source.width() != width() || source.height() != height())
    throw std::invalid_argument("RenderTarget::copy_color_from: the targets differ in size");
  impl_->gl->CopyImageSubData(source.texture_name(), GL_TEXTURE_2D, 0, 0, 0, 0, texture_name(), GL_TEXTURE_2D, 0, 0, 0, 0,
                              width(), height(), 1);
}

void RenderTarget::bind() const {
  impl_->gl->BindFramebuffer(GL_FRAMEBUFFER, impl_->framebuffer.id());
  impl_->gl->Viewport(0, 0, impl_->width, impl_->height);
}

void RenderTarget::bind_depth_only() const {
  impl_->gl->BindFramebuffer(GL_FRAMEBUFFER, impl_->depth_only.id());
  impl_->gl->Viewport(0, 0, impl_->width, impl_->height);
}

void RenderTarget::clear(const Rgbaf& rgba) const {
  const GlApi& gl = *impl_->gl;
  bind();
  gl.ClearColor(rgba[0], rgba[1], rgba[2], rgba[3]);
  gl.DepthMask(GL_TRUE);
  gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);  // depth clears to 1, the far end
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
}

RgbaImage RenderTarget::read() const {
  const GlApi& gl = *impl_->gl;
  bind();
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  RgbaImage bottom_up(impl_->width, impl_->height);
  gl.ReadPixels(0, 0, impl_->width, impl_->height, GL_RGBA, GL_FLOAT, bottom_up.pixels.data());
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl_error(gl, "reading the render target back");
  // GL's row 0 is the bottom one; images keep row 0 at the top.
  RgbaImage image(impl_->width, impl_->height);
  const std::size_t row = static_cast<std::size_t>(impl_->width) * 4;
  for (int y = 0; y < impl_->height; ++y)
    std::copy_n(bottom_up.pixels.data() + row * (impl_->height - 1 - y), row, image.pixels.data() + row * y);
  return image;
}

}  // namespace tfwb
