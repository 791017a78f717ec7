#pragma once
// Materials and the boundaries between them, read off the 2D histogram over (s, g) (value
// through the window, gradient magnitude / g_max; histogram.h).
//
// Materials: a material's interior is homogeneous, so its voxels sit at low g. The value
// histogram of the voxels with g below `low_gradient` (the lowest part of the g range), smoothed
// by a Gaussian of `smoothing_bins`, has a peak per material. A local maximum is one when its
// prominence (its height above the higher of the two lowest points between it and the nearest
// higher peak on either side, or the histogram's end) is at least `min_prominence` of its height
// and well above counting noise (3 sqrt(height)), and the peak holds at least
// `min_material_fraction` of the low-g voxels. Its value s is the mean of the unsmoothed counts
// between the half-prominence crossings, its spread the standard deviation of those counts.
// The `max_materials` most prominent (by prominence times mass) are kept, ordered by s.
//
// Boundaries: across a boundary between materials a < b blurred by a Gaussian, f is an erf step
// and |grad f| a Gaussian of the distance, so with t = (s - s_a) / (s_b - s_a) the voxels lie on
// the arch
//   g(s) = g_top exp(-z^2 / 2),  z = Phi^-1(t)        (Phi: the normal CDF; clamped at g = 1)
// peaking at the midpoint. The arch is tested over the value columns with t in [0.1, 0.9],
// split into `arch_segments` runs. In each column the band of half width 1 + 0.06 g_c bins
// around g_c = g(s) is compared with the two bands of the same width just below and above it:
// the emptier of the two is the mass expected there by chance (the other may hold a neighbouring
// arch). A segment holds a ridge when its band has at least twice that, clearly more than
// counting noise (3 sqrt), at least 0.35 of the segments' mean band (a real arch is populated
// along all of its length; voxels per value bin grow only as 1 / g toward its feet) and at least
// 5e-5 of the binned voxels. g_top is scanned in gradient bins from `low_gradient` (an arch
// lower than that cannot be told from the material interiors) up to 1.25 (g_max is the 99.9th
// percentile, so no arch tops much above 1).
// Pairs that do not touch (air and bone with tissue between) must fail: their arch follows the
// real arches of their neighbours over part of its length, and where it passes low over a
// middle material's peak the counts fall with g (no ridge). So the pairs are taken strongest
// first (most ridge segments, then most ridge mass: band minus chance over all columns), each
// fitted again with the segments where its band meets an arch accepted before it left out
// (explained by that arch): the g_top with the largest margin of ridge segments over the share
// `min_ridge_segments` / `arch_segments` of the open ones wins, at least half of the segments
// must be open, and the boundary is present when the margin is not negative.
#include <cstddef>
#include <string>
#include <vector>

#include "classify/analysis/histogram.h"
#include "classify/analysis/volume_analysis.h"

namespace tfwb {

struct SuggestOptions {
  std::size_t max_materials = 6;   // 1..32
  std::size_t value_bins = 256;    // of the 2D histogram (2..kMaxHistogram2DBins)
  std::size_t gradient_bins = 128;
  double low_gradient = 0.1;       // g below which voxels count as material interiors, (0, 1)
  double smoothing_bins = 1.0;     // sigma of the value histogram's smoothing
  double min_prominence = 0.5;     // of the peak's height
  double min_material_fraction = 5e-4;  // of the low-g voxels
  std::size_t arch_segments = 8;
  std::size_t min_ridge_segments = 7;
};
// "" when the options are usable, else a sentence naming the bad one.
std::string suggest_options_problem(const SuggestOptions& options);

struct SuggestedMaterial {
  double s = 0.0;        // mean value in [0, 1]
  double spread_s = 0.0;  // standard deviation in s
  double value = 0.0;    // s in data units (through the window)
  double voxels = 0.0;   // low-g voxels in the peak
  double prominence = 0.0;  // of the smoothed peak, in voxels per bin
};

struct SuggestedBoundary {
  std::size_t a = 0, b = 0;  // indices into the materials, a < b (so s_a < s_b)
  double apex_s = 0.0;       // the arch's midpoint (s_a + s_b) / 2
  double top_g = 0.0;        // the arch's top g_top (may exceed 1: then clamped in the histogram)
  std::size_t ridge_segments = 0;  // of the open arch segments (see fit_arch) that hold a ridge
  std::size_t open_segments = 0;
};

struct MaterialSuggestion {
  ValueWindow window;
  double gradient_max = 0.0;
  double low_gradient_voxels = 0.0;
  std::vector<SuggestedMaterial> materials;  // by s
  std::vector<SuggestedBoundary> boundaries; // by (a, b)
  // The material with the lowest value when it also has the most low-g voxels (air, background):
  // the index, or materials.size() when there is none such.
  std::size_t background = 0;
};

// Throws std::invalid_argument for options with a problem (suggest_options_problem).
MaterialSuggestion suggest_materials(const Histogram2D& histogram, const SuggestOptions& options = {});
// Over the 2D histogram of `window` (default: the volume's min..max) with the analysis' g_max.
MaterialSuggestion suggest_materials(VolumeAnalysis& analysis, const SuggestOptions& options = {},
                                     const std::optional<ValueWindow>& window = std::nullopt);

// The pieces, for tests.
// Materials of a value histogram of low-g voxels (counts per value bin over [0, 1]).
std::vector<SuggestedMaterial> find_material_peaks(const std::vector<double>& counts, const SuggestOptions& options);
// The arch's g / g_top at t in (0, 1): exp(-Phi^-1(t)^2 / 2).
double arch_shape(double t);
// The arch between two materials when the histogram holds it (ridge_segments >= the minimum).
// `accepted`: arches already taken; segments where the band meets one are not counted (their
// counts are explained by it).
struct ArchCurve {
  double s_a = 0.0, s_b = 0.0, top_g = 0.0;
};
struct ArchFit {
  double top_g = 0.0;
  std::size_t ridge_segments = 0, open_segments = 0;
  double score = 0.0;  // ridge mass
  bool present = false;
};
ArchFit fit_arch(const Histogram2D& histogram, double s_a, double s_b, const SuggestOptions& options,
                 const std::vector<ArchCurve>& accepted = {});

}  // namespace tfwb
