// Reflection maps (seed ch. 13; render/environment_map.h): a latitude-longitude image read back
// at its pixel centres and across its seam, a cube cross's faces where OpenGL's convention puts
// them (with the cube's +y at world +z), files refused naming them; and in the slice renderer a
// uniform environment is an ambient term, a map turns with the volume's space (CameraSpec::box_axes)
// and shaded frames match the CPU reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "classify/error.h"
#include "render/environment_map.h"
#include "render/image/image_io.h"
#include "render/reference/reference_integrator.h"
#include "support/expect_error.h"
#include "support/render_test_scenes.h"
#include "support/shaded_blob_test.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

constexpr double kPi = std::numbers::pi;

// A smooth sky: warm above the horizon, cool below, varying around the azimuth.
RgbaImage sky_image(int width, int height) {
  RgbaImage image(width, height);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const double u = (i + 0.5) / width, v = (j + 0.5) / height;
      float* p = image.pixel(i, j);
      p[0] = float(v < 0.5 ? 0.9 : 0.15);
      p[1] = float(0.5 + 0.4 * std::cos(2.0 * kPi * u));
      p[2] = float(0.2 + 0.7 * v);
      p[3] = 1.f;
    }
  return image;
}

// The world direction of a latitude-longitude position (u, v).
glm::dvec3 direction_at(double u, double v) {
  const double phi = 2.0 * kPi * u, theta = kPi * v;
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

TEST(EnvironmentMap, ALatitudeLongitudeImageReadsItsPixelsAtTheirCentres) {
  const RgbaImage image = sky_image(16, 8);
  const EnvironmentMap map = environment_map_from_image(image, "sky");
  for (int j = 0; j < 8; ++j)
    for (int i = 0; i < 16; ++i) {
      const glm::dvec3 r = map.radiance(direction_at((i + 0.5) / 16, (j + 0.5) / 8));
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(r[c], image.pixel(i, j)[c], 1e-9) << i << "," << j;
    }
  // Straight up and straight down: the first and last rows.
  EXPECT_NEAR(map.radiance({0.0, 0.0, 1.0}).r, 0.9, 1e-7);  // stored as float
  EXPECT_NEAR(map.radiance({0.0, 0.0, -1.0}).r, 0.15, 1e-7);
}

TEST(EnvironmentMap, TheAzimuthWrapsAcrossTheSeam) {
  const RgbaImage image = sky_image(16, 8);
  const EnvironmentMap map = environment_map_from_image(image, "sky");
  // Along +x (u = 0) lies halfway between the last column's centre and the first's.
  const glm::dvec3 r = map.radiance(direction_at(0.0, 3.5 / 8));
  EXPECT_NEAR(r.g, 0.5 * (image.pixel(15, 3)[1] + image.pixel(0, 3)[1]), 1e-9);
  // Continuous: just either side of the seam agree.
  const glm::dvec3 a = map.radiance(direction_at(1e-7, 0.3)), b = map.radiance(direction_at(1.0 - 1e-7, 0.3));
  EXPECT_NEAR(glm::length(a - b), 0.0, 1e-5);
}

TEST(EnvironmentMap, ACubeCrossPutsEachFaceWhereOpenGLsConventionSays) {
  // Face f of the cross a constant colour (f + 1) / 10 in red.
  const int n = 8;
  RgbaImage cross(4 * n, 3 * n);
  const int cells[6][2] = {{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}};  // +x -x +y -y +z -z (cube frame)
  for (int f = 0; f < 6; ++f)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        float* p = cross.pixel(cells[f][0] * n + i, cells[f][1] * n + j);
        p[0] = float(f + 1) / 10.f, p[3] = 1.f;
      }
  const EnvironmentMap map = environment_map_from_image(cross, "cross");
  EXPECT_EQ(map.width, 4 * n);
  EXPECT_EQ(map.height, 2 * n);
  // World +x, -x, +z (the cube's +y), -z, -y (the cube's +z), +y (the cube's -z).
  const std::pair<glm::dvec3, double> expected[] = {{{1, 0, 0}, 0.1}, {{-1, 0, 0}, 0.2}, {{0, 0, 1}, 0.3},
                                                    {{0, 0, -1}, 0.4}, {{0, -1, 0}, 0.5}, {{0, 1, 0}, 0.6}};
  for (const auto& [dir, red] : expected) EXPECT_NEAR(map.radiance(dir).r, red, 1e-6) << dir.x << dir.y << dir.z;
}

TEST(EnvironmentMap, PngAndPfmFilesReadAsStored) {
  const test::TempDir dir;
  const RgbaImage image = sky_image(32, 16);
  write_pfm(dir / "sky.pfm", image);
  write_png(dir / "sky.png", image, PngDepth::Bits16);
  const EnvironmentMap pfm = read_environment_map(dir / "sky.pfm"), png = read_environment_map(dir / "sky.png");
  for (const glm::dvec3& d : {glm::dvec3(0.3, 0.4, 0.5), glm::dvec3(-1, 0.2, -0.3), glm::dvec3(0, -1, 0.1)}) {
    EXPECT_NEAR(glm::length(pfm.radiance(d) - environment_map_from_image(image, "").radiance(d)), 0.0, 1e-6);
    EXPECT_NEAR(glm::length(png.radiance(d) - pfm.radiance(d)), 0.0, 3e-5);  // 16-bit codes
  }
}

TEST(EnvironmentMap, FilesOfOtherShapesOrKindsAreRefusedNamingThem) {
  const test::TempDir dir;
  write_png(dir / "square.png", sky_image(16, 16));
  test::expect_error([&] { read_environment_map(dir / "square.png"); }, (dir / "square.png").string(), "16 x 16");
  test::write_text(dir / "sky.jpg", "not an image");
  test::expect_error([&] { read_environment_map(dir / "sky.jpg"); }, (dir / "sky.jpg").string(), "PNG or a PFM");
  test::expect_error([&] { read_environment_map(dir / "missing.png"); }, (dir / "missing.png").string(), "");
}

class RenderEnvironment : public test::ShadedBlobTest {
 protected:
  static FrameSettings shaded(RenderMode mode, std::shared_ptr<const EnvironmentMap> map) {
    FrameSettings s = test::oblique_square(64);
    s.mode = mode;
    s.shading = true;
    s.slices_per_voxel = 2.0;
    s.local_shading.environment = std::move(map);
    s.local_shading.reflectivity = 0.7;
    return s;
  }
};

TEST_F(RenderEnvironment, AUniformEnvironmentIsAnAmbientTerm) {
  RgbaImage grey(8, 4);
  for (std::size_t i = 0; i < grey.pixel_count(); ++i)
    for (int c = 0; c < 4; ++c) grey.pixels[4 * i + c] = c < 3 ? 0.25f : 1.f;
  for (RenderMode mode : {RenderMode::Post, RenderMode::Iso}) {
    const FrameSettings with_map = shaded(mode, std::make_shared<const EnvironmentMap>(environment_map_from_image(grey, "")));
    FrameSettings ambient = shaded(mode, nullptr);
    ambient.local_shading.ambient += 0.7 * 0.25;
    EXPECT_LT(compare_images(render(with_map), render(ambient)).max_abs, 2e-6) << mode_name(mode);
  }
}

TEST_F(RenderEnvironment, ShadedFramesMatchTheReference) {
  const auto map = std::make_shared<const EnvironmentMap>(environment_map_from_image(sky_image(64, 32), "sky"));
  const ReferenceOptions reference{.step_voxels = 0.25};
  for (RenderMode mode : {RenderMode::Post, RenderMode::Preint, RenderMode::Iso}) {
    const FrameSettings plain = shaded(mode, nullptr), reflecting = shaded(mode, map);
    const RgbaImage truth = render_reference(scene(), reflecting, reference);
    const double e_plain = compare_images(render(plain), render_reference(scene(), plain, reference)).rmse;
    const double e = compare_images(render(reflecting), truth).rmse;
    std::printf("  %s: without the map RMSE %.3g, with it %.3g\n", mode_name(mode), e_plain, e);
    EXPECT_GT(compare_images(truth, render_reference(scene(), plain, reference)).rmse, 1e-2);  // the map shows
    EXPECT_LT(e, 1.5 * e_plain + 2e-4) << mode_name(mode);
  }
}

TEST_F(RenderEnvironment, TheMapStaysWithTheVolumesSpace) {
  // The box turned half way round world z and the camera with it: the view of the box is the
  // same, but it reflects the other side of the world, in the renderer and the reference alike.
  const auto map = std::make_shared<const EnvironmentMap>(environment_map_from_image(sky_image(64, 32), "sky"));
  FrameSettings a = shaded(RenderMode::Post, map);
  FrameSettings b = a;
  b.camera.box_axes = glm::dmat3(glm::dvec3(-1, 0, 0), glm::dvec3(0, -1, 0), glm::dvec3(0, 0, 1));
  b.camera.azimuth_deg += 180.0;
  FrameSettings a_plain = a, b_plain = b;
  a_plain.local_shading.environment = b_plain.local_shading.environment = nullptr;
  EXPECT_LT(compare_images(render(a_plain), render(b_plain)).max_abs, 1e-5);  // the same view
  const RgbaImage rb = render(b);
  EXPECT_GT(compare_images(render(a), rb).rmse, 1e-2);
  const ReferenceOptions reference{.step_voxels = 0.25};
  EXPECT_LT(compare_images(rb, render_reference(scene(), b, reference)).rmse,
            1.5 * compare_images(render(b_plain), render_reference(scene(), b_plain, reference)).rmse + 2e-4);
}

}  // namespace
}  // namespace tfwb
