// The slice renderer's lighting resources (render/slicer/light_resources.h).
#include "render/slicer/light_resources.h"

#include <algorithm>
#include <stdexcept>

#include "render/gl/gl_error.h"

namespace tfwb {
namespace {

// The light map as a texture: rows flipped so that the image's row 0 is the top (largest v) of
// the light's view, premultiplied RGB, linear and clamped like the light buffer.
GlTexture make_light_map_texture(const GlApi& gl, const RgbaImage& image) {
  if (image.width <= 0 || image.height <= 0) throw std::invalid_argument("the light map is empty");
  GlTexture t = make_texture(gl, GL_TEXTURE_2D);
  gl.TextureStorage2D(t.id(), 1, GL_RGBA32F, image.width, image.height);
  RgbaImage bottom_up(image.width, image.height);
  const std::size_t row = static_cast<std::size_t>(image.width) * 4;
  for (int y = 0; y < image.height; ++y)
    std::copy_n(image.pixels.data() + row * (image.height - 1 - y), row, bottom_up.pixels.data() + row * y);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.TextureSubImage2D(t.id(), 0, 0, 0, image.width, image.height, GL_RGBA, GL_FLOAT, bottom_up.pixels.data());
  gl.TextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  check_gl_error(gl, "uploading the light map");
  return t;
}

}  // namespace

void LightResources::ensure_buffers(const GlApi& gl, std::size_t count, int size) {
  if (buffers.size() == count && (count == 0 || buffers.front().size() == size)) return;
  buffers.clear();
  for (std::size_t i = 0; i < count; ++i) buffers.emplace_back(gl, size);
}

GLuint LightResources::light_map_for(const GlApi& gl, const GlobalLightSettings& settings) {
  if (settings.light_map && light_map_image_ != settings.light_map) {
    light_map_ = make_light_map_texture(gl, *settings.light_map);
    light_map_image_ = settings.light_map;
  }
  if (!white_map_) white_map_ = make_light_map_texture(gl, [] {
    RgbaImage white(1, 1);
    std::fill(white.pixels.begin(), white.pixels.end(), 1.f);
    return white;
  }());
  return settings.light_map ? light_map_.id() : white_map_.id();
}

RgbaImage LightResources::read_last(const GlApi& gl) const {
  if (buffers.empty()) throw std::logic_error("SliceRenderer::read_light_buffer: the last frame was unlit");
  const LightBuffer& b = buffers[last_buffer];
  b.bind();
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  RgbaImage bottom_up(b.size(), b.size());
  gl.ReadPixels(0, 0, b.size(), b.size(), GL_RGBA, GL_FLOAT, bottom_up.pixels.data());
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl_error(gl, "reading the light buffer back");
  RgbaImage image(b.size(), b.size());
  const std::size_t row = static_cast<std::size_t>(b.size()) * 4;
  for (int y = 0; y < b.size(); ++y)
    std::copy_n(bottom_up.pixels.data() + row * (b.size() - 1 - y), row, image.pixels.data() + row * y);
  return image;
}

}  // namespace tfwb
