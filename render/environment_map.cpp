#include "render/environment_map.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

#include "classify/error.h"
#include "render/image/image_io.h"

namespace tfwb {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

// A cube map's six faces, each the square region (column, row) of the horizontal cross
//         +y
//     -x  +z  +x  -z
//         -y
// in OpenGL's cube-map convention (each face seen from inside the cube, y up), with the cube's
// +y at world +z and its +z at world -y: a y-up light probe standing on the world's floor.
struct CubeFace {
  int column, row;
};
constexpr std::array<CubeFace, 6> kCrossFaces{{{2, 1}, {0, 1}, {1, 0}, {1, 2}, {1, 1}, {3, 1}}};  // +x -x +y -y +z -z

// Bilinear read of the face region at (s, t) in [0, 1]^2, clamped at the face's edges.
glm::dvec3 face_texel(const RgbaImage& image, const CubeFace& face, int n, double s, double t) {
  const double x = std::clamp(s * n - 0.5, 0.0, n - 1.0), y = std::clamp(t * n - 0.5, 0.0, n - 1.0);
  const int x0 = std::min(static_cast<int>(x), n - 1), y0 = std::min(static_cast<int>(y), n - 1);
  const int x1 = std::min(x0 + 1, n - 1), y1 = std::min(y0 + 1, n - 1);
  const double fx = x - x0, fy = y - y0;
  auto at = [&](int i, int j) {
    const float* p = image.pixel(face.column * n + i, face.row * n + j);
    return glm::dvec3(p[0], p[1], p[2]);
  };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x1, y0)) + fy * ((1 - fx) * at(x0, y1) + fx * at(x1, y1));
}

// The cube map's radiance along cube-frame direction c (OpenGL's face selection and (s, t)).
glm::dvec3 cube_radiance(const RgbaImage& image, int n, const glm::dvec3& c) {
  const glm::dvec3 a = glm::abs(c);
  int face = 0;
  double sc = 0.0, tc = 0.0, ma = 1.0;
  if (a.x >= a.y && a.x >= a.z) {
    face = c.x > 0 ? 0 : 1, ma = a.x, sc = c.x > 0 ? -c.z : c.z, tc = -c.y;
  } else if (a.y >= a.z) {
    face = c.y > 0 ? 2 : 3, ma = a.y, sc = c.x, tc = c.y > 0 ? c.z : -c.z;
  } else {
    face = c.z > 0 ? 4 : 5, ma = a.z, sc = c.z > 0 ? c.x : -c.x, tc = -c.y;
  }
  return face_texel(image, kCrossFaces[face], n, 0.5 * (sc / ma + 1.0), 0.5 * (tc / ma + 1.0));
}

EnvironmentMap from_lat_long(const RgbaImage& image) {
  EnvironmentMap map{image.width, image.height, {}};
  map.rgb.resize(image.pixel_count() * 3);
  for (std::size_t i = 0; i < image.pixel_count(); ++i)
    for (int c = 0; c < 3; ++c) map.rgb[3 * i + c] = image.pixels[4 * i + c];
  return map;
}

EnvironmentMap from_cross(const RgbaImage& image) {
  const int n = image.width / 4;
  EnvironmentMap map{4 * n, 2 * n, {}};
  map.rgb.resize(static_cast<std::size_t>(map.width) * map.height * 3);
  for (int j = 0; j < map.height; ++j) {
    const double theta = std::numbers::pi * (j + 0.5) / map.height;
    for (int i = 0; i < map.width; ++i) {
      const double phi = kTwoPi * (i + 0.5) / map.width;
      const glm::dvec3 w{std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
      const glm::dvec3 r = cube_radiance(image, n, {w.x, w.z, -w.y});
      float* out = map.rgb.data() + 3 * (static_cast<std::size_t>(j) * map.width + i);
      for (int c = 0; c < 3; ++c) out[c] = static_cast<float>(r[c]);
    }
  }
  return map;
}

}  // namespace

glm::dvec3 EnvironmentMap::radiance(const glm::dvec3& direction) const {
  const glm::dvec3 d = glm::normalize(direction);
  double u = std::atan2(d.y, d.x) / kTwoPi;
  if (u < 0.0) u += 1.0;
  const double v = std::acos(std::clamp(d.z, -1.0, 1.0)) / std::numbers::pi;
  const double x = u * width - 0.5, y = std::clamp(v * height - 0.5, 0.0, height - 1.0);
  const double xf = std::floor(x);
  const int x0 = ((static_cast<int>(xf) % width) + width) % width, x1 = (x0 + 1) % width;
  const int y0 = std::min(static_cast<int>(y), height - 1), y1 = std::min(y0 + 1, height - 1);
  const double fx = x - xf, fy = y - y0;
  auto at = [&](int i, int j) {
    const float* p = rgb.data() + 3 * (static_cast<std::size_t>(j) * width + i);
    return glm::dvec3(p[0], p[1], p[2]);
  };
  return (1 - fy) * ((1 - fx) * at(x0, y0) + fx * at(x1, y0)) + fy * ((1 - fx) * at(x0, y1) + fx * at(x1, y1));
}

EnvironmentMap environment_map_from_image(const RgbaImage& image, const std::string& source) {
  if (image.width >= 2 && image.width == 2 * image.height) return from_lat_long(image);
  if (image.width >= 4 && image.width % 4 == 0 && 3 * image.width == 4 * image.height) return from_cross(image);
  throw Error(source, "", "an environment map is a latitude-longitude image (width = 2 x height) or a cube map as a "
                          "horizontal cross (width : height = 4 : 3, faces square), not " +
                              std::to_string(image.width) + " x " + std::to_string(image.height));
}

EnvironmentMap read_environment_map(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(), [](unsigned char c) { return std::tolower(c); });
  if (extension != ".png" && extension != ".pfm")
    throw Error(path.string(), "", "an environment map is a PNG or a PFM file, not '" + extension + "'");
  const RgbaImage image = extension == ".pfm" ? read_pfm(path) : read_png(path);
  return environment_map_from_image(image, path.string());
}

}  // namespace tfwb
