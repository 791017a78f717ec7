// `tfwb render --export-scene DIR` (scene/scene_export.h): the files another renderer draws the same
// image from, read back here the way such a renderer reads them (VTK's camera conventions), and
// `--reference-from DIR`, which measures against the exported reference.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>

#include "classify/io/synthetic_volumes.h"
#include "classify/io/volume_io.h"
#include "render/camera.h"
#include "render/image/image_io.h"
#include "render/slicer/scene_data.h"
#include "scene/bench_scenes.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

namespace fs = std::filesystem;

nlohmann::json read_json(const fs::path& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

glm::dvec3 vec3(const nlohmann::json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

// The ray through image position (x, y) (pixels, row 0 at the top) of a VTK camera set from
// camera.json: position, focal point, view up (orthogonalized as vtkCamera does), and the
// parallel scale (half the image height in mm) or the vertical view angle.
Ray vtk_style_ray(const nlohmann::json& cam, double x, double y) {
  const glm::dvec3 position = vec3(cam["position_mm"]), focal = vec3(cam["focal_point_mm"]);
  const glm::dvec3 forward = glm::normalize(focal - position);
  const glm::dvec3 right = glm::normalize(glm::cross(forward, vec3(cam["view_up"])));
  const glm::dvec3 up = glm::cross(right, forward);
  const double width = cam["width"].get<double>(), height = cam["height"].get<double>();
  const double nx = 2.0 * x / width - 1.0, ny = 1.0 - 2.0 * y / height;
  if (cam["projection"] == "orthographic") {
    const double scale = cam["parallel_scale_mm"].get<double>();
    return {position + right * (nx * scale * width / height) + up * (ny * scale), forward};
  }
  const double t = std::tan(0.5 * cam["view_angle_deg"].get<double>() * std::numbers::pi / 180.0);
  return {position, glm::normalize(forward + right * (nx * t * width / height) + up * (ny * t))};
}

double distance_to_line(const glm::dvec3& p, const Ray& ray) {
  const glm::dvec3 d = p - ray.origin;
  return glm::length(d - glm::dot(d, ray.direction) * ray.direction);
}

std::string render_cmd(const std::string& volume, const std::string& args) {
  return test::tfwb_exe() + " render " + volume + " " + args + " 2>&1";
}

TEST(SceneExport, WritesFieldTfCameraAndReferenceThatReproduceTheScene) {
  test::TempDir dir;
  const fs::path out = dir / "scene";
  const std::string volume = "synthetic:marschner-lobb:20";
  const auto r = test::run_command(render_cmd(volume, "--tf ml-peaks --size 40x30 --azimuth 50 --elevation -25 --export-scene " +
                                                          out.string() + " -o " + (dir / "a.png").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(out)) {
    ++files;
    EXPECT_GT(fs::file_size(entry.path()), 0u) << entry.path();
  }
  EXPECT_EQ(files, 5u);
  for (const auto& entry : fs::directory_iterator(dir.path()))  // no temporary folder left beside it
    EXPECT_TRUE(entry.path() == out || entry.path().extension() == ".png") << entry.path();

  // The field: tfwb's s values exactly, on voxel centres of the box centred at the origin.
  const Volume original = make_synthetic(volume);
  const ScalarField expected = ScalarField::from_volume(original, original.default_window());
  const Volume field = load_volume((out / "field.nrrd").string());
  ASSERT_EQ(field.type(), ScalarType::F32);
  ASSERT_EQ(field.dims(), expected.dims);
  const auto values = field.voxels<float>();
  EXPECT_TRUE(std::equal(values.begin(), values.end(), expected.s.begin()));
  const glm::dvec3 extent = expected.extent_mm();
  for (int a = 0; a < 3; ++a) {
    EXPECT_DOUBLE_EQ(field.spacing_mm()[a], expected.spacing_mm[a]);
    EXPECT_NEAR(field.origin_mm()[a], -0.5 * extent[a] + 0.5 * expected.spacing_mm[a], 1e-12);
  }

  // The TF: the table's nodes, every channel the exact value tfwb samples.
  const auto tf = read_json(out / "tf.json");
  const TfTable1D table = narrow_peaks_tf(expected.min_spacing_mm());
  EXPECT_DOUBLE_EQ(tf["l0_mm"].get<double>(), table.l0);
  ASSERT_EQ(tf["nodes"].size(), table.entries.size());
  for (std::size_t i = 0; i < table.entries.size(); ++i) {
    const auto& node = tf["nodes"][i];
    ASSERT_EQ(node.size(), 5u);
    EXPECT_DOUBLE_EQ(node[0].get<double>(), static_cast<double>(i) / (table.entries.size() - 1));
    for (int c = 0; c < 3; ++c) EXPECT_EQ(node[1 + c].get<double>(), double(table.entries[i].color[c])) << i;
    EXPECT_EQ(node[4].get<double>(), double(table.entries[i].alpha)) << i;
  }

  // The camera, read as VTK reads it, casts tfwb's rays; the centre one through the box centre.
  const auto cam = read_json(out / "camera.json");
  EXPECT_EQ(cam["width"], 40);
  EXPECT_EQ(cam["height"], 30);
  EXPECT_EQ(cam["projection"], "orthographic");
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(cam["box_extent_mm"][a].get<double>(), extent[a], 1e-12);
    EXPECT_NEAR(cam["first_voxel_centre_mm"][a].get<double>(), field.origin_mm()[a], 1e-12);
  }
  CameraSpec spec;
  spec.azimuth_deg = 50.0;
  spec.elevation_deg = -25.0;
  const CameraFrame frame = make_camera_frame(spec, extent, expected.spacing_mm, 40, 30);
  EXPECT_LT(distance_to_line(glm::dvec3(0.0), vtk_style_ray(cam, 20.0, 15.0)), 1e-9);
  for (const auto& [x, y] : {std::pair{0.5, 0.5}, {39.5, 29.5}, {7.5, 22.5}, {20.0, 15.0}}) {
    const Ray ours = frame.ray(x, y), theirs = vtk_style_ray(cam, x, y);
    EXPECT_LT(glm::length(ours.direction - theirs.direction), 1e-12) << x << "," << y;
    EXPECT_LT(distance_to_line(ours.origin, theirs), 1e-9) << x << "," << y;  // the same line
  }
  EXPECT_FALSE(cam["shading"]["enabled"].get<bool>());
  EXPECT_NEAR(glm::length(vec3(cam["shading"]["light_direction_world"])), 1.0, 1e-12);

  // The reference: the CPU reference image of the same command.
  ASSERT_EQ(test::run_command(render_cmd(volume, "--tf ml-peaks --size 40x30 --azimuth 50 --elevation -25 --reference --float " +
                                                     (dir / "ref.pfm").string() + " -o " + (dir / "ref.png").string()))
                .exit_code,
            0);
  const RgbaImage exported = read_pfm(out / "reference.pfm"), alpha = read_pfm(out / "reference_alpha.pfm");
  EXPECT_EQ(compare_images(exported, read_pfm(dir / "ref.pfm")).max_abs, 0.0);
  float max_alpha = 0.f;
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) {
      const float a = alpha.at(x, y)[0];
      EXPECT_GE(a + 1e-6f, std::max({exported.at(x, y)[0], exported.at(x, y)[1], exported.at(x, y)[2]}));
      EXPECT_LE(a, 1.f);
      max_alpha = std::max(max_alpha, a);
    }
  EXPECT_GT(max_alpha, 0.3f) << "the peaks show";
}

TEST(SceneExport, PerspectiveCameraCastsTheSameRays) {
  test::TempDir dir;
  const fs::path out = dir / "scene";
  const auto r = test::run_command(render_cmd("synthetic:sphere:16", "--tf ramp --size 24x36 --perspective 40 --reference "
                                                                     "--export-scene " + out.string() + " -o " +
                                                                     (dir / "a.png").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto cam = read_json(out / "camera.json");
  ASSERT_EQ(cam["projection"], "perspective");
  CameraSpec spec;
  spec.projection = Projection::Perspective;
  spec.fov_deg = 40.0;
  const CameraFrame frame = make_camera_frame(spec, vec3(cam["box_extent_mm"]), vec3(cam["spacing_mm"]), 24, 36);
  // The smaller side (the width) opens 40 degrees, so the vertical angle VTK takes is wider.
  EXPECT_GT(cam["view_angle_deg"].get<double>(), 40.0);
  for (const auto& [x, y] : {std::pair{0.5, 0.5}, {23.5, 35.5}, {12.0, 18.0}, {3.5, 30.5}}) {
    const Ray ours = frame.ray(x, y), theirs = vtk_style_ray(cam, x, y);
    EXPECT_LT(glm::length(ours.direction - theirs.direction), 1e-12) << x << "," << y;
    EXPECT_LT(glm::length(ours.origin - theirs.origin), 1e-9) << x << "," << y;
  }
}

TEST(SceneExport, ReferenceFromGivesTheSameErrorAsIntegrating) {
  test::TempDir dir;
  const std::string scene = "--tf ramp --size 32x32 --shade --mode preint ";
  const fs::path out = dir / "scene";
  ASSERT_EQ(test::run_command(render_cmd("synthetic:sphere:24", scene + "--reference --export-scene " + out.string() +
                                                                  " -o " + (dir / "r.png").string()))
                .exit_code,
            0);
  const auto integrated = test::run_command(render_cmd("synthetic:sphere:24", scene + "--error-vs-reference --frames 1 -o " +
                                                                                  (dir / "a.png").string()));
  const auto loaded = test::run_command(render_cmd("synthetic:sphere:24", scene + "--error-vs-reference --frames 1 --reference-from " +
                                                                              out.string() + " -o " + (dir / "b.png").string()));
  ASSERT_EQ(integrated.exit_code, 0) << integrated.output;
  ASSERT_EQ(loaded.exit_code, 0) << loaded.output;
  const auto a = test::number_after(integrated.output, "RMSE "), b = test::number_after(loaded.output, "RMSE ");
  ASSERT_TRUE(a && b) << integrated.output << loaded.output;
  EXPECT_GT(*a, 0.0);
  EXPECT_EQ(*a, *b);  // the same image against the same reference, alpha included
  EXPECT_EQ(test::number_after(integrated.output, "max abs "), test::number_after(loaded.output, "max abs "));

  // Another scene (size, TF, shading, camera) is refused, not measured.
  for (const std::string other : {"--tf ramp --size 32x30 --shade", "--tf ml-peaks --size 32x32 --shade",
                                  "--tf ramp --size 32x32 --no-shade", "--tf ramp --size 32x32 --shade --azimuth 31"}) {
    const auto r = test::run_command(render_cmd("synthetic:sphere:24", other + " --error-vs-reference --reference-from " +
                                                                           out.string() + " -o " + (dir / "c.png").string()));
    EXPECT_NE(r.exit_code, 0) << other;
    EXPECT_NE(r.output.find("another scene"), std::string::npos) << other << ": " << r.output;
    EXPECT_FALSE(fs::exists(dir / "c.png")) << other;
  }
}

TEST(SceneExport, RefusesWhatThePeersCannotDrawAndWritesNothing) {
  test::TempDir dir;
  const fs::path out = dir / "scene";
  const std::pair<const char*, const char*> cases[] = {
      {"--tf default", "1D TF"},  // classify's default TF is 2D
      {"--tf ramp --mode mip", "emission-absorption"},
      {"--tf ramp --lighting shadows", "--lighting none"},
  };
  for (const auto& [options, reason] : cases) {
    const auto r = test::run_command(render_cmd("synthetic:sphere:16", std::string(options) + " --size 16x16 --export-scene " +
                                                                           out.string() + " -o " + (dir / "a.png").string()));
    EXPECT_NE(r.exit_code, 0) << options;
    EXPECT_NE(r.output.find(reason), std::string::npos) << options << ": " << r.output;
    EXPECT_FALSE(fs::exists(out)) << options;
    EXPECT_FALSE(fs::exists(dir / "a.png")) << options;
  }
}

TEST(SceneExport, ReplacesAnOldExportWholeButNoOtherFolder) {
  test::TempDir dir;
  const fs::path out = dir / "scene";
  const std::string base = "--tf ramp --reference --export-scene " + out.string() + " -o " + (dir / "a.png").string();
  ASSERT_EQ(test::run_command(render_cmd("synthetic:sphere:16", "--size 16x16 " + base)).exit_code, 0);
  ASSERT_EQ(test::run_command(render_cmd("synthetic:sphere:16", "--size 20x12 " + base)).exit_code, 0);
  EXPECT_EQ(read_json(out / "camera.json")["width"], 20);
  EXPECT_EQ(read_pfm(out / "reference_alpha.pfm").width, 20);

  const fs::path other = dir / "notes";
  fs::create_directory(other);
  { std::ofstream(other / "mine.txt") << "keep"; }
  const auto r = test::run_command(render_cmd("synthetic:sphere:16", "--tf ramp --size 16x16 --reference --export-scene " +
                                                                         other.string() + " -o " + (dir / "b.png").string()));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("mine.txt"), std::string::npos) << r.output;
  EXPECT_EQ(std::distance(fs::directory_iterator(other), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace tfwb
