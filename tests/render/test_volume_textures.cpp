// The volume textures are sent slab by slab (a staging copy of one slab at most, never the
// whole volume): read back from GL, a volume of several slabs (the last one partial) holds every
// voxel as the CPU fields do, for the 16-bit and float scalar textures, the gradients and the
// pre-classified voxels. Sent in steps, a texture takes effect with its last slab, and the
// bricks' ranges gathered on the way are those of one pass over the whole.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "render/gl/gl_api.h"
#include "render/slicer/volume_textures.h"
#include "support/gl_test_fixture.h"

namespace tfwb {
namespace {

// 96 x 80 x 700 float voxels are 20.5 MiB, over the 16 MiB slab: two slabs, the second partial.
constexpr Dims kDims{96, 80, 700};
constexpr std::size_t kVoxels = kDims[0] * kDims[1] * kDims[2];

ScalarField field_on_levels(int levels) {
  ScalarField f;
  f.dims = kDims;
  f.s.resize(kVoxels);
  for (std::size_t i = 0; i < kVoxels; ++i) f.s[i] = static_cast<float>((i * 7919) % (levels + 1)) / levels;
  f.levels = levels;
  return f;
}

template <class Texel>
std::vector<Texel> read_back(const GlApi& gl, const GlTexture& t, GLenum format, GLenum type) {
  std::vector<Texel> out(kVoxels);
  gl.PixelStorei(GL_PACK_ALIGNMENT, 1);
  gl.GetTextureImage(t.id(), 0, format, type, static_cast<GLsizei>(out.size() * sizeof(Texel)), out.data());
  check_gl_error(gl, "reading a volume texture back");
  return out;
}

class VolumeTexturesTest : public test::GlContextTest {};

TEST_F(VolumeTexturesTest, SixteenBitScalarsArriveVoxelForVoxelOverSeveralSlabs) {
  const GlApi& gl = context().gl();
  const ScalarField f = field_on_levels(4095);
  VolumeTextures textures;
  SlabRanges ranges(kDims);
  textures.volume_steps(gl, f, kUploadSlabBytes, ranges).finish();
  EXPECT_DOUBLE_EQ(textures.scalar_scale, 65535.0 / 4095);
  const auto k = read_back<std::uint16_t>(gl, textures.scalar, GL_RED, GL_UNSIGNED_SHORT);
  for (std::size_t i = 0; i < kVoxels; ++i)
    ASSERT_EQ(k[i], static_cast<std::uint16_t>(std::lround(f.s[i] * 4095))) << "voxel " << i;
}

TEST_F(VolumeTexturesTest, FloatScalarsAndGradientsArriveVoxelForVoxel) {
  const GlApi& gl = context().gl();
  ScalarField f = field_on_levels(1000);
  f.levels = 0;  // a float texture
  for (std::size_t i = 0; i < kVoxels; i += 3) f.s[i] = std::sqrt(f.s[i]);
  VolumeTextures textures;
  SlabRanges ranges(kDims);
  textures.volume_steps(gl, f, kUploadSlabBytes, ranges).finish();
  const auto s = read_back<float>(gl, textures.scalar, GL_RED, GL_FLOAT);
  for (std::size_t i = 0; i < kVoxels; ++i) ASSERT_EQ(s[i], f.s[i]) << "voxel " << i;

  std::vector<std::array<float, 3>> vectors(kVoxels);
  for (std::size_t i = 0; i < kVoxels; ++i)
    vectors[i] = {std::sin(0.001f * i), std::cos(0.002f * i), 0.5f * f.s[i] - 0.25f};
  const GradientVolume gradients = GradientVolume::from_vectors(kDims, vectors, 2.0);
  textures.set_gradients(gl, gradients);
  const auto g = read_back<std::array<std::int16_t, 4>>(gl, textures.gradient, GL_RGBA, GL_SHORT);
  for (std::size_t i = 0; i < kVoxels; ++i) ASSERT_EQ(g[i], gradients.texels[i]) << "voxel " << i;
}

TEST_F(VolumeTexturesTest, InStepsATextureTakesEffectWithItsLastSlab) {
  const GlApi& gl = context().gl();
  const ScalarField first = field_on_levels(255), second = field_on_levels(4095);
  VolumeTextures textures;
  SlabRanges first_ranges(kDims);
  textures.volume_steps(gl, first, kUploadSlabBytes, first_ranges).finish();
  const GLuint held = textures.scalar.id();
  // 100 slices of 16-bit texels a slab: 7 slabs for 700 slices.
  SlabRanges ranges(kDims);
  UploadSteps steps = textures.volume_steps(gl, second, 100 * kDims[0] * kDims[1] * 2, ranges);
  int slabs = 0;
  while (!steps.resume()) {
    ++slabs;
    ASSERT_EQ(textures.scalar.id(), held) << "a texture half sent replaced the one held, after slab " << slabs;
    ASSERT_DOUBLE_EQ(textures.scalar_scale, 65535.0 / 255);
  }
  EXPECT_EQ(slabs + 1, 7);
  EXPECT_DOUBLE_EQ(textures.scalar_scale, 65535.0 / 4095);
  const auto k = read_back<std::uint16_t>(gl, textures.scalar, GL_RED, GL_UNSIGNED_SHORT);
  for (std::size_t i = 0; i < kVoxels; ++i)
    ASSERT_EQ(k[i], static_cast<std::uint16_t>(std::lround(second.s[i] * 4095))) << "voxel " << i;
  // The s ranges gathered slab by slab are one pass's over the whole.
  const BrickRanges gathered = brick_ranges(ranges), whole = brick_ranges(kDims, second.s);
  EXPECT_EQ(gathered.s_min, whole.s_min);
  EXPECT_EQ(gathered.s_max, whole.s_max);

  // Steps dropped before their last slab leave the texture held.
  SlabRanges dropped_ranges(kDims);
  UploadSteps dropped = textures.volume_steps(gl, first, 100 * kDims[0] * kDims[1] * 2, dropped_ranges);
  ASSERT_FALSE(dropped.resume());
  dropped.reset();
  EXPECT_DOUBLE_EQ(textures.scalar_scale, 65535.0 / 4095);
  EXPECT_EQ(read_back<std::uint16_t>(gl, textures.scalar, GL_RED, GL_UNSIGNED_SHORT), k);
}

}  // namespace
}  // namespace tfwb
