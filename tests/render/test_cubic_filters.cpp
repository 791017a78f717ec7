// Tricubic reconstruction (classify/reconstruction_filter.h): the B-spline prefilter makes the
// spline interpolate the voxels, both cubics reproduce linear fields and their derivatives, they
// reconstruct the Marschner-Lobb signal closer to the truth than trilinear, and the slice
// renderer's frames with each filter match the CPU reference with the same filter in every
// mode that reads s (and differ from trilinear frames, so that the filter is really applied).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "classify/analysis/bspline_prefilter.h"
#include "classify/analysis/gradient_percentile.h"
#include "classify/io/synthetic_volumes.h"
#include "render/reference/cubic_sampler.h"
#include "render/reference/reference_integrator.h"
#include "render/reference/trilinear_sampler.h"
#include "render/slicer/scene_data.h"
#include "render/slicer/slice_renderer.h"
#include "support/gl_test_fixture.h"
#include "support/render_scene_image.h"
#include "support/render_test_scenes.h"
#include "support/volume_of_function.h"

namespace tfwb {
namespace {

// The box-frame position (mm) of voxel coordinate u (centres at whole u).
glm::dvec3 position_of(const Dims& d, const glm::dvec3& h, const glm::dvec3& u) {
  return (u + 0.5 - 0.5 * glm::dvec3(d[0], d[1], d[2])) * h;
}

std::vector<float> random_values(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> value(0.f, 1.f);
  std::vector<float> v(n);
  for (float& x : v) x = value(rng);
  return v;
}

TEST(BSplinePrefilter, TheSplineOfTheCoefficientsPassesThroughEveryVoxel) {
  // Lines of 1 and 2 voxels too: each axis is solved on its own.
  for (const Dims d : {Dims{7, 5, 9}, Dims{1, 4, 3}, Dims{2, 2, 6}, Dims{16, 1, 2}}) {
    const std::vector<float> data = random_values(d[0] * d[1] * d[2], 3);
    std::vector<float> c = data;
    bspline_prefilter(c, d);
    const glm::dvec3 h{0.7, 1.0, 1.3};
    double worst = 0.0, changed = 0.0;
    for (std::size_t z = 0; z < d[2]; ++z)
      for (std::size_t y = 0; y < d[1]; ++y)
        for (std::size_t x = 0; x < d[0]; ++x) {
          const std::size_t i = x + d[0] * (y + d[1] * z);
          const glm::dvec3 p = position_of(d, h, {double(x), double(y), double(z)});
          const double s = cubic_cell(ReconstructionFilter::BSpline, d, h, p).sample(c.data());
          worst = std::max(worst, std::abs(s - data[i]));
          changed = std::max(changed, double(std::abs(c[i] - data[i])));
        }
    EXPECT_LT(worst, 2e-6) << d[0] << "x" << d[1] << "x" << d[2];
    EXPECT_GT(changed, 0.05);  // the coefficients are not the data: the spline of the data would smooth it
  }
}

TEST(BSplinePrefilter, ThrowsWhenTheSizesDisagree) {
  std::vector<float> v(10);
  EXPECT_THROW(bspline_prefilter(v, Dims{3, 3, 1}), std::invalid_argument);
}

TEST(CatmullRom, PassesThroughTheVoxelsWithCentralDifferencesAsSlopes) {
  const Dims d{6, 7, 8};
  const glm::dvec3 h{1.0, 0.5, 2.0};
  const std::vector<float> data = random_values(d[0] * d[1] * d[2], 5);
  const auto at = [&](std::size_t x, std::size_t y, std::size_t z) { return double(data[x + d[0] * (y + d[1] * z)]); };
  for (std::size_t z = 1; z + 1 < d[2]; ++z)
    for (std::size_t y = 1; y + 1 < d[1]; ++y)
      for (std::size_t x = 1; x + 1 < d[0]; ++x) {
        glm::dvec3 slope;
        const double s = cubic_cell(ReconstructionFilter::CatmullRom, d, h, position_of(d, h, {double(x), double(y), double(z)}))
                             .sample(data.data(), &slope);
        EXPECT_NEAR(s, at(x, y, z), 1e-12);
        EXPECT_NEAR(slope.x, 0.5 * (at(x + 1, y, z) - at(x - 1, y, z)), 1e-12);
        EXPECT_NEAR(slope.y, 0.5 * (at(x, y + 1, z) - at(x, y - 1, z)), 1e-12);
        EXPECT_NEAR(slope.z, 0.5 * (at(x, y, z + 1) - at(x, y, z - 1)), 1e-12);
      }
}

TEST(CubicFilters, ReproduceALinearFieldAndItsSlopeAwayFromTheBorder) {
  const Dims d{24, 24, 24};
  const glm::dvec3 h{1.0, 1.0, 1.0};
  const auto plane = [](const glm::dvec3& u) { return 0.3 + 0.01 * u.x + 0.02 * u.y - 0.015 * u.z; };
  std::vector<float> data(d[0] * d[1] * d[2]);
  for (std::size_t z = 0; z < d[2]; ++z)
    for (std::size_t y = 0; y < d[1]; ++y)
      for (std::size_t x = 0; x < d[0]; ++x) data[x + d[0] * (y + d[1] * z)] = float(plane({double(x), double(y), double(z)}));
  std::vector<float> c = data;
  bspline_prefilter(c, d);
  std::mt19937 rng(7);
  // The clamped border's effect on the B-spline's coefficients decays as (2 - sqrt 3)^k per voxel.
  std::uniform_real_distribution<double> inside(8.0, 15.0);
  for (int k = 0; k < 200; ++k) {
    const glm::dvec3 u{inside(rng), inside(rng), inside(rng)};
    const glm::dvec3 p = position_of(d, h, u);
    glm::dvec3 bs, cr;
    const double b = cubic_cell(ReconstructionFilter::BSpline, d, h, p).sample(c.data(), &bs);
    const double r = cubic_cell(ReconstructionFilter::CatmullRom, d, h, p).sample(data.data(), &cr);
    EXPECT_NEAR(b, plane(u), 2e-5);
    EXPECT_NEAR(r, plane(u), 1e-6);
    for (const glm::dvec3& slope : {bs, cr}) {
      EXPECT_NEAR(slope.x, 0.01, 2e-5);
      EXPECT_NEAR(slope.y, 0.02, 2e-5);
      EXPECT_NEAR(slope.z, -0.015, 2e-5);
    }
  }
}

// The voxels of synthetic:marschner-lobb reconstructed at random points against the signal
// itself: the cubics are nearer the truth, in value and (the shading's normals) in gradient.
TEST(CubicFilters, ReconstructMarschnerLobbNearerTheSignalThanTrilinear) {
  const Volume v = make_synthetic("synthetic:marschner-lobb");
  const SyntheticField truth = synthetic_field("synthetic:marschner-lobb");
  const ScalarField field = ScalarField::from_volume(v, ValueWindow{0.0, 1.0});
  const ScalarField coefficients = field.bspline_coefficients();
  const Dims& d = field.dims;
  const glm::dvec3 h = field.spacing_mm;
  const double n = double(d[0]);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> inside(-0.5, n - 0.5);  // the whole box
  double value_sq[3] = {0, 0, 0}, slope_sq[3] = {0, 0, 0};
  const int samples = 4000;
  for (int k = 0; k < samples; ++k) {
    const glm::dvec3 p = position_of(d, h, {inside(rng), inside(rng), inside(rng)});
    const auto f = [&](const glm::dvec3& q) { return truth(2.0 * q.x / n, 2.0 * q.y / n, 2.0 * q.z / n); };
    const double e = 1e-4;
    const glm::dvec3 true_slope{(f(p + glm::dvec3(e, 0, 0)) - f(p - glm::dvec3(e, 0, 0))) / (2 * e),
                                (f(p + glm::dvec3(0, e, 0)) - f(p - glm::dvec3(0, e, 0))) / (2 * e),
                                (f(p + glm::dvec3(0, 0, e)) - f(p - glm::dvec3(0, 0, e))) / (2 * e)};
    // Trilinear: the central differences of the trilinear field at +-1 voxel (the shaders' gradients).
    glm::dvec3 tri_slope;
    for (int a = 0; a < 3; ++a) {
      glm::dvec3 o(0.0);
      o[a] = h[a];
      tri_slope[a] = (trilinear_cell(d, h, p + o).sample(field.s.data()) - trilinear_cell(d, h, p - o).sample(field.s.data())) / (2.0 * h[a]);
    }
    glm::dvec3 bs, cr;
    const double values[3] = {trilinear_cell(d, h, p).sample(field.s.data()),
                              cubic_cell(ReconstructionFilter::BSpline, d, h, p).sample(coefficients.s.data(), &bs),
                              cubic_cell(ReconstructionFilter::CatmullRom, d, h, p).sample(field.s.data(), &cr)};
    const glm::dvec3 slopes[3] = {tri_slope, bs / h, cr / h};
    for (int i = 0; i < 3; ++i) {
      value_sq[i] += std::pow(values[i] - f(p), 2);
      slope_sq[i] += glm::dot(slopes[i] - true_slope, slopes[i] - true_slope);
    }
  }
  double value_rmse[3], slope_rmse[3];
  for (int i = 0; i < 3; ++i) value_rmse[i] = std::sqrt(value_sq[i] / samples), slope_rmse[i] = std::sqrt(slope_sq[i] / samples);
  std::printf("  value RMSE: trilinear %.3g, bspline %.3g, catmull-rom %.3g\n", value_rmse[0], value_rmse[1], value_rmse[2]);
  std::printf("  gradient RMSE: trilinear %.3g, bspline %.3g, catmull-rom %.3g\n", slope_rmse[0], slope_rmse[1], slope_rmse[2]);
  EXPECT_LT(value_rmse[1], 0.7 * value_rmse[0]);
  EXPECT_LT(value_rmse[2], 0.9 * value_rmse[0]);
  EXPECT_LT(slope_rmse[1], 0.8 * slope_rmse[0]);
  EXPECT_LT(slope_rmse[2], 0.9 * slope_rmse[0]);
}

class CubicFilterRender : public test::GlContextTest {
 protected:
  // A smooth anisotropic float volume with its coefficients and shader-gradient scale.
  struct Scene {
    Volume volume = test::make_volume<float>({22, 25, 18}, {0.9, 1.0, 1.3}, [](std::size_t x, std::size_t y, std::size_t z) {
      const double u = double(x) / 22.0, v = double(y) / 25.0, w = double(z) / 18.0;
      return 0.5 + 0.35 * std::sin(9.0 * u + 1.0) * std::cos(7.0 * v - 0.5) + 0.15 * std::sin(11.0 * w);
    });
    ValueWindow window = volume.default_window();
    ScalarField field = ScalarField::from_volume(volume, window);
    ScalarField coefficients = field.bspline_coefficients();
    ShaderGradients shader = ShaderGradients::for_window(streamed_gradient_percentile(volume, 99.0), window);
    TfTable1D tf_1d = test::ramp_tf(0.3, 0.75, 0.5);
    TfTable2D tf_2d = test::boundary_tf_2d(64, 32, 0.6f);
    SceneData with(bool two_d) const {
      return {.volume = &field, .shader_gradients = &shader, .tf_1d = two_d ? nullptr : &tf_1d,
              .tf_2d = two_d ? &tf_2d : nullptr, .bspline_coefficients = &coefficients};
    }
  };
  static RgbaImage gpu(const SceneData& scene, const FrameSettings& s) { return test::render_scene_image(context(), scene, s); }
};

// Each frame's error against the reference with its own filter is of the trilinear frame's
// against its own (what slicing itself costs: MIP's maxima between slices, iso's crossings
// found in slabs), and the frame is nearer its own reference than the trilinear one.
TEST_F(CubicFilterRender, FramesMatchTheReferenceWithTheSameFilterInEveryMode) {
  const Scene sc;
  struct Case {
    const char* name;
    FrameSettings settings;
    bool two_d;
    // How much nearer its own reference than the trilinear one a frame must be: less where
    // slicing's own error is of the filter's size (MIP's maxima between slices, the light
    // buffer's resolution).
    double applied;
  };
  const auto view = [](RenderMode mode, bool shading, double rate = 1.0) {
    FrameSettings s = test::oblique_view(mode, shading, rate);
    s.width = 48;
    s.height = 40;
    return s;
  };
  FrameSettings lit = view(RenderMode::Post, true);
  lit.global_light.model = LightingModel::Shadows;
  FrameSettings iso = view(RenderMode::Iso, false);
  iso.iso_value = 0.55;
  const Case cases[] = {{"post", view(RenderMode::Post, false, 4.0), false, 0.1},
                        {"post shaded", view(RenderMode::Post, true), false, 0.5},
                        {"post 2D TF", view(RenderMode::Post, false, 4.0), true, 0.5},
                        {"mip", view(RenderMode::Mip, false), false, 0.95},
                        {"iso", iso, false, 0.5},
                        {"post shaded shadows", lit, false, 0.95}};
  const ReferenceOptions options{.step_voxels = 0.25};
  for (const Case& c : cases) {
    FrameSettings s = c.settings;
    const SceneData scene = sc.with(c.two_d);
    const RgbaImage trilinear_reference = render_reference(scene, s, options);
    const double trilinear = compare_images(gpu(scene, s), trilinear_reference).rmse;
    for (ReconstructionFilter filter : {ReconstructionFilter::BSpline, ReconstructionFilter::CatmullRom}) {
      s.filter = filter;
      const RgbaImage image = gpu(scene, s);
      const double own = compare_images(image, render_reference(scene, s, options)).rmse;
      const double other = compare_images(image, trilinear_reference).rmse;
      std::printf("  %s %s: vs its reference %.3g (trilinear frame vs its own %.3g), vs the trilinear reference %.3g\n",
                  filter_name(filter), c.name, own, trilinear, other);
      EXPECT_LT(own, 1.5 * trilinear + 5e-4) << filter_name(filter) << " " << c.name;
      EXPECT_LT(own, c.applied * other) << filter_name(filter) << " " << c.name;  // the filter is applied
    }
  }
}

TEST_F(CubicFilterRender, PreintWithEachFilterMatchesItsReference) {
  const Scene sc;
  FrameSettings s = test::oblique_view(RenderMode::Preint, true);
  const SceneData scene = sc.with(false);  // the frames' table: render_scene_image's, for their slab length
  const RgbaImage trilinear = gpu(scene, s);
  for (ReconstructionFilter filter : {ReconstructionFilter::BSpline, ReconstructionFilter::CatmullRom}) {
    s.filter = filter;
    const RgbaImage image = gpu(scene, s);
    const RgbaImage reference = render_reference(scene, s, {.step_voxels = 0.25});
    const double own = compare_images(image, reference).rmse, other = compare_images(trilinear, reference).rmse;
    std::printf("  preint %s: vs its reference %.3g, the trilinear frame vs it %.3g\n", filter_name(filter), own, other);
    EXPECT_LT(own, 3e-3);
    EXPECT_LT(own, 0.5 * other);
  }
}

TEST_F(CubicFilterRender, ACubicFilterNeedsWhatItReads) {
  const Scene sc;
  FrameSettings s = test::oblique_view(RenderMode::Post, true);
  s.filter = ReconstructionFilter::BSpline;
  SceneData scene = sc.with(false);
  scene.bspline_coefficients = nullptr;
  EXPECT_THROW(render_reference(scene, s), std::invalid_argument);
  SliceRenderer renderer(context());
  EXPECT_THROW(load_scene(renderer, scene, s), std::invalid_argument);
  // Preclass interpolates the classified voxels: the filter does not apply, and nothing is needed.
  s.mode = RenderMode::Preclass;
  EXPECT_FALSE(scene_needs(s, false).bspline_coefficients);
}

}  // namespace
}  // namespace tfwb
