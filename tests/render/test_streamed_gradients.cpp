// Gradients made slab by slab from the volume as they are sent (SliceRenderer::set_gradients(
// volume, g_max), what tfwb render uses when no CPU reader needs the texels) are the texels of
// GradientVolume::from_volume: the same rows, brick g ranges and images.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "classify/analysis/brick_occupancy.h"
#include "classify/io/synthetic_volumes.h"
#include "render/slicer/scene_data.h"
#include "render/slicer/slice_renderer.h"
#include "support/gl_test_fixture.h"
#include "support/render_test_scenes.h"

namespace tfwb {
namespace {

Volume anisotropic_phantom() {
  Volume v = make_synthetic("synthetic:phantom:36");
  v.set_spacing_mm({0.8, 1.0, 1.7});
  return v;
}

TEST(StreamedGradients, RowsEqualTheWholeVolumesTexels) {
  const Volume v = anisotropic_phantom();
  const GradientVolume whole = GradientVolume::from_volume(v, 150.0);
  const std::size_t nx = v.dims()[0], ny = v.dims()[1];
  for (const auto& [z0, z1] : {std::pair<std::size_t, std::size_t>{0, 1}, {0, 36}, {5, 9}, {35, 36}}) {
    std::vector<std::array<std::int16_t, 4>> rows((z1 - z0) * nx * ny);
    GradientVolume::rows_of(v, 150.0, z0 * ny, z1 * ny, rows.data());
    for (std::size_t i = 0; i < rows.size(); ++i) ASSERT_EQ(rows[i], whole.texels[z0 * nx * ny + i]) << z0 << " " << i;
  }
  EXPECT_THROW(GradientVolume::rows_of(v, 0.0, 0, ny, nullptr), std::invalid_argument);
}

// g ranges gathered slab by slab (slabs of any size, in any order) equal those of the whole
// array, for brick sizes that do and do not divide the volume.
TEST(StreamedGradients, BrickGradientRangesFromSlabsEqualThoseOfTheTexels) {
  const Volume v = anisotropic_phantom();
  const GradientVolume whole = GradientVolume::from_volume(v, 150.0);
  const ScalarField field = ScalarField::view_of(v, v.default_window());
  const auto read_s = [&](std::size_t first, std::size_t count, float* out) { field.read(first, count, out); };
  const std::size_t slice = v.dims()[0] * v.dims()[1];
  for (std::size_t brick : {std::size_t{8}, std::size_t{16}, std::size_t{5}}) {
    BrickRanges from_texels = brick_ranges(v.dims(), read_s, brick), from_slabs = from_texels;
    add_gradient_ranges(from_texels, whole.texels);
    SlabRanges slabs(v.dims(), brick);
    for (const auto& [z0, n] : {std::pair<std::size_t, std::size_t>{30, 6}, {0, 7}, {7, 1}, {8, 22}}) {
      std::vector<float> g(n * slice);
      for (std::size_t i = 0; i < g.size(); ++i) g[i] = whole.g(z0 * slice + i);
      slabs.add(z0, n, g);
    }
    add_gradient_ranges(from_slabs, slabs);
    EXPECT_EQ(from_slabs.g_min, from_texels.g_min) << brick;
    EXPECT_EQ(from_slabs.g_max, from_texels.g_max) << brick;
  }
  SlabRanges other(v.dims(), 4);
  BrickRanges r = brick_ranges(v.dims(), read_s, 8);
  EXPECT_THROW(add_gradient_ranges(r, other), std::invalid_argument);
  EXPECT_THROW(other.add(35, 2, std::vector<float>(2 * slice)), std::invalid_argument);
}

class StreamedGradientsRender : public test::GlContextTest {};

// A 2D TF (the bricks' g ranges decide what is skipped) and shading (the normals): the renderer
// first given wrong texels, then the streamed ones, draws what the CPU texels draw.
TEST_F(StreamedGradientsRender, ImagesEqualThoseFromTheCpuTexels) {
  const Volume v = anisotropic_phantom();
  const double g_max = 150.0;
  const ScalarField field = ScalarField::view_of(v, v.default_window());
  const GradientVolume cpu = GradientVolume::from_volume(v, g_max);
  const GradientVolume wrong = GradientVolume::from_volume(v, 4.0 * g_max);
  const TfTable2D tf = test::boundary_tf_2d(64, 32, 0.4f);
  for (RenderMode mode : {RenderMode::Post, RenderMode::Iso}) {
    FrameSettings s = test::oblique_view(mode, true);
    s.width = 72;
    s.height = 64;
    s.iso_value = 0.5;
    RgbaImage images[2];
    for (int i = 0; i < 2; ++i) {
      SliceRenderer renderer(context());
      load_scene(renderer, {.volume = &field, .gradients = i == 0 ? &cpu : &wrong, .tf_2d = &tf}, s);
      if (i == 1) renderer.set_gradients(v, g_max);
      renderer.draw(s);
      images[i] = renderer.read();
    }
    double peak = 0.0;
    for (float p : images[0].pixels) peak = std::max(peak, double(p));
    EXPECT_GT(peak, 0.05) << mode_name(mode) << ": the scene must show something";
    EXPECT_EQ(compare_images(images[0], images[1]).max_abs, 0.0) << mode_name(mode);
  }
}

// A gradient texture larger than the GL holds in one texture (llvmpipe refuses this one: 4 GiB
// of RGBA16_SNORM for a 512 MiB u8 volume, the 1024 x 1024 x 512 of a micro-CT) is refused by a
// proxy query before any texel is made, with its size, instead of GL_OUT_OF_MEMORY after seconds
// of work.
TEST_F(StreamedGradientsRender, ATextureTheGlCannotHoldIsRefusedWithItsSize) {
  const Volume big({1024, 1024, 512}, ScalarType::U8);
  SliceRenderer renderer(context());
  try {
    renderer.set_gradients(big, 1.0);
    FAIL() << "llvmpipe holds no 4 GiB texture";
  } catch (const std::invalid_argument& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("1024 x 1024 x 512 RGBA16_SNORM texture (4.00 GiB)"), std::string::npos) << message;
    EXPECT_NE(message.find("more than this OpenGL can hold"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace tfwb
