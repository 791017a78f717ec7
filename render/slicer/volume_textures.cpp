// The slice renderer's volume textures (render/slicer/volume_textures.h).
#include "render/slicer/volume_textures.h"

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "classify/parallel.h"
#include "render/gl/gl_error.h"

namespace tfwb {
namespace {

GlTexture make_volume_texture(const GlApi& gl, const Dims& dims, GLenum internal, GLenum format, GLenum type,
                             const void* data) {
  GLint max_size = 0;
  gl.GetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_size);
  for (std::size_t d : dims)
    if (d > static_cast<std::size_t>(max_size))
      throw std::invalid_argument("a volume edge of " + std::to_string(d) + " voxels exceeds this GL's 3D texture limit of " +
                                  std::to_string(max_size));
  GlTexture t = make_texture(gl, GL_TEXTURE_3D);
  const auto x = static_cast<GLsizei>(dims[0]), y = static_cast<GLsizei>(dims[1]), z = static_cast<GLsizei>(dims[2]);
  gl.TextureStorage3D(t.id(), 1, internal, x, y, z);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows are packed (16-bit rows of odd length are not 4-byte multiples)
  gl.TextureSubImage3D(t.id(), 0, 0, 0, 0, x, y, z, format, type, data);
  set_linear_clamped(gl, t.id());
  check_gl_error(gl, "uploading a volume texture");
  return t;
}

}  // namespace

void VolumeTextures::set_volume(const GlApi& gl, const ScalarField& volume) {
  if (volume.levels > 0 && volume.levels <= 65535) {
    // Exactly k / levels: k in 16 bits, which the shader scales back (scalar_scale).
    std::vector<std::uint16_t> k(volume.s.size());
    const float levels = static_cast<float>(volume.levels);
    parallel_for(0, k.size(), [&](std::size_t lo, std::size_t hi) {
      for (std::size_t i = lo; i < hi; ++i)
        k[i] = static_cast<std::uint16_t>(std::clamp(volume.s[i] * levels + 0.5f, 0.f, levels));
    }, 1 << 16);
    scalar = make_volume_texture(gl, volume.dims, GL_R16, GL_RED, GL_UNSIGNED_SHORT, k.data());
    scalar_scale = 65535.0 / volume.levels;
  } else {
    scalar = make_volume_texture(gl, volume.dims, GL_R32F, GL_RED, GL_FLOAT, volume.s.data());
    scalar_scale = 1.0;
  }
  dims = volume.dims;
  spacing_mm = volume.spacing_mm;
  has_volume = true;
}

void VolumeTextures::set_gradients(const GlApi& gl, const GradientVolume& gradients) {
  gradient = make_volume_texture(gl, gradients.dims, GL_RGBA32F, GL_RGBA, GL_FLOAT, gradients.texels.data()->data());
}

void VolumeTextures::set_classified(const GlApi& gl, const std::vector<std::array<float, 4>>& rgba) {
  if (!has_volume || rgba.size() != dims[0] * dims[1] * dims[2])
    throw std::invalid_argument("set_classified_volume: set the volume first; the voxel counts must agree");
  classified = make_volume_texture(gl, dims, GL_RGBA32F, GL_RGBA, GL_FLOAT, rgba.data()->data());
  classified_dims = dims;
}

}  // namespace tfwb
