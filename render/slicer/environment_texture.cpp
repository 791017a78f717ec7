#include "render/slicer/environment_texture.h"

#include <stdexcept>

#include "render/gl/gl_error.h"

namespace tfwb {

void EnvironmentTexture::update(const GlApi& gl, const std::shared_ptr<const EnvironmentMap>& map) {
  if (map == map_) return;
  texture_ = GlTexture();
  map_ = nullptr;
  if (!map) return;
  if (map->width <= 0 || map->height <= 0) throw std::invalid_argument("the environment map is empty");
  GlTexture t = make_texture(gl, GL_TEXTURE_2D);
  gl.TextureStorage2D(t.id(), 1, GL_RGB32F, map->width, map->height);
  // Row 0 (+z) at t = 0: v = acos(z) / pi reads it as stored.
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.TextureSubImage2D(t.id(), 0, 0, 0, map->width, map->height, GL_RGB, GL_FLOAT, map->rgb.data());
  gl.TextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_REPEAT);
  gl.TextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  check_gl_error(gl, "uploading the environment map");
  texture_ = std::move(t);
  map_ = map;
}

}  // namespace tfwb
