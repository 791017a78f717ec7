#pragma once
// Small scenes built in code for the render and reference tests.
#include <algorithm>
#include <cmath>

#include "render/frame_settings.h"
#include "render/slicer/scene_data.h"

namespace tfwb::test {

// Every voxel has the same s.
inline ScalarField homogeneous_field(Dims dims, double s, glm::dvec3 spacing = glm::dvec3(1.0)) {
  ScalarField f;
  f.dims = dims;
  f.spacing_mm = spacing;
  f.s.assign(dims[0] * dims[1] * dims[2], static_cast<float>(s));
  return f;
}

// A constant TF: colour c and opacity alpha (for l0) everywhere.
inline TfTable1D constant_tf(float alpha, std::array<float, 3> c, double l0 = 1.0, std::size_t n = 2) {
  TfTable1D tf;
  tf.l0 = l0;
  tf.entries.resize(n);
  for (auto& e : tf.entries) {
    e.color = c;
    e.alpha = alpha;
  }
  return tf;
}

// A ramp TF: opacity rising linearly from 0 at s = lo to `alpha` at s = hi, colour from blue to
// orange along s; n entries.
inline TfTable1D ramp_tf(double lo, double hi, float alpha, std::size_t n = 256, double l0 = 1.0) {
  TfTable1D tf;
  tf.l0 = l0;
  tf.entries.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(n - 1);
    const double t = std::clamp((s - lo) / (hi - lo), 0.0, 1.0);
    tf.entries[i].alpha = static_cast<float>(alpha * t);
    tf.entries[i].color = {static_cast<float>(0.2 + 0.8 * s), static_cast<float>(0.3 + 0.4 * s), static_cast<float>(1.0 - 0.8 * s)};
  }
  return tf;
}

// A smooth blob: s = exp(-|p|^2 / (2 sigma^2)) with p in [-1, 1]^3 over the volume.
inline ScalarField blob_field(std::size_t n, double sigma = 0.35, glm::dvec3 spacing = glm::dvec3(1.0)) {
  ScalarField f;
  f.dims = {n, n, n};
  f.spacing_mm = spacing;
  f.s.resize(n * n * n);
  for (std::size_t z = 0; z < n; ++z)
    for (std::size_t y = 0; y < n; ++y)
      for (std::size_t x = 0; x < n; ++x) {
        auto c = [&](std::size_t i) { return -1.0 + 2.0 * (static_cast<double>(i) + 0.5) / static_cast<double>(n); };
        const double r2 = c(x) * c(x) + c(y) * c(y) + c(z) * c(z);
        f.s[x + n * (y + n * z)] = static_cast<float>(std::exp(-r2 / (2.0 * sigma * sigma)));
      }
  return f;
}

}  // namespace tfwb::test

namespace tfwb::test {

// The analytic gradient of blob_field (data units per mm), as GradientField would hold it.
inline std::vector<std::array<float, 3>> blob_gradient(std::size_t n, double sigma = 0.35, double spacing = 1.0) {
  std::vector<std::array<float, 3>> g(n * n * n);
  const double dp_dmm = 2.0 / (static_cast<double>(n) * spacing);
  for (std::size_t z = 0; z < n; ++z)
    for (std::size_t y = 0; y < n; ++y)
      for (std::size_t x = 0; x < n; ++x) {
        auto c = [&](std::size_t i) { return -1.0 + 2.0 * (static_cast<double>(i) + 0.5) / static_cast<double>(n); };
        const double px = c(x), py = c(y), pz = c(z);
        const double s = std::exp(-(px * px + py * py + pz * pz) / (2.0 * sigma * sigma));
        const double k = -s / (sigma * sigma) * dp_dmm;
        g[x + n * (y + n * z)] = {static_cast<float>(k * px), static_cast<float>(k * py), static_cast<float>(k * pz)};
      }
  return g;
}

// blob_field(n) with its analytic gradients (g_max 0.05), for shaded and 2D-TF frames.
struct GradientBlob {
  explicit GradientBlob(std::size_t n)
      : field(blob_field(n)), gradients(GradientVolume::from_vectors(field.dims, blob_gradient(n), 0.05)) {}
  ScalarField field;
  GradientVolume gradients;
};

// A 2D TF over (s, g): opacity where s is mid-range and g is high (a boundary), colour by g.
inline TfTable2D boundary_tf_2d(std::size_t ns = 64, std::size_t ng = 32, float alpha = 0.3f) {
  TfTable2D tf;
  tf.value_bins = ns;
  tf.gradient_bins = ng;
  tf.entries.resize(ns * ng);
  for (std::size_t j = 0; j < ng; ++j)
    for (std::size_t i = 0; i < ns; ++i) {
      const double s = static_cast<double>(i) / (ns - 1), g = static_cast<double>(j) / (ng - 1);
      TfSample& e = tf.at(i, j);
      e.alpha = static_cast<float>(alpha * std::exp(-std::pow((s - 0.5) / 0.2, 2)) * g);
      e.color = {static_cast<float>(g), 0.5f, static_cast<float>(1.0 - g)};
    }
  return tf;
}

// boundary_tf_2d with no opacity where s is more than half_width from 0.5: the bricks away from
// those values are empty (for skipping).
inline TfTable2D boundary_band_tf_2d(std::size_t ns, std::size_t ng, float alpha, double half_width) {
  TfTable2D t = boundary_tf_2d(ns, ng, alpha);
  for (std::size_t j = 0; j < t.gradient_bins; ++j)
    for (std::size_t i = 0; i < t.value_bins; ++i) {
      const double s = static_cast<double>(i) / (t.value_bins - 1);
      if (std::abs(s - 0.5) > half_width) t.at(i, j).alpha = 0.f;
    }
  return t;
}

}  // namespace tfwb::test


namespace tfwb::test {

// A TF with a narrow opacity peak around s = centre: what post-classification undersamples.
inline TfTable1D peak_tf(double centre, double width, float alpha, std::size_t n = 512) {
  TfTable1D tf;
  tf.entries.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / (n - 1);
    tf.entries[i].alpha = static_cast<float>(alpha * std::exp(-0.5 * std::pow((s - centre) / width, 2)));
    tf.entries[i].color = {1.f, static_cast<float>(s), 0.2f};
  }
  return tf;
}

// An oblique view (azimuth 37, elevation -23, orthographic) at 96 x 80.
inline FrameSettings oblique_view(RenderMode mode, bool shading, double rate = 1.0) {
  FrameSettings s;
  s.mode = mode;
  s.shading = shading;
  s.width = 96;
  s.height = 80;
  s.camera.azimuth_deg = 37.0;
  s.camera.elevation_deg = -23.0;
  s.slices_per_voxel = rate;
  return s;
}

// A square orthographic view from azimuth 30, elevation 20 (the reference comparisons' view).
inline FrameSettings oblique_square(int size = 64) {
  FrameSettings s;
  s.width = s.height = size;
  s.camera.azimuth_deg = 30.0;
  s.camera.elevation_deg = 20.0;
  return s;
}

// peak_tf with the opacities below 1e-3 set to 0: the bricks away from the peak's values are
// empty (for skipping).
inline TfTable1D sparse_peak_tf(double centre, double width, float alpha, std::size_t n) {
  TfTable1D tf = peak_tf(centre, width, alpha, n);
  for (auto& e : tf.entries) e.alpha = e.alpha < 1e-3f ? 0.f : e.alpha;
  return tf;
}

}  // namespace tfwb::test
