#pragma once
// Volumes of known materials for the suggestion tests: K materials at random values (pairwise at
// least kMinMaterialGap apart in [0, 1]), material 0 filling the background and one shape per
// other material (sphere, ellipsoid or box, at random), placed either inside an earlier shape or
// apart from the others, never cutting one: each shape touches only its container, so the true
// boundaries are the (container, shape) pairs. Labels, then a Gaussian blur of the values, then
// Gaussian noise. Deterministic per seed.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <random>
#include <utility>
#include <vector>

#include "classify/volume.h"

namespace tfwb::test {

inline constexpr double kMinMaterialGap = 0.12;
// The smallest semi-axis / half edge in voxels: room for a plateau inside the blur.
inline constexpr double kMinShapeHalf = 7.0;

struct MaterialVolume {
  Volume volume{{1, 1, 1}, ScalarType::F32};
  std::vector<double> values;                                // data value of each material
  std::vector<std::pair<std::size_t, std::size_t>> touching;  // material pairs (lower index first)
  // Each material's s through the volume's own min..max (the window tfwb uses by default).
  std::vector<double> true_s() const {
    const ValueWindow w = volume.default_window();
    std::vector<double> s;
    for (double v : values) s.push_back((v - w.lo) / (w.hi - w.lo));
    return s;
  }
};

struct MaterialVolumeParams {
  std::size_t n = 64;
  std::size_t min_materials = 3, max_materials = 5;
  double blur_voxels_lo = 0.8, blur_voxels_hi = 1.5;
  double noise = 0.005;  // standard deviation, in the values' units (materials in [0, 1])
};

namespace detail {

struct Shape {
  enum Kind { Sphere, Ellipsoid, Box } kind = Sphere;
  std::array<double, 3> centre{}, half{};
  std::array<std::array<double, 3>, 3> axes{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};  // rows: the shape's axes
  int parent = -1;  // index of the containing shape, -1: the background
  double inner() const { return std::min({half[0], half[1], half[2]}); }
  double outer() const {
    if (kind != Box) return std::max({half[0], half[1], half[2]});
    return std::sqrt(half[0] * half[0] + half[1] * half[1] + half[2] * half[2]);
  }
  bool contains(double x, double y, double z) const {
    const double d[3] = {x - centre[0], y - centre[1], z - centre[2]};
    double p[3];
    for (int a = 0; a < 3; ++a) p[a] = axes[a][0] * d[0] + axes[a][1] * d[1] + axes[a][2] * d[2];
    if (kind == Box) return std::abs(p[0]) <= half[0] && std::abs(p[1]) <= half[1] && std::abs(p[2]) <= half[2];
    double r = 0.0;
    for (int a = 0; a < 3; ++a) r += p[a] * p[a] / (half[a] * half[a]);
    return r <= 1.0;
  }
};

inline double distance(const Shape& a, const Shape& b) {
  double d = 0.0;
  for (int k = 0; k < 3; ++k) d += (a.centre[k] - b.centre[k]) * (a.centre[k] - b.centre[k]);
  return std::sqrt(d);
}

// A random rotation (a uniform unit quaternion), so that no face lies along the grid (whose
// distances to an axis-aligned face take only a few values).
inline std::array<std::array<double, 3>, 3> random_axes(std::mt19937& rng) {
  std::normal_distribution<double> normal;
  double q[4], n = 0.0;
  for (double& c : q) {
    c = normal(rng);
    n += c * c;
  }
  for (double& c : q) c /= std::sqrt(n);
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {{{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
           {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
           {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}}};
}

// A shape inside `parent` (-1: the volume), clear of its siblings by `margin` voxels; false when
// 200 tries found none.
inline bool place(std::mt19937& rng, const std::vector<Shape>& shapes, int parent, double n, double margin, Shape& out) {
  std::uniform_int_distribution<int> kind(0, 2);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int attempt = 0; attempt < 200; ++attempt) {
    Shape s;
    s.kind = static_cast<Shape::Kind>(kind(rng));
    s.parent = parent;
    const double room = parent < 0 ? 0.5 * n - margin : shapes[static_cast<std::size_t>(parent)].inner() - margin;
    const double size = kMinShapeHalf + unit(rng) * std::max(0.0, 0.9 * room - kMinShapeHalf);
    for (int a = 0; a < 3; ++a) s.half[a] = size * (0.6 + 0.4 * unit(rng));
    if (s.kind == Shape::Sphere) s.half = {size, size, size};
    if (s.inner() < kMinShapeHalf) continue;
    s.axes = random_axes(rng);
    const double r = s.outer();
    bool ok = true;
    if (parent < 0) {
      for (int a = 0; a < 3; ++a) {
        if (n - 2.0 * (r + margin) <= 0.0) ok = false;
        s.centre[a] = r + margin + unit(rng) * std::max(0.0, n - 2.0 * (r + margin));
      }
    } else {
      const Shape& p = shapes[static_cast<std::size_t>(parent)];
      const double reach = p.inner() - margin - r;  // how far the centre may move from the parent's
      if (reach < 0.0) ok = false;
      for (int a = 0; a < 3; ++a) s.centre[a] = p.centre[a] + (2.0 * unit(rng) - 1.0) * std::max(0.0, reach) / std::sqrt(3.0);
    }
    for (const Shape& o : shapes)
      if (ok && o.parent == parent && distance(o, s) < o.outer() + r + margin) ok = false;
    if (ok) {
      out = s;
      return true;
    }
  }
  return false;
}

// Separable Gaussian blur of an n^3 field, edges clamped.
inline void blur(std::vector<double>& f, std::size_t n, double sigma) {
  const int radius = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> kernel;
  double total = 0.0;
  for (int k = -radius; k <= radius; ++k) total += kernel.emplace_back(std::exp(-0.5 * k * k / (sigma * sigma)));
  for (double& w : kernel) w /= total;
  std::vector<double> out(f.size());
  const std::size_t stride[3] = {1, n, n * n};
  for (int axis = 0; axis < 3; ++axis) {
    for (std::size_t i = 0; i < f.size(); ++i) {
      const long c = static_cast<long>((i / stride[axis]) % n);
      double sum = 0.0;
      for (int k = -radius; k <= radius; ++k) {
        const long j = std::clamp<long>(c + k, 0, static_cast<long>(n) - 1);
        sum += kernel[static_cast<std::size_t>(k + radius)] * f[i + (j - c) * static_cast<long>(stride[axis])];
      }
      out[i] = sum;
    }
    f.swap(out);
  }
}

}  // namespace detail

inline MaterialVolume make_material_volume(unsigned seed, const MaterialVolumeParams& params = {}) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  MaterialVolume result;
  const std::size_t k = params.min_materials +
                        std::uniform_int_distribution<std::size_t>(0, params.max_materials - params.min_materials)(rng);
  while (result.values.size() < k) {
    const double v = unit(rng);
    if (std::all_of(result.values.begin(), result.values.end(), [&](double o) { return std::abs(o - v) >= kMinMaterialGap; }))
      result.values.push_back(v);
  }
  const double sigma = params.blur_voxels_lo + unit(rng) * (params.blur_voxels_hi - params.blur_voxels_lo);
  const double margin = 3.0 * sigma + 1.0, n = static_cast<double>(params.n);
  std::vector<detail::Shape> shapes;  // shape i has material i + 1
  for (std::size_t m = 1; m < k; ++m) {
    std::vector<int> parents{-1};
    for (std::size_t i = 0; i < shapes.size(); ++i) parents.push_back(static_cast<int>(i));
    std::shuffle(parents.begin() + 1, parents.end(), rng);
    if (unit(rng) < 0.5) std::rotate(parents.begin(), parents.begin() + 1, parents.end());  // nested first
    detail::Shape s;
    bool placed = false;
    for (int p : parents)
      if ((placed = detail::place(rng, shapes, p, n, margin, s))) break;
    if (!placed) {  // no room: fewer materials
      result.values.resize(m);
      break;
    }
    shapes.push_back(s);
    const std::size_t container = s.parent < 0 ? 0 : static_cast<std::size_t>(s.parent) + 1;
    result.touching.push_back({std::min(container, m), std::max(container, m)});
  }
  const std::size_t nn = params.n;
  std::vector<double> f(nn * nn * nn, result.values[0]);
  for (std::size_t z = 0; z < nn; ++z)
    for (std::size_t y = 0; y < nn; ++y)
      for (std::size_t x = 0; x < nn; ++x)
        for (std::size_t i = 0; i < shapes.size(); ++i)  // containers come first: the innermost wins
          if (shapes[i].contains(x + 0.5, y + 0.5, z + 0.5)) f[x + nn * (y + nn * z)] = result.values[i + 1];
  detail::blur(f, nn, sigma);
  std::normal_distribution<double> noise(0.0, params.noise);
  result.volume = Volume({nn, nn, nn}, ScalarType::F32);
  result.volume.set_source("materials:" + std::to_string(seed));
  auto voxels = result.volume.mutable_voxels<float>();
  for (std::size_t i = 0; i < f.size(); ++i) voxels[i] = static_cast<float>(f[i] + noise(rng));
  return result;
}

}  // namespace tfwb::test
