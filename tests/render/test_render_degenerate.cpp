// The slice renderer in the cases where geometry and optics degenerate: views exactly along an
// axis and exactly along a box diagonal (slice planes through edges and corners), the eye inside
// the volume, all-transparent and all-opaque TFs, and a volume one voxel thick. Every image is
// checked against an analytic value or the CPU reference, and no pixel is ever NaN or Inf.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "classify/preintegration/preintegration_table.h"
#include "render/gl/gl_context.h"
#include "render/reference/reference_integrator.h"
#include "render/slicer/slice_renderer.h"
#include "support/gl_test_fixture.h"
#include "support/render_scene_image.h"
#include "support/render_test_scenes.h"

namespace tfwb {
namespace {

class DegenerateRenderTest : public test::GlContextTest {
 protected:
  // The slice renderer's image of `scene` with `settings`; loads what the mode needs, building
  // the pre-integration table for preint.
  static RgbaImage render(SceneData scene, const FrameSettings& settings) {
    return test::render_scene_image(context(), scene, settings);
  }
};

void expect_all_finite(const RgbaImage& image) {
  std::size_t bad = 0;
  for (float v : image.pixels) bad += !std::isfinite(v);
  EXPECT_EQ(bad, 0u) << "NaN or Inf pixel values";
  for (float v : image.pixels) {
    EXPECT_GE(v, -1e-6f);
    EXPECT_LE(v, 1.f + 1e-5f);
    if (v < -1e-6f || v > 1.f + 1e-5f) break;
  }
}

FrameSettings settings_for(const CameraSpec& camera, int size, RenderMode mode = RenderMode::Post, double rate = 1.0) {
  FrameSettings s;
  s.camera = camera;
  s.width = s.height = size;
  s.mode = mode;
  s.slices_per_voxel = rate;
  return s;
}

CameraSpec orbit(double azimuth_deg, double elevation_deg) {
  CameraSpec c;
  c.azimuth_deg = azimuth_deg;
  c.elevation_deg = elevation_deg;
  return c;
}

// The azimuth and elevation that look along the diagonal from corner -extent/2 to +extent/2.
CameraSpec along_diagonal(const glm::dvec3& extent) {
  const double deg = 180.0 / std::numbers::pi;
  return orbit(std::atan2(extent.y, extent.x) * deg, std::asin(extent.z / glm::length(extent)) * deg);
}

struct BlobScene {
  ScalarField field = test::blob_field(32);
  TfTable1D tf = test::ramp_tf(0.2, 0.9, 0.4);
  SceneData scene() const { return {.volume = &field, .tf_1d = &tf}; }
};

TEST_F(DegenerateRenderTest, ViewsExactlyAlongTheAxesMatchTheReference) {
  // The six axis views and the orbit's own axis-aligned poses (elevation exactly +-90 switches
  // its up vector): slices are parallel to box faces, every polygon a face-sized rectangle.
  const BlobScene b;
  std::vector<std::pair<std::string, CameraSpec>> views;
  for (const char* name : {"+x", "-x", "+y", "-y", "+z", "-z"}) views.emplace_back(name, *axis_view(name));
  views.emplace_back("azimuth 0, elevation 0", orbit(0, 0));
  views.emplace_back("azimuth 90, elevation 0", orbit(90, 0));
  views.emplace_back("elevation 90", orbit(0, 90));
  views.emplace_back("elevation -90", orbit(30, -90));
  for (const auto& [name, camera] : views) {
    SCOPED_TRACE(name);
    // Slab midpoints fall on the voxel planes, where s has its kinks: the error at 1 slice per
    // voxel is larger than oblique (6.4e-4 and 4.1e-4 here against 1.4e-4) and falls ~4x per
    // doubling of the rate.
    const RgbaImage reference = render_reference(b.scene(), settings_for(camera, 48));
    double previous = 1.0;
    for (const double rate : {1.0, 2.0}) {
      const RgbaImage image = render(b.scene(), settings_for(camera, 48, RenderMode::Post, rate));
      expect_all_finite(image);
      const double rmse = compare_images(image, reference).rmse;
      EXPECT_LT(rmse, rate == 1.0 ? 1e-3 : 2.5e-4) << "rate " << rate;
      EXPECT_LT(rmse, 0.5 * previous);
      previous = rmse;
    }
  }
}

TEST_F(DegenerateRenderTest, ViewExactlyAlongABoxDiagonal) {
  // Slices perpendicular to the diagonal start and end at single corners, and the centre ray is
  // the diagonal itself: through a homogeneous box it sees the diagonal's full length.
  const glm::dvec3 spacing(1.0);
  for (const Dims dims : {Dims{24, 24, 24}, Dims{32, 20, 12}}) {
    const ScalarField field = test::homogeneous_field(dims, 0.5, spacing);
    const TfTable1D tf = test::constant_tf(0.03f, {1.f, 0.5f, 0.25f});
    const glm::dvec3 extent = field.extent_mm();
    SCOPED_TRACE(std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]));
    for (const RenderMode mode : {RenderMode::Post, RenderMode::Preint}) {
      const FrameSettings s = settings_for(along_diagonal(extent), 33, mode);
      const RgbaImage image = render({.volume = &field, .tf_1d = &tf}, s);
      expect_all_finite(image);
      const double tau = -std::log(1.0 - 0.03);
      const double expected = 1.0 - std::exp(-tau * glm::length(extent));
      EXPECT_NEAR(image.at(16, 16)[3], expected, 2e-5) << mode_name(mode);
      EXPECT_NEAR(image.at(16, 16)[1], 0.5 * expected, 2e-5) << mode_name(mode);
      // Everywhere else the homogeneous box agrees with the reference ray by ray.
      EXPECT_LT(compare_images(image, render_reference({.volume = &field, .tf_1d = &tf}, s)).max_abs, 2e-4)
          << mode_name(mode);
    }
  }
  // A structured volume along the diagonal, shaded, against the reference.
  const ScalarField blob = test::blob_field(32);
  const GradientVolume gradients = GradientVolume::from_vectors(blob.dims, test::blob_gradient(32), 0.1);
  const TfTable1D tf = test::ramp_tf(0.2, 0.9, 0.4);
  FrameSettings s = settings_for(along_diagonal(blob.extent_mm()), 48);
  s.shading = true;
  const SceneData scene{.volume = &blob, .gradients = &gradients, .tf_1d = &tf};
  const RgbaImage image = render(scene, s);
  expect_all_finite(image);
  EXPECT_LT(compare_images(image, render_reference(scene, s)).rmse, 4e-4);
}

TEST_F(DegenerateRenderTest, EyeInsideTheVolume) {
  // Perspective with the eye 3 mm from the centre of a 32 mm homogeneous cube: every ray starts
  // inside, so every pixel is covered, and its opacity is that of the path from the eye to where
  // the ray leaves the box.
  const ScalarField field = test::homogeneous_field({32, 32, 32}, 0.5);
  const TfTable1D tf = test::constant_tf(0.02f, {1.f, 1.f, 1.f});
  CameraSpec camera = orbit(25.0, 15.0);
  camera.projection = Projection::Perspective;
  camera.fov_deg = 70.0;
  camera.eye_distance_mm = 3.0;
  for (const RenderMode mode : {RenderMode::Post, RenderMode::Preint}) {
    SCOPED_TRACE(mode_name(mode));
    const FrameSettings s = settings_for(camera, 40, mode);
    const RgbaImage image = render({.volume = &field, .tf_1d = &tf}, s);
    expect_all_finite(image);
    const CameraFrame frame = make_camera_frame(camera, field.extent_mm(), field.spacing_mm, 40, 40);
    ASSERT_LT(glm::length(frame.eye), 16.0) << "the eye must be inside the box";
    const double tau = -std::log(1.0 - 0.02);
    for (int y = 0; y < 40; y += 3)
      for (int x = 0; x < 40; x += 3) {
        const Ray ray = frame.ray(x + 0.5, y + 0.5);
        double t_exit = 1e30;
        for (int a = 0; a < 3; ++a)
          if (std::abs(ray.direction[a]) > 1e-12)
            t_exit = std::min(t_exit, ((ray.direction[a] > 0 ? 16.0 : -16.0) - ray.origin[a]) / ray.direction[a]);
        EXPECT_NEAR(image.at(x, y)[3], 1.0 - std::exp(-tau * t_exit), 5e-5) << x << "," << y;
      }
  }
  // A structured volume seen from inside, against the reference.
  const BlobScene b;
  CameraSpec inside = camera;
  inside.eye_distance_mm = 6.0;
  const FrameSettings s = settings_for(inside, 48, RenderMode::Post, 2.0);
  const RgbaImage image = render(b.scene(), s);
  expect_all_finite(image);
  const RgbaImage reference = render_reference(b.scene(), s);
  EXPECT_GT(reference.at(24, 24)[3], 0.05f) << "the view from inside must show something";
  EXPECT_LT(compare_images(image, reference).rmse, 4e-4);  // 2.3e-4 measured at 2 slices per voxel
  // Half-angle slices cannot start at an eye inside the box: the renderer says so.
  FrameSettings lit = s;
  lit.global_light.model = LightingModel::Shadows;
  SliceRenderer renderer(context());
  load_scene(renderer, b.scene(), lit);
  EXPECT_THROW(renderer.draw(lit), std::invalid_argument);
}

TEST_F(DegenerateRenderTest, AllTransparentTfGivesExactlyTheBackgroundInEveryMode) {
  const ScalarField field = test::blob_field(24);
  const GradientVolume gradients = GradientVolume::from_vectors(field.dims, test::blob_gradient(24), 0.1);
  const TfTable1D tf = test::constant_tf(0.f, {1.f, 1.f, 1.f}, 1.0, 16);
  for (const RenderMode mode : {RenderMode::Post, RenderMode::Preint, RenderMode::Preclass})
    for (const bool shading : {false, true}) {
      SCOPED_TRACE(std::string(mode_name(mode)) + (shading ? " shaded" : ""));
      FrameSettings s = settings_for(orbit(30, 20), 32, mode);
      s.shading = shading;
      const RgbaImage image = render({.volume = &field, .gradients = &gradients, .tf_1d = &tf}, s);
      for (float v : image.pixels) ASSERT_EQ(v, 0.f);
      const RgbaImage shown = composite_over(image, {0.2f, 0.3f, 0.4f});
      EXPECT_EQ(shown.at(16, 16), (Rgbaf{0.2f, 0.3f, 0.4f, 1.f}));
    }
}

TEST_F(DegenerateRenderTest, AllOpaqueTfShowsTheFrontSurfaceWithoutNaN) {
  // alpha = 1 for l0 (extinction capped at -ln(1e-6) / l0): every ray that enters the box is
  // opaque after a fraction of a voxel, and its colour is the TF's colour exactly.
  const ScalarField field = test::blob_field(24);
  const GradientVolume gradients = GradientVolume::from_vectors(field.dims, test::blob_gradient(24), 0.1);
  const TfTable1D tf = test::constant_tf(1.f, {0.8f, 0.6f, 0.4f}, 1.0, 16);
  for (const RenderMode mode : {RenderMode::Post, RenderMode::Preint, RenderMode::Preclass})
    for (const bool shading : {false, true}) {
      SCOPED_TRACE(std::string(mode_name(mode)) + (shading ? " shaded" : ""));
      FrameSettings s = settings_for(orbit(30, 20), 32, mode, 0.5);
      s.shading = shading;
      const RgbaImage image = render({.volume = &field, .gradients = &gradients, .tf_1d = &tf}, s);
      expect_all_finite(image);
      const Rgbaf centre = image.at(16, 16);
      EXPECT_NEAR(centre[3], 1.f, 1e-5f);
      if (!shading) {
        EXPECT_NEAR(centre[0], 0.8f, 1e-5f);
        EXPECT_NEAR(centre[2], 0.4f, 1e-5f);
      } else {
        EXPECT_GT(centre[0], 0.f);
      }
      EXPECT_EQ(image.at(0, 0)[3], 0.f) << "outside the box's footprint";
    }
}

TEST_F(DegenerateRenderTest, VolumeOneVoxelThick) {
  // 32 x 32 x 1 voxels: one texel deep. Seen through its thin side the homogeneous slab has the
  // opacity of 1 mm; oblique and edge-on views agree with the reference.
  const ScalarField slab = test::homogeneous_field({32, 32, 1}, 0.5);
  const TfTable1D tf = test::constant_tf(0.2f, {0.3f, 0.6f, 0.9f});
  for (const RenderMode mode : {RenderMode::Post, RenderMode::Preint}) {
    const RgbaImage image = render({.volume = &slab, .tf_1d = &tf}, settings_for(*axis_view("-z"), 32, mode));
    expect_all_finite(image);
    EXPECT_NEAR(image.at(10, 20)[3], 0.2f, 1e-5f) << mode_name(mode);
  }
  ScalarField ramp = test::homogeneous_field({32, 32, 1}, 0.0);
  for (std::size_t y = 0; y < 32; ++y)
    for (std::size_t x = 0; x < 32; ++x) ramp.s[x + 32 * y] = static_cast<float>((x + y) / 62.0);
  const TfTable1D ramp_tf = test::ramp_tf(0.1, 0.9, 0.6);
  for (const auto& [name, camera] : {std::pair<const char*, CameraSpec>{"oblique", orbit(30, 20)},
                                     {"edge-on", *axis_view("+x")}, {"grazing", orbit(10, 3)}}) {
    SCOPED_TRACE(name);
    const FrameSettings s = settings_for(camera, 48, RenderMode::Post, 2.0);
    const RgbaImage image = render({.volume = &ramp, .tf_1d = &ramp_tf}, s);
    expect_all_finite(image);
    const RgbaImage reference = render_reference({.volume = &ramp, .tf_1d = &ramp_tf}, s);
    EXPECT_LT(compare_images(image, reference).rmse, 1e-3);
  }
}

}  // namespace
}  // namespace tfwb
