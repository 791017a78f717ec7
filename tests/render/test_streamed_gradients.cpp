// Gradients made slab by slab from the volume as they are sent (SliceRenderer::set_gradients(
// volume, g_max), what tfwb render uses when no CPU reader needs the texels) are the texels of
// GradientVolume::from_volume: the same rows, brick g ranges and images.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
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

TEST(StreamedGradients, BrickGradientRangesFromAReaderEqualThoseOfTheTexels) {
  const Volume v = anisotropic_phantom();
  const GradientVolume whole = GradientVolume::from_volume(v, 150.0);
  const ScalarField field = ScalarField::view_of(v, v.default_window());
  const auto read_s = [&](std::size_t first, std::size_t count, float* out) { field.read(first, count, out); };
  BrickRanges from_texels = brick_ranges(v.dims(), read_s, 8), from_reader = brick_ranges(v.dims(), read_s, 8);
  add_gradient_ranges(from_texels, whole.texels);
  add_gradient_ranges(from_reader, [&](std::size_t first, std::size_t count, float* g) {
    for (std::size_t i = 0; i < count; ++i) g[i] = whole.g(first + i);
  });
  EXPECT_EQ(from_reader.g_min, from_texels.g_min);
  EXPECT_EQ(from_reader.g_max, from_texels.g_max);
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

}  // namespace
}  // namespace tfwb
