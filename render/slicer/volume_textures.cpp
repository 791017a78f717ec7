// The slice renderer's volume textures (render/slicer/volume_textures.h).
#include "render/slicer/volume_textures.h"

#include <algorithm>
#include <chrono>
#include <future>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <stdexcept>
#include <string>

#include "classify/parallel.h"
#include "render/gl/gl_error.h"
#include "render/gl/texture_storage_worker.h"

namespace tfwb {
namespace {

// The name of a volume texture's format, for messages.
const char* format_name(GLenum internal) {
  switch (internal) {
    case GL_R16: return "R16";
    case GL_R32F: return "R32F";
    case GL_RGBA16_SNORM: return "RGBA16_SNORM";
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

// A texture being made on the storage worker: deleted when the steps are dropped before it is taken.
struct MadeTexture {
  std::future<GLuint> name;
  const GlApi* gl;
  GlTexture take() { return {gl, name.get()}; }
  ~MadeTexture() {
    if (!name.valid()) return;
    try {
      const GLuint id = name.get();  // waits for the worker
      gl->DeleteTextures(1, &id);
    } catch (const GlError&) {  // it was never made
    }
  }
};

// Makes a 3D texture of `internal` format for `Texel`s and fills it slab by slab, one slab per
// step: send(t, z0, n) sends slices [z0, z0 + n), n * dims[0] * dims[1] texels of at most
// `slab_bytes` (at least one slice). The texture is moved to `out` after the last slab. With a
// `storage` worker the texture is made there, the steps waiting for it without sending a slab.
template <class Texel, class Send>
UploadSteps texture_steps(const GlApi& gl, TextureStorageWorker* storage, Dims dims, GLenum internal,
                          std::size_t slab_bytes, Send send, GlTexture& out) {
  GLint max_size = 0;
  gl.GetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_size);
  for (std::size_t d : dims)
    if (d > static_cast<std::size_t>(max_size))
      throw std::invalid_argument("a volume edge of " + std::to_string(d) + " voxels exceeds this GL's 3D texture limit of " +
                                  std::to_string(max_size));
  check_texture_fits(gl, dims, internal, sizeof(Texel));
  const std::array<GLsizei, 3> size{static_cast<GLsizei>(dims[0]), static_cast<GLsizei>(dims[1]), static_cast<GLsizei>(dims[2])};
  GlTexture t;
  if (storage) {
    MadeTexture made{storage->texture_3d(size, internal), &gl};
    // Each step waits a millisecond for it, sleeping: a caller that steps until its budget is
    // spent must not spin on a core the worker needs.
    while (made.name.wait_for(std::chrono::milliseconds(1)) != std::future_status::ready) co_yield SlabSent{};
    t = made.take();
  } else {
    t = make_texture(gl, GL_TEXTURE_3D);
    gl.TextureStorage3D(t.id(), 1, internal, size[0], size[1], size[2]);
  }
  const std::size_t slices_per_slab = std::clamp<std::size_t>(slab_bytes / (dims[0] * dims[1] * sizeof(Texel)), 1, dims[2]);
  for (std::size_t z0 = 0; z0 < dims[2]; z0 += slices_per_slab) {
    if (z0 > 0) co_yield SlabSent{};
    gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows are packed (16-bit rows of odd length are not 4-byte multiples)
    send(t, z0, std::min(slices_per_slab, dims[2] - z0));
  }
  set_linear_clamped(gl, t.id());
  check_gl_error(gl, "uploading a volume texture");
  out = std::move(t);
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
  GlTexture out;
  texture_steps<Texel>(gl, nullptr, dims, internal, kUploadSlabBytes,
                       [&](const GlTexture& t, std::size_t z0, std::size_t n) {
                         send_slab(gl, t, dims, z0, n, format, type, data + z0 * slice);
                       },
                       out)
      .finish();
  return out;
}

// A field's texture, slab by slab: k in 16 bits where it holds k / levels (`scale` 65535 /
// levels, which the shader multiplies back), else float (`scale` 1); `out` and `scale` are set
// with the last slab. Each slab's samples go to `ranges` (the bricks' s ranges) on their way.
UploadSteps field_texture_steps(const GlApi& gl, TextureStorageWorker* storage, const ScalarField& field,
                                std::size_t slab_bytes, SlabRanges& ranges, double& scale, GlTexture& out) {
  const Dims dims = field.dims;
  const std::size_t slice = dims[0] * dims[1];
  std::vector<float> samples;  // one slab's (a view's, or a field's own converted to 16 bits)
  const auto slab_samples = [&](std::size_t z0, std::size_t n) -> const float* {
    if (!field.view_source && field.levels == 0) return field.s.data() + z0 * slice;  // sent as they are
    samples.resize(n * slice);
    parallel_for(0, n * slice, [&](std::size_t lo, std::size_t hi) { field.read(z0 * slice + lo, hi - lo, samples.data() + lo); },
                 1 << 16);
    return samples.data();
  };
  if (field.levels > 0 && field.levels <= 65535) {
    // Exactly k / levels: k in 16 bits, which the shader scales back (scalar_scale).
    const float levels = static_cast<float>(field.levels);
    std::vector<std::uint16_t> k;
    UploadSteps steps = texture_steps<std::uint16_t>(
        gl, storage, dims, GL_R16, slab_bytes,
        [&](const GlTexture& t, std::size_t z0, std::size_t n) {
          const float* s = slab_samples(z0, n);
          ranges.add(z0, n, std::span(s, n * slice));
          k.resize(n * slice);
          parallel_for(0, n * slice, [&](std::size_t lo, std::size_t hi) {
            for (std::size_t i = lo; i < hi; ++i) k[i] = static_cast<std::uint16_t>(std::clamp(s[i] * levels + 0.5f, 0.f, levels));
          }, 1 << 16);
          send_slab(gl, t, dims, z0, n, GL_RED, GL_UNSIGNED_SHORT, k.data());
        },
        out);
    while (!steps.resume()) co_yield SlabSent{};
    scale = 65535.0 / field.levels;
  } else {
    UploadSteps steps = texture_steps<float>(
        gl, storage, dims, GL_R32F, slab_bytes,
        [&](const GlTexture& t, std::size_t z0, std::size_t n) {
          const float* s = slab_samples(z0, n);
          ranges.add(z0, n, std::span(s, n * slice));
          send_slab(gl, t, dims, z0, n, GL_RED, GL_FLOAT, s);
        },
        out);
    while (!steps.resume()) co_yield SlabSent{};
    scale = 1.0;
  }
}

}  // namespace

UploadSteps VolumeTextures::y_axis_steps(const GlApi& gl, const ScalarField& y, std::size_t slab_bytes, SlabRanges& ranges) {
  if (!has_volume) throw std::invalid_argument("set_y_axis before a volume");
  if (y.dims != dims) throw std::invalid_argument("the y axis' dims differ from the volume's");
  // The texture and its scale are set with the last slab.
  UploadSteps steps = field_texture_steps(gl, storage, y, slab_bytes, ranges, y_scale, y_axis);
  while (!steps.resume()) co_yield SlabSent{};
}

UploadSteps VolumeTextures::volume_steps(const GlApi& gl, const ScalarField& volume, std::size_t slab_bytes,
                                         SlabRanges& ranges) {
  UploadSteps steps = field_texture_steps(gl, storage, volume, slab_bytes, ranges, scalar_scale, scalar);
  while (!steps.resume()) co_yield SlabSent{};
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

UploadSteps VolumeTextures::gradient_steps(const GlApi& gl, const Volume& volume, double g_max, std::size_t slab_bytes,
                                           SlabRanges& g_ranges) {
  using Texel = std::array<std::int16_t, 4>;
  const Dims d = volume.dims();
  std::vector<Texel> slab;
  std::vector<float> g;
  GlTexture texture;
  UploadSteps steps = texture_steps<Texel>(
      gl, storage, d, GL_RGBA16_SNORM, slab_bytes,
      [&](const GlTexture& t, std::size_t z0, std::size_t n) {
        slab.resize(n * d[0] * d[1]);
        GradientVolume::rows_of(volume, g_max, z0 * d[1], (z0 + n) * d[1], slab.data());
        g.resize(slab.size());  // g of each texel as the snorm texture decodes it
        for (std::size_t i = 0; i < slab.size(); ++i) g[i] = static_cast<float>(slab[i][3] * GradientVolume::kSnormStep);
        g_ranges.add(z0, n, g);
        send_slab(gl, t, d, z0, n, GL_RGBA, GL_SHORT, slab.data());
      },
      texture);
  while (!steps.resume()) co_yield SlabSent{};
  gradient = std::move(texture);
  shader_gradients.reset();
}

void VolumeTextures::set_bspline_coefficients(const GlApi& gl, const ScalarField& coefficients) {
  if (!has_volume) throw std::invalid_argument("the B-spline coefficients need the volume first");
  if (coefficients.dims != dims || coefficients.s.size() != coefficients.size())
    throw std::invalid_argument("the B-spline coefficients are not of the volume's dims");
  bspline_coefficients = volume_texture_of(gl, dims, GL_R32F, GL_RED, GL_FLOAT, coefficients.s.data());
  bspline_dims = dims;
}

}  // namespace tfwb
