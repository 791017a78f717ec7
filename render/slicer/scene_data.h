#pragma once
// The sampled fields both renderers read, in the exact form the GL textures hold, so the slice
// renderer and the CPU reference see the same numbers:
//   ScalarField    s in [0, 1] per voxel (the volume through its value window); for integer
//                  volumes often exactly k / levels, which the textures store in 16 bits
//   GradientVolume per voxel grad f / g_max (physical units, shortened to length 1 where longer)
//                  and g = min(|grad f| / g_max, 1), as 16-bit snorm (k / 32767)
//   PreintegrationTexture  pre-integrated (C, alpha) per (s_front, s_back) for one slab length
// Voxel centres sit at (i + 1/2) spacing inside the box [0, dims * spacing]; world space centres
// that box at the origin, and sampling clamps to the outermost voxel centres (GL_CLAMP_TO_EDGE).
#include <glm/glm.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "classify/analysis/gradient.h"
#include "classify/large_array.h"
#include "classify/preintegration/preintegration_2d.h"
#include "classify/preintegration/preintegration_integrals.h"
#include "classify/preintegration/preintegration_table.h"
#include "classify/tf/tf_table.h"
#include "classify/volume.h"

namespace tfwb {

struct ScalarField {
  Dims dims{};
  glm::dvec3 spacing_mm{1.0};
  // The samples, x fastest, when the field owns them (from_volume, tests); empty for a view.
  std::vector<float> s;
  // When > 0, every s is k / levels for a whole k in [0, levels] (to float rounding): an
  // integer volume through a window of a whole number <= 65535 of its steps. The slice renderer
  // then stores k in a 16-bit texture, which is exact and cheaper to sample than float; 0 makes
  // no such claim (a float texture).
  int levels = 0;
  // A view (view_of): the samples are computed from this volume through `view_window` whenever
  // they are read, so the field costs no memory of its own. Null when `s` holds them.
  const Volume* view_source = nullptr;
  ValueWindow view_window{};

  // s = window.normalize(value) per voxel (a NaN voxel is empty space: s = 0), `levels` set when
  // the volume's type, value mapping and window allow it. from_volume keeps the samples (4 bytes
  // per voxel); view_of computes the same numbers when read, and `volume` must outlive it.
  static ScalarField from_volume(const Volume& volume, const ValueWindow& window);
  static ScalarField view_of(const Volume& volume, const ValueWindow& window);
  // The B-spline coefficients of this field's samples (classify/analysis/bspline_prefilter.h):
  // a field of the same dims and spacing owning them (4 bytes per voxel).
  ScalarField bspline_coefficients() const;

  std::size_t size() const { return dims[0] * dims[1] * dims[2]; }
  // Samples first .. first + count - 1 into `out`, from `s` or from the viewed volume; the same
  // numbers either way.
  void read(std::size_t first, std::size_t count, float* out) const;
  // Every sample for random access: `s` itself, or (a view) `storage` filled with them.
  std::span<const float> samples(std::vector<float>& storage) const;

  glm::dvec3 extent_mm() const {
    return {dims[0] * spacing_mm.x, dims[1] * spacing_mm.y, dims[2] * spacing_mm.z};
  }
  double min_spacing_mm() const;
};

struct GradientVolume {
  Dims dims{};
  double g_max = 1.0;  // data units per mm that map to g = 1
  // (n, g) per voxel as the RGBA16_SNORM texture holds them, each component k / 32767 for the
  // stored k: g = min(|grad f| / g_max, 1) and n = grad f / g_max, shortened to length 1 where it
  // is longer (the direction, all that shading reads, is kept; no component leaves [-1, 1]).
  // 8 bytes per voxel (a float texel took 16).
  LargeArray<std::array<std::int16_t, 4>> texels;

  static constexpr double kSnormStep = 1.0 / 32767.0;  // a stored step
  // The stored k of a component in [-1, 1] (rounded to the nearest step).
  // Halves away from zero, as std::lround, without its library call (a fifth of the texels'
  // cost): x - trunc(x) is exact in float.
  static std::int16_t snorm16(float value) {
    const float x = value * 32767.f;
    const float whole = std::trunc(x);
    return static_cast<std::int16_t>(std::abs(x - whole) >= 0.5f ? whole + std::copysign(1.f, x) : whole);
  }
  // g of voxel i.
  float g(std::size_t i) const { return static_cast<float>(texels[i][3] * kSnormStep); }

  // Throws std::invalid_argument when g_max is not positive or the sizes disagree.
  static GradientVolume from_vectors(const Dims& dims, std::span<const std::array<float, 3>> gradients, double g_max);
  // The same texels straight from the volume's gradient (for_each_gradient_row), without the
  // full-size field of vectors (12 bytes per voxel) in between.
  static GradientVolume from_volume(const Volume& volume, double g_max, const std::function<void(double)>& progress = {});
  static GradientVolume from_field(const GradientField& field, double g_max) {
    return from_vectors(field.dims(), field.vectors(), g_max);
  }
  // The texels of rows [row_begin, row_end) of the volume (row = y + ny z; whole slices for a
  // slab) into out[0 .. (row_end - row_begin) nx): what from_volume holds there, for a texture
  // filled slab by slab with no CPU copy of the whole. Throws as from_volume.
  static void rows_of(const Volume& volume, double g_max, std::size_t row_begin, std::size_t row_end,
                      std::array<std::int16_t, 4>* out);
};

// Gradients the shaders compute from the scalar texture instead of reading a gradient texture
// (render/slicer/shaders/slice/sampling.glsl gradient_at): per axis the central difference of the
// trilinear field at +-1 voxel (clamped to the edge voxels as the texture is), in data units per
// mm, over g_max, shortened to length 1 where longer, g its length clamped to 1. Inside the
// volume the same as the gradient texture's trilinear value up to its 16-bit steps and its
// per-voxel shortening; at the outermost voxels half the texture's one-sided difference; where
// the value window clips the data (s held at 0 or 1) the clipped field's gradient. No memory per
// voxel: the CPU reference samples the field the same way (render/reference).
struct ShaderGradients {
  double g_max = 1.0;       // data units per mm that map to g = 1
  double data_per_s = 1.0;  // data units per unit of s: the value window's width (0 for an empty window)

  // The factor per axis that turns a difference of s at +-1 voxel into grad f / g_max.
  glm::dvec3 factor(const glm::dvec3& spacing_mm) const { return data_per_s / (2.0 * g_max * spacing_mm); }
  static ShaderGradients for_window(double g_max, const ValueWindow& window) {
    return {g_max, window.hi > window.lo ? window.hi - window.lo : 0.0};
  }
};

// Pre-integrated slabs of one length (classify/preintegration/preintegration_table.h), or the integrals the
// renderer evaluates each slab from (`integrals`, classify/preintegration/preintegration_integrals.h). A table:
// entry (i_front, i_back,
// j_gradient) at rgba[4 (i_front + size (i_back + size j_gradient))], s_i = i / (size - 1) as in
// TfTable1D, g_j = j / (gradient_bins - 1); colour associated (premultiplied), alpha for the slab.
// gradient_bins == 1 for a 1D TF (a 2D texture), > 1 for a 2D TF (a 3D texture, one table per
// gradient node, classify/preintegration/preintegration_2d.h).
struct PreintegrationTexture {
  std::size_t size = 0;
  std::size_t gradient_bins = 1;
  double segment_length_mm = 1.0;
  std::vector<float> rgba;
  // A table's slab optical depths D int tau, one per entry in rgba's order: what alpha is
  // 1 - exp(-) of, also where alpha rounds to 1 (float does above 16.6), so that a slab of
  // another length gets exactly its opacity. Empty: taken from alpha (clamped to 1 - 1e-6).
  std::vector<float> depth;
  // Same layout: the slab's indirect opacity R, G, B and its opacity as A (the light pass of
  // translucent lighting reads it); empty unless asked for.
  std::vector<float> indirect_rgba;
  // Integrals instead of a table: `size` nodes along s by `gradient_bins` rows (1 for a 1D TF),
  // rgba (T, K) and indirect_rgba (T of the indirect channels) in a 2D texture's layout, for
  // slabs of any length (segment_length_mm 0) of a TF whose l0 is l0_mm.
  bool integrals = false;
  double l0_mm = 0.0;

  static PreintegrationTexture from_table(const PreintegrationTable& table, bool with_indirect = false);
  static PreintegrationTexture from_integrals(const PreintegrationIntegrals& integrals);
  // The same in `recycled`'s memory: no fresh pages for the copy.
  static PreintegrationTexture from_integrals(const PreintegrationIntegrals& integrals, PreintegrationTexture&& recycled);
  static PreintegrationTexture from_table(const PreintegrationTable3D& table, bool with_indirect = false);
  // The same in `recycled`'s memory (a texture no longer needed): a 2D TF's table is 128 MiB per
  // channel set, and filling pages already mapped saves most of the copy's cost.
  static PreintegrationTexture from_table(const PreintegrationTable3D& table, bool with_indirect,
                                          PreintegrationTexture&& recycled);
};

// What one image samples. `volume` is required; the rest as scene_needs() says. Exactly one of
// tf_1d, tf_2d is set. `y_axis` (a multivariate 2D TF, classify/analysis/y_axis.h): y per voxel,
// a second volume through its y range in the field's form; when set, a 2D TF is looked up at
// (s, y) instead of (s, g), while shading keeps the gradients and their g. Where a mode needs gradients, `gradients` (the texture's texels) or
// `shader_gradients` (computed from the scalar field); the texels win where both are set.
struct SceneData {
  const ScalarField* volume = nullptr;
  const GradientVolume* gradients = nullptr;
  const ShaderGradients* shader_gradients = nullptr;
  const ScalarField* y_axis = nullptr;
  const TfTable1D* tf_1d = nullptr;
  const TfTable2D* tf_2d = nullptr;
  const PreintegrationTexture* preintegration = nullptr;
  // The B-spline filter's coefficients (classify/analysis/bspline_prefilter.h) of `volume`'s s,
  // in units of s (owned samples, no levels): what a frame with FrameSettings::filter bspline
  // samples instead of the volume.
  const ScalarField* bspline_coefficients = nullptr;

  bool has_gradients() const { return gradients || shader_gradients; }
  // g_max of whichever gradients the scene has; `otherwise` without any.
  double gradient_max(double otherwise) const {
    return gradients ? gradients->g_max : shader_gradients ? shader_gradients->g_max : otherwise;
  }
};

}  // namespace tfwb
