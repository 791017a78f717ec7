// The slice renderer's volume textures (render/slicer/volume_textures.h).
#include "render/slicer/volume_textures.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <stdexcept>
#include <string>

#include "classify/parallel.h"
#include "render/gl/gl_error.h"

namespace tfwb {
namespace {

// Texels of at most this many bytes are converted and sent per call: a staging copy is one slab
// of slices, never the whole volume.
constexpr std::size_t kSlabBytes = std::size_t{16} << 20;

// The name of a volume texture's format, for messages.
const char* format_name(GLenum internal) {
  switch (internal) {
    case GL_R16: return "R16";
    case GL_R32F: return "R32F";
    case GL_RGBA16_SNORM: return "RGBA16_SNORM";
    case GL_RGBA32F: return "RGBA32F";
    case GL_RGBA16F: return "RGBA16F";
    case GL_RGBA8: return "RGBA8";
    default: return "this format";
  }
}

// Asks the GL, with a proxy texture, whether a 3D texture of these dims and format can be made
// (llvmpipe refuses a 1024 x 1024 x 512 RGBA16_SNORM one, 4 GiB): a refusal before any texel is
// computed, with the texture's size, instead of GL_OUT_OF_MEMORY after it.
void check_texture_fits(const GlApi& gl, const Dims& dims, GLenum internal, std::size_t texel_bytes) {
  // A proxy that cannot be made raises no error: its level just reads back as width 0.
  gl.TexImage3D(GL_PROXY_TEXTURE_3D, 0, static_cast<GLint>(internal), static_cast<GLsizei>(dims[0]),
                static_cast<GLsizei>(dims[1]), static_cast<GLsizei>(dims[2]), 0, GL_RED, GL_FLOAT, nullptr);
  GLint width = 0;
  gl.GetTexLevelParameteriv(GL_PROXY_TEXTURE_3D, 0, GL_TEXTURE_WIDTH, &width);
  if (width != 0) return;
  const double gib = static_cast<double>(dims[0] * dims[1] * dims[2] * texel_bytes) / double(1u << 30);
  char size[32];
  std::snprintf(size, sizeof size, "%.2f GiB", gib);
  throw std::invalid_argument(std::string("a ") + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) + " x " +
                              std::to_string(dims[2]) + " " + format_name(internal) + " texture (" + size +
                              ") is more than this OpenGL can hold in one 3D texture");
}

// Sends `Texel`s slab by slab into a new 3D texture of `internal` format: send(t, z0, n) sends
// slices [z0, z0 + n), each n * dims[0] * dims[1] texels at most kSlabBytes.
template <class Texel, class Send>
GlTexture make_volume_texture(const GlApi& gl, const Dims& dims, GLenum internal, Send&& send) {
  GLint max_size = 0;
  gl.GetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_size);
  for (std::size_t d : dims)
    if (d > static_cast<std::size_t>(max_size))
      throw std::invalid_argument("a volume edge of " + std::to_string(d) + " voxels exceeds this GL's 3D texture limit of " +
                                  std::to_string(max_size));
  check_texture_fits(gl, dims, internal, sizeof(Texel));
  GlTexture t = make_texture(gl, GL_TEXTURE_3D);
  gl.TextureStorage3D(t.id(), 1, internal, static_cast<GLsizei>(dims[0]), static_cast<GLsizei>(dims[1]),
                      static_cast<GLsizei>(dims[2]));
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows are packed (16-bit rows of odd length are not 4-byte multiples)
  const std::size_t slices_per_slab = std::clamp<std::size_t>(kSlabBytes / (dims[0] * dims[1] * sizeof(Texel)), 1, dims[2]);
  for (std::size_t z0 = 0; z0 < dims[2]; z0 += slices_per_slab) send(t, z0, std::min(slices_per_slab, dims[2] - z0));
  set_linear_clamped(gl, t.id());
  check_gl_error(gl, "uploading a volume texture");
  return t;
}

void send_slab(const GlApi& gl, const GlTexture& t, const Dims& dims, std::size_t z0, std::size_t n, GLenum format,
               GLenum type, const void* data) {
  gl.TextureSubImage3D(t.id(), 0, 0, 0, static_cast<GLint>(z0), static_cast<GLsizei>(dims[0]),
                       static_cast<GLsizei>(dims[1]), static_cast<GLsizei>(n), format, type, data);
}

// Texels already in the texture's format, sent as they are.
template <class Texel>
GlTexture volume_texture_of(const GlApi& gl, const Dims& dims, GLenum internal, GLenum format, GLenum type,
                            const Texel* data) {
  const std::size_t slice = dims[0] * dims[1];
  return make_volume_texture<Texel>(gl, dims, internal, [&](const GlTexture& t, std::size_t z0, std::size_t n) {
    send_slab(gl, t, dims, z0, n, format, type, data + z0 * slice);
  });
}

// Texels converted slab by slab into one staging slab: convert(first, count, out) writes voxels
// [first, first + count) (x fastest), called from both threads.
template <class Texel, class Convert>
GlTexture converted_volume_texture(const GlApi& gl, const Dims& dims, GLenum internal, GLenum format, GLenum type,
                                   Convert&& convert) {
  const std::size_t slice = dims[0] * dims[1];
  std::vector<Texel> slab;
  return make_volume_texture<Texel>(gl, dims, internal, [&](const GlTexture& t, std::size_t z0, std::size_t n) {
    slab.resize(n * slice);
    parallel_for(0, n * slice, [&](std::size_t lo, std::size_t hi) { convert(z0 * slice + lo, hi - lo, slab.data() + lo); },
                 1 << 16);
    send_slab(gl, t, dims, z0, n, format, type, slab.data());
  });
}

// A field's texture: k in 16 bits where it holds k / levels (`scale` 65535 / levels, which the
// shader multiplies back), else float (`scale` 1).
GlTexture field_texture(const GlApi& gl, const ScalarField& volume, double& scale) {
  GlTexture scalar;
  if (volume.levels > 0 && volume.levels <= 65535) {
    // Exactly k / levels: k in 16 bits, which the shader scales back (scalar_scale).
    const float levels = static_cast<float>(volume.levels);
    scalar = converted_volume_texture<std::uint16_t>(
        gl, volume.dims, GL_R16, GL_RED, GL_UNSIGNED_SHORT, [&](std::size_t first, std::size_t count, std::uint16_t* k) {
          float s[1024];
          for (std::size_t done = 0; done < count; done += std::size(s)) {
            const std::size_t n = std::min(std::size(s), count - done);
            volume.read(first + done, n, s);
            for (std::size_t i = 0; i < n; ++i)
              k[done + i] = static_cast<std::uint16_t>(std::clamp(s[i] * levels + 0.5f, 0.f, levels));
          }
        });
    scale = 65535.0 / volume.levels;
  } else if (!volume.view_source) {
    scalar = volume_texture_of(gl, volume.dims, GL_R32F, GL_RED, GL_FLOAT, volume.s.data());
    scale = 1.0;
  } else {
    scalar = converted_volume_texture<float>(gl, volume.dims, GL_R32F, GL_RED, GL_FLOAT,
                                             [&](std::size_t first, std::size_t count, float* s) { volume.read(first, count, s); });
    scale = 1.0;
  }
  return scalar;
}

}  // namespace

void VolumeTextures::set_y_axis(const GlApi& gl, const ScalarField& y) {
  if (!has_volume) throw std::invalid_argument("set_y_axis before a volume");
  if (y.dims != dims) throw std::invalid_argument("the y axis' dims differ from the volume's");
  y_axis = field_texture(gl, y, y_scale);
}

void VolumeTextures::set_volume(const GlApi& gl, const ScalarField& volume) {
  scalar = field_texture(gl, volume, scalar_scale);
  if (volume.dims != dims) y_axis.reset();  // a y axis is for one grid
  dims = volume.dims;
  spacing_mm = volume.spacing_mm;
  has_volume = true;
}

void VolumeTextures::set_gradients(const GlApi& gl, const GradientVolume& gradients) {
  // 16-bit snorm as the texels hold them: a quarter of RGBA32F's memory, and what the CPU
  // reference reads.
  gradient = volume_texture_of(gl, gradients.dims, GL_RGBA16_SNORM, GL_RGBA, GL_SHORT, gradients.texels.data());
  shader_gradients.reset();
}

void VolumeTextures::set_shader_gradients(const ShaderGradients& gradients) {
  gradient = GlTexture{};
  shader_gradients = gradients;
}

void VolumeTextures::set_gradients(
    const GlApi& gl, const Volume& volume, double g_max,
    const std::function<void(std::size_t, std::size_t, std::span<const std::array<std::int16_t, 4>>)>& on_slab) {
  using Texel = std::array<std::int16_t, 4>;
  const Dims& d = volume.dims();
  std::vector<Texel> slab;
  gradient = make_volume_texture<Texel>(gl, d, GL_RGBA16_SNORM, [&](const GlTexture& t, std::size_t z0, std::size_t n) {
    slab.resize(n * d[0] * d[1]);
    GradientVolume::rows_of(volume, g_max, z0 * d[1], (z0 + n) * d[1], slab.data());
    if (on_slab) on_slab(z0, n, slab);
    send_slab(gl, t, d, z0, n, GL_RGBA, GL_SHORT, slab.data());
  });
  shader_gradients.reset();
}

void VolumeTextures::set_classified(const GlApi& gl, const std::vector<std::array<float, 4>>& rgba) {
  if (!has_volume || rgba.size() != dims[0] * dims[1] * dims[2])
    throw std::invalid_argument("set_classified_volume: set the volume first; the voxel counts must agree");
  classified = volume_texture_of(gl, dims, GL_RGBA32F, GL_RGBA, GL_FLOAT, rgba.data());
  classified_dims = dims;
}

}  // namespace tfwb
