// Gradients computed in the shader from the scalar texture (render/slicer/scene_data.h
// ShaderGradients): the key fact they rest on (central differences of the trilinear field at
// +-1 voxel are the trilinear interpolation of the voxels' central differences, away from the
// border), their images against the gradient texture's, and GPU frames against the CPU reference
// sampling the same formula, in shaded post, a 2D TF, preint with a 2D TF, iso and shadows.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "classify/analysis/gradient.h"
#include "classify/analysis/gradient_percentile.h"
#include "classify/io/synthetic_volumes.h"
#include "classify/preintegration/preintegration_2d.h"
#include "render/optics.h"
#include "render/reference/reference_integrator.h"
#include "render/reference/trilinear_sampler.h"
#include "render/slicer/scene_data.h"
#include "render/slicer/slice_renderer.h"
#include "support/gl_test_fixture.h"
#include "support/render_test_scenes.h"
#include "support/volume_of_function.h"

namespace tfwb {
namespace {

// A smooth float volume with anisotropic spacing and an offset and scale that the window removes.
Volume smooth_volume(std::size_t n = 28) {
  return test::make_volume<float>({n, n + 3, n - 5}, {0.8, 1.0, 1.6}, [&](std::size_t x, std::size_t y, std::size_t z) {
    const double u = double(x) / double(n), v = double(y) / double(n), w = double(z) / double(n);
    return 300.0 + 120.0 * std::sin(5.0 * u + 1.0) * std::cos(4.0 * v - 0.5) + 80.0 * w * w + 40.0 * u * v;
  });
}

TEST(ShaderGradientsKeyFact, DifferencesOfTheTrilinearFieldAreTheInterpolatedVoxelGradients) {
  const Volume v = smooth_volume();
  const ValueWindow window = v.default_window();
  const ScalarField field = ScalarField::from_volume(v, window);
  const GradientField voxels = GradientField::compute(v);
  const Dims& d = v.dims();
  const glm::dvec3 h{v.spacing_mm()[0], v.spacing_mm()[1], v.spacing_mm()[2]};
  const double width = window.hi - window.lo;
  std::mt19937 rng(4);
  double worst_inside = 0.0, largest = 0.0;
  for (int k = 0; k < 2000; ++k) {
    // A point whose cell's voxels and +-1 voxel neighbours are all interior: voxel coordinates in [1, n - 2].
    glm::dvec3 p;
    for (int a = 0; a < 3; ++a) {
      const double u = std::uniform_real_distribution<double>(1.0, double(d[a]) - 2.0)(rng);
      p[a] = (u + 0.5 - 0.5 * double(d[a])) * h[a];
    }
    const TrilinearCell cell = trilinear_cell(d, h, p);
    const auto interpolated = cell.sample(voxels.vectors().data());
    for (int a = 0; a < 3; ++a) {
      glm::dvec3 o(0.0);
      o[a] = h[a];
      const double diff = trilinear_cell(d, h, p + o).sample(field.s.data()) - trilinear_cell(d, h, p - o).sample(field.s.data());
      const double from_field = diff * width / (2.0 * h[a]);
      worst_inside = std::max(worst_inside, std::abs(from_field - interpolated[a]));
      largest = std::max(largest, std::abs(interpolated[a]));
    }
  }
  // Equal up to float rounding (s = (f - lo) / width and the voxel vectors in float): measured
  // 8.5e-6 of gradients up to 28.
  EXPECT_GT(largest, 20.0);
  std::printf("  largest |grad| %.3g, worst difference inside %.3g\n", largest, worst_inside);
  EXPECT_LT(worst_inside, 1e-6 * largest);
  // At the outermost voxel the texture clamps: half the voxel gradient's one-sided difference.
  const glm::dvec3 corner{(0.5 - 0.5 * double(d[0])) * h[0], 0.0, 0.0};
  const TrilinearCell at = trilinear_cell(d, h, corner);
  glm::dvec3 ox(h[0], 0.0, 0.0);
  const double edge = (trilinear_cell(d, h, corner + ox).sample(field.s.data()) -
                       trilinear_cell(d, h, corner - ox).sample(field.s.data())) * width / (2.0 * h[0]);
  EXPECT_NEAR(edge, 0.5 * at.sample(voxels.vectors().data())[0], 1e-6 * width);
}

class ShaderGradientsRender : public test::GlContextTest {
 protected:
  // A phantom with anisotropic spacing, its texels and its shader gradients for one g_max.
  struct Scene {
    Volume volume = phantom();
    ValueWindow window = volume.default_window();
    ScalarField field = ScalarField::view_of(volume, window);
    double g_max = streamed_gradient_percentile(volume, kDefaultGradientPercentile);
    GradientVolume texels = GradientVolume::from_volume(volume, g_max);
    ShaderGradients shader = ShaderGradients::for_window(g_max, window);
    TfTable1D tf_1d = test::ramp_tf(0.15, 0.6, 0.35);
    TfTable2D tf_2d = test::boundary_tf_2d(64, 32, 0.5f);
    static Volume phantom() {
      Volume v = make_synthetic("synthetic:phantom:40");
      v.set_spacing_mm({0.9, 1.0, 1.4});
      return v;
    }
    SceneData with(bool shader_gradients, bool two_d) const {
      return {.volume = &field, .gradients = shader_gradients ? nullptr : &texels,
              .shader_gradients = shader_gradients ? &shader : nullptr, .tf_1d = two_d ? nullptr : &tf_1d,
              .tf_2d = two_d ? &tf_2d : nullptr};
    }
  };

  static RgbaImage gpu(const SceneData& scene, const FrameSettings& s, FrameInfo* info = nullptr) {
    SliceRenderer renderer(context());
    load_scene(renderer, scene, s);
    const FrameInfo i = renderer.draw(s);
    if (info) *info = i;
    return renderer.read();
  }
  static double peak(const RgbaImage& image) { return *std::max_element(image.pixels.begin(), image.pixels.end()); }
};

TEST_F(ShaderGradientsRender, ShadedPostIsTheTextureImageUpToQuantisationAndTheBorder) {
  const Scene sc;
  const FrameSettings s = test::oblique_view(RenderMode::Post, true);
  FrameInfo texture_info, shader_info;
  const RgbaImage texture = gpu(sc.with(false, false), s, &texture_info);
  const RgbaImage shader = gpu(sc.with(true, false), s, &shader_info);
  EXPECT_FALSE(texture_info.shader_gradients);
  EXPECT_TRUE(shader_info.shader_gradients);
  ASSERT_GT(peak(texture), 0.1);
  const ImageError e = compare_images(shader, texture);
  std::printf("  shaded post, shader vs texture gradients: RMSE %.3g, max %.3g\n", e.rmse, e.max_abs);
  EXPECT_LT(e.rmse, 2e-3);  // measured 9.0e-4 (the phantom's sharp shells: per-voxel shortening, borders)
  EXPECT_GT(e.rmse, 0.0);   // two ways, not one
  // The reference follows the scene's source: the shader's frame is nearer its own reference.
  const ReferenceOptions options{.step_voxels = 0.25};
  const double own = compare_images(shader, render_reference(sc.with(true, false), s, options)).rmse;
  const double other = compare_images(shader, render_reference(sc.with(false, false), s, options)).rmse;
  std::printf("  shader frame vs its reference %.3g, vs the texture's reference %.3g\n", own, other);
  EXPECT_LT(own, 0.75 * other);
}

// Each GPU frame with shader gradients against the CPU reference with the same gradients, and
// within the error the texture's frame has against its own reference.
TEST_F(ShaderGradientsRender, FramesMatchTheReferenceAsTheTexturesDo) {
  const Scene sc;
  struct Case {
    const char* name;
    FrameSettings settings;
    bool two_d;
  };
  FrameSettings lit = test::oblique_view(RenderMode::Post, true);
  lit.global_light.model = LightingModel::Shadows;
  FrameSettings iso = test::oblique_view(RenderMode::Iso, false);
  iso.iso_value = 0.3;
  const Case cases[] = {{"post shaded 1D", test::oblique_view(RenderMode::Post, true), false},
                        {"post 2D TF", test::oblique_view(RenderMode::Post, false), true},
                        {"post 2D TF shaded", test::oblique_view(RenderMode::Post, true), true},
                        {"iso", iso, false},
                        {"post shaded shadows", lit, false}};
  for (const Case& c : cases) {
    double errors[2];
    for (int shader = 0; shader < 2; ++shader) {
      const SceneData scene = sc.with(shader == 1, c.two_d);
      const RgbaImage image = gpu(scene, c.settings);
      ASSERT_GT(peak(image), 0.05) << c.name;
      errors[shader] = compare_images(image, render_reference(scene, c.settings, {.step_voxels = 0.25})).rmse;
    }
    std::printf("  %s vs reference: texture %.3g, shader %.3g\n", c.name, errors[0], errors[1]);
    EXPECT_LT(errors[1], 1.5 * errors[0] + 2e-4) << c.name;
  }
}

TEST_F(ShaderGradientsRender, PreintWithA2DTfMatchesTheReference) {
  const Scene sc;
  FrameSettings s = test::oblique_view(RenderMode::Preint, true);
  const double spacing = slice_spacing_mm(s, sc.field.extent_mm(), sc.field.spacing_mm);
  const auto table = PreintegrationTexture::from_table(build_preintegration_table_2d(sc.tf_2d, spacing, sc.tf_2d.gradient_bins));
  double errors[2];
  for (int shader = 0; shader < 2; ++shader) {
    SceneData scene = sc.with(shader == 1, true);
    scene.preintegration = &table;
    const RgbaImage image = gpu(scene, s);
    ASSERT_GT(peak(image), 0.05);
    errors[shader] = compare_images(image, render_reference(scene, s, {.step_voxels = 0.25})).rmse;
  }
  std::printf("  preint 2D shaded vs reference: texture %.3g, shader %.3g\n", errors[0], errors[1]);
  EXPECT_LT(errors[1], 1.5 * errors[0] + 2e-4);
}

// Empty-space skipping with a 2D TF: the bricks' g bounded from their neighbourhoods' s ranges
// skip the flat background and change nothing (post and preint). A ball in a flat 96^3
// background: 6^3 bricks.
TEST_F(ShaderGradientsRender, SkippingWithA2DTfChangesNothing) {
  const Volume ball = test::make_volume<std::uint8_t>({96, 96, 96}, {1.0, 1.0, 1.0}, [](std::size_t x, std::size_t y, std::size_t z) {
    const double r = std::sqrt(std::pow(x - 40.0, 2) + std::pow(y - 50.0, 2) + std::pow(z - 45.0, 2));
    return std::clamp(20.0 * (14.0 - r), 0.0, 200.0);
  });
  const ValueWindow window = ball.default_window();
  const ScalarField field = ScalarField::view_of(ball, window);
  const ShaderGradients shader = ShaderGradients::for_window(streamed_gradient_percentile(ball, 99.0), window);
  // Clear below g = 4/31, as boundary TFs are: the flat bricks (g bounded by 0) hold nothing.
  TfTable2D tf = test::boundary_tf_2d(64, 32, 0.5f);
  for (std::size_t j = 0; j < 4; ++j)
    for (std::size_t i = 0; i < tf.value_bins; ++i) tf.at(i, j).alpha = 0.f;
  const double spacing = slice_spacing_mm(test::oblique_view(RenderMode::Preint, false), field.extent_mm(), field.spacing_mm);
  const auto table = PreintegrationTexture::from_table(build_preintegration_table_2d(tf, spacing, tf.gradient_bins));
  const SceneData scene{.volume = &field, .shader_gradients = &shader, .tf_2d = &tf, .preintegration = &table};
  for (RenderMode mode : {RenderMode::Post, RenderMode::Preint}) {
    FrameSettings s = test::oblique_view(mode, false);
    s.skipping = EmptySpaceSkipping::Off;
    const RgbaImage all = gpu(scene, s);
    s.skipping = EmptySpaceSkipping::On;
    FrameInfo info;
    const RgbaImage skipped = gpu(scene, s, &info);
    EXPECT_TRUE(info.skipped_empty_space) << mode_name(mode);
    // Post skips half the bricks (measured 0.48); preint's slabs widen g by a node and take it
    // over the neighbouring bricks as well, which leaves every brick of this small volume.
    if (mode == RenderMode::Post) {
      EXPECT_LT(info.visible_brick_fraction, 0.5);
    }
    std::printf("  %s 2D TF, shader gradients: visible bricks %.2f\n", mode_name(mode), info.visible_brick_fraction);
    ASSERT_GT(peak(all), 0.05);
    EXPECT_LT(compare_images(skipped, all).max_abs, 2e-5) << mode_name(mode);
  }
}

// The renderer holds one source: shader gradients release the texture; texels given again win.
TEST_F(ShaderGradientsRender, TheLastSourceGivenIsTheOneDrawn) {
  const Scene sc;
  const FrameSettings s = test::oblique_view(RenderMode::Post, true);
  SliceRenderer renderer(context());
  load_scene(renderer, sc.with(false, false), s);
  const RgbaImage texture = renderer.render(s);
  renderer.set_shader_gradients(sc.shader);
  EXPECT_TRUE(renderer.draw(s).shader_gradients);
  const RgbaImage shader = renderer.read();
  EXPECT_EQ(compare_images(shader, gpu(sc.with(true, false), s)).max_abs, 0.0);
  renderer.set_gradients(sc.texels);
  EXPECT_FALSE(renderer.draw(s).shader_gradients);
  EXPECT_EQ(compare_images(renderer.read(), texture).max_abs, 0.0);
  // Unshaded 1D frames read no gradient at all.
  EXPECT_FALSE(renderer.draw(test::oblique_view(RenderMode::Post, false)).shader_gradients);
}

TEST(ShaderGradientsReference, NeedsOneOfTheTwoSources) {
  const ScalarField field = test::blob_field(8);
  const TfTable1D tf = test::ramp_tf(0.2, 0.9, 0.4);
  const SceneData none{.volume = &field, .tf_1d = &tf};
  EXPECT_THROW(render_reference(none, test::oblique_view(RenderMode::Post, true)), std::invalid_argument);
}

}  // namespace
}  // namespace tfwb
