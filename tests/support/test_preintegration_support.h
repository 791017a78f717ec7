#pragma once
// The hard transfer functions and the table checks the pre-integration tests share.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <random>
#include <string>
#include <vector>

#include "classify/preintegration/preintegration_table.h"
#include "classify/tf/tf_table.h"

namespace tfwb::test {

struct HardCase {
  std::string name;
  TfTable1D tf;
};

inline float node_s(std::size_t i, std::size_t n) { return static_cast<float>(static_cast<double>(i) / static_cast<double>(n - 1)); }

// Opacity and colour ramps: smooth, all opacities from 0 to 1 (the last bin reaches the clamp).
inline TfTable1D ramp_tf(std::size_t n) {
  TfTable1D tf;
  tf.entries.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const float s = node_s(i, n);
    tf.entries[i].alpha = s;
    tf.entries[i].color = {s, 1.0f - s, 0.5f};
    tf.entries[i].indirect = {0.5f * s, 0.2f, 0.0f};
  }
  return tf;
}

// A near-Dirac isosurface: one node with alpha 0.999, all others transparent.
inline std::size_t spike_node(std::size_t n) { return n / 2; }
inline TfTable1D spike_tf(std::size_t n) {
  TfTable1D tf;
  tf.entries.resize(n);
  for (auto& e : tf.entries) e.color = {0.0f, 0.0f, 1.0f};
  TfSample& spike = tf.entries[spike_node(n)];
  spike.alpha = 0.999f;
  spike.color = {1.0f, 0.5f, 0.0f};
  spike.indirect = {0.9f, 0.5f, 0.1f};
  return tf;
}

// Fully opaque plateau (alpha = 1, tau at the clamp) in a faint background, colour flipping per node.
inline TfTable1D plateau_tf(std::size_t n) {
  TfTable1D tf;
  tf.entries.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const float s = node_s(i, n);
    tf.entries[i].alpha = s > 0.4f && s < 0.7f ? 1.0f : 0.02f;
    tf.entries[i].color = {s, static_cast<float>(i % 2), 1.0f - s};
    tf.entries[i].indirect = {tf.entries[i].alpha, 0.0f, 0.3f};
  }
  return tf;
}

// Opacity jumping between 0 and 1 from node to node: every bin runs into the clamp.
inline TfTable1D comb_tf(std::size_t n) {
  TfTable1D tf;
  tf.entries.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    tf.entries[i].alpha = i % 2 ? 1.0f : 0.0f;
    tf.entries[i].color = {i % 3 == 0 ? 1.0f : 0.0f, 0.5f, i % 2 ? 0.0f : 1.0f};
  }
  return tf;
}

// High opacity everywhere and colour alternating 0 / 1: where ignoring attenuation hurts most.
inline TfTable1D stripes_tf(std::size_t n) {
  TfTable1D tf;
  tf.entries.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    tf.entries[i].alpha = 0.95f;
    const float c = i % 2 ? 1.0f : 0.0f;
    tf.entries[i].color = {c, 1.0f - c, c};
  }
  return tf;
}

inline TfTable1D zero_tf(std::size_t n) {
  TfTable1D tf;
  tf.entries.resize(n);
  for (auto& e : tf.entries) e.color = {0.3f, 0.6f, 0.9f};
  return tf;
}

// Every channel independently uniform in [0, 1].
inline TfTable1D random_tf(std::size_t n, unsigned seed = 7) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  TfTable1D tf;
  tf.entries.resize(n);
  for (auto& e : tf.entries) {
    e.alpha = u(rng);
    e.color = {u(rng), u(rng), u(rng)};
    e.indirect = {u(rng), u(rng), u(rng)};
  }
  return tf;
}

inline std::vector<HardCase> hard_cases(std::size_t n) {
  return {{"ramp", ramp_tf(n)},     {"spike", spike_tf(n)},   {"plateau", plateau_tf(n)}, {"comb", comb_tf(n)},
          {"stripes", stripes_tf(n)}, {"zero", zero_tf(n)}, {"random", random_tf(n)}};
}

// Slab lengths in voxels (l0 = 1 voxel).
inline const std::vector<double>& hard_lengths() {
  static const std::vector<double> d = {1e-3, 0.1, 1.0, 10.0, 1e3};
  return d;
}

// Largest difference over every stored float (colour, alpha, indirect).
inline double max_difference(const PreintegrationTable& a, const PreintegrationTable& b) {
  double d = 0.0;
  for (std::size_t k = 0; k < a.rgba.size(); ++k) d = std::max(d, std::abs(double(a.rgba[k]) - b.rgba[k]));
  for (std::size_t k = 0; k < a.indirect.size(); ++k) d = std::max(d, std::abs(double(a.indirect[k]) - b.indirect[k]));
  return d;
}

// What every table must satisfy (DESIGN.md): finite, opacities in [0, 1], C <= alpha for colours
// <= 1, alpha symmetric in (s_front, s_back) bit for bit.
inline void expect_invariants(const PreintegrationTable& t, const std::string& what) {
  const std::size_t n = t.size;
  ASSERT_EQ(t.rgba.size(), 4 * n * n) << what;
  ASSERT_EQ(t.indirect.size(), 3 * n * n) << what;
  std::size_t bad = 0;
  for (std::size_t b = 0; b < n; ++b) {
    for (std::size_t f = 0; f < n; ++f) {
      const float* e = &t.rgba[4 * t.index(f, b)];
      const float* ind = &t.indirect[3 * t.index(f, b)];
      bool ok = std::isfinite(e[3]) && e[3] >= 0.0f && e[3] <= 1.0f && e[3] == t.rgba[4 * t.index(b, f) + 3];
      for (int c = 0; c < 3; ++c) {
        ok = ok && std::isfinite(e[c]) && e[c] >= 0.0f && e[c] <= e[3];
        ok = ok && std::isfinite(ind[c]) && ind[c] >= 0.0f && ind[c] <= 1.0f && ind[c] == t.indirect[3 * t.index(b, f) + c];
      }
      if (!ok && bad++ < 3) ADD_FAILURE() << what << ": entry (" << f << ", " << b << ") breaks an invariant";
    }
  }
  EXPECT_EQ(bad, 0u) << what;
}

}  // namespace tfwb::test
