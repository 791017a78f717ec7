#pragma once
// Volume probing (seed 17.2, Fig. 17.5): sample one ray through a volume and report, per
// sample, where it is and where it falls in the TF domain (s, g); find the first feature the
// ray meets so that dual-domain interaction can place a widget on it.
//
// Coordinates are PHYSICAL (mm, the volume's frame): voxel (i, j, k) has its centre at
// origin_mm + (i, j, k) * spacing_mm. The volume's box is the union of its voxel cells,
// [origin - spacing/2, origin + (dims - 1/2) spacing], the box a texture-based renderer
// draws; reconstruction clamps to the edge voxels (GL's CLAMP_TO_EDGE) inside the outer
// half cells.
#include <cstddef>
#include <optional>
#include <span>
#include <vector>

#include "classify/analysis/gradient.h"
#include "classify/analysis/magnitude_source.h"
#include "classify/volume.h"

namespace tfwb {

struct ProbeRay {
  Vec3d origin_mm{0.0, 0.0, 0.0};
  Vec3d direction{0.0, 0.0, 1.0};  // any non-zero length; normalized by the probe
};

struct ProbeOptions {
  double step_mm = 0.0;  // distance between samples; <= 0: half the smallest voxel spacing
  // A boundary is a local maximum of g with g >= max(boundary_relative * (max g along the ray),
  // min_boundary_g); g is normalized by g_max, so min_boundary_g is relative to g_max.
  double boundary_relative = 0.5;
  double min_boundary_g = 0.05;
  // Where the ray meets no boundary: a material change is the first sample whose s differs
  // from the s where the ray entered by more than this.
  double material_delta_s = 0.05;
  std::size_t max_samples = 1u << 20;  // guard against a tiny step through a huge box
};

struct ProbeSample {
  double t_mm = 0.0;     // distance from the ray origin along the normalized direction
  Vec3d position_mm{};   // origin + t * direction
  double value = 0.0;    // trilinear data value (NaN where a corner voxel is NaN)
  float s = 0.f;         // value through the window, in [0, 1]
  float g = 0.f;         // trilinear gradient magnitude / g_max, clamped to [0, 1]
};

enum class FeatureKind { None, Boundary, Material };

// A run [begin, end) of samples making up one feature, its centre sample `index` and its
// place (s, g) in the TF domain.
// Boundary: the first local maximum of g at or above the threshold; the run extends from it
// while g stays >= half the peak and keeps falling (a neighbouring boundary behind a valley is
// not merged in). (s, g): the peak, refined between samples by a parabola; for a blurred step
// edge that s is the mid value between the two materials.
// Material: the low-g stretch (g < a quarter of the boundary's peak) right behind the first
// boundary, or, where the ray met no boundary, the stretch after the first change of s where s
// has settled (within material_delta_s). (s, g): the run's mean; index its middle.
struct ProbeFeature {
  FeatureKind kind = FeatureKind::None;
  std::size_t index = 0;
  std::size_t begin = 0;
  std::size_t end = 0;
  float s = 0.f;
  float g = 0.f;
  bool found() const { return kind != FeatureKind::None; }
};

struct ProbeResult {
  std::vector<ProbeSample> samples;  // front to back, empty when the ray misses the box
  double g_peak = 0.0;               // max normalized g along the ray
  ProbeFeature boundary;             // the first significant boundary, if any
  ProbeFeature material;             // the material behind it (or the first material change)
  // The first feature the ray meets: the first boundary's centre, else the first sample whose
  // s differs from the entry s by more than material_delta_s.
  std::optional<std::size_t> first_feature;
};

// Samples `ray` from where it enters the box to where it leaves it (from the origin on if the
// origin lies inside), every options.step_mm. `gradient_magnitudes` gives |grad f| per voxel
// (GradientField::magnitudes() in voxel order, or computed from the volume where a sample reads
// it), normalized by g_max (<= 0: g is 0 everywhere).
// Throws std::invalid_argument for a zero or non-finite direction or origin, a non-finite step,
// or magnitudes that do not match the volume's voxel count.
ProbeResult probe_ray(const Volume& volume, const ValueWindow& window, const MagnitudeSource& gradient_magnitudes,
                      double g_max, const ProbeRay& ray, const ProbeOptions& options = {});

inline ProbeResult probe_ray(const Volume& volume, const ValueWindow& window, const GradientField& gradient,
                             double g_max, const ProbeRay& ray, const ProbeOptions& options = {}) {
  return probe_ray(volume, window, gradient.magnitudes(), g_max, ray, options);
}

// A multivariate 2D TF's y (classify/analysis/y_axis.h) at each of `result`'s samples: `y` per
// voxel of `volume`'s grid (normalized_y), trilinear at the sample's position as g is, NaN where
// that reads a NaN y. Throws std::invalid_argument when `y` does not match the voxel count.
std::vector<float> probe_y(const Volume& volume, std::span<const float> y, const ProbeResult& result);

// The [t_enter, t_exit] range (mm along the normalized direction) where the ray is inside the
// volume's box, clipped to t >= 0; nullopt when it misses.
std::optional<std::pair<double, double>> clip_ray_to_box(const Volume& volume, const ProbeRay& ray);

}  // namespace tfwb
