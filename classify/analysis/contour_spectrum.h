#pragma once
// The contour spectrum (Bajaj, Pascucci and Schikore, "The Contour Spectrum", IEEE Visualization
// 1997): for every value bin of the 1D histogram, where the isosurfaces f = v are. Same bins and
// window as the 1D histogram (histogram.h); bin i holds v_i <= f < v_i + w, w = (hi - lo) / N.
//
// area(v), mm^2: the area of the isosurface f = v. By the coarea formula, for any weight phi,
//   integral over the volume of phi(f) |grad f| dV = integral over v of phi(v) area(v) dv,
// so with phi the bin's indicator divided by w, the mean of area(v) over the bin is
//   area_i = (sum over the voxels of bin i of |grad f|) * voxel volume / w,
// |grad f| in data units per mm (GradientField, spacing-aware), the voxel volume h_x h_y h_z in
// mm^3. Voxels whose |grad f| is not finite (next to non-finite values) add nothing. A
// degenerate window (hi == lo, w = 0) has no area: NaN in every bin.
// enclosed_volume(v_i), mm^3: the volume where f >= v_i (the inside of a bright object), the
// cumulative histogram from the top times the voxel volume: (voxels of bins i..N-1 + voxels
// above the window) * h_x h_y h_z. It counts whole voxels, so it is exact for a volume that is
// 1 inside an axis-aligned box of voxels and 0 outside.
// mean_gradient_i, data units per mm: the mean |grad f| of the voxels of bin i (those with a
// finite |grad f|); NaN for a bin without any.
#include <cstddef>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "classify/analysis/histogram.h"
#include "classify/analysis/magnitude_source.h"
#include "classify/volume.h"

namespace tfwb {

struct ContourSpectrum {
  Histogram1D histogram;  // the bins, window and counts the spectrum is over
  double voxel_volume_mm3 = 0.0;
  std::vector<double> area_mm2;             // per bin
  std::vector<double> enclosed_volume_mm3;  // per bin: where f >= bin_lo(i)
  std::vector<double> mean_gradient;        // per bin, data units per mm; NaN where no voxel
  std::size_t nonfinite_gradient = 0;       // binned voxels whose |grad f| is not finite

  std::size_t bins() const { return histogram.bins(); }
  double bin_lo(std::size_t i) const { return histogram.bin_lo(i); }
  double bin_hi(std::size_t i) const { return histogram.bin_hi(i); }
  double bin_centre(std::size_t i) const { return 0.5 * (bin_lo(i) + bin_hi(i)); }
};

// `gradient_magnitudes`: |grad f| per voxel (GradientField::magnitudes, VolumeAnalysis keeps
// them, or computed from the volume as read); `histogram`: the volume's 1D histogram (compute_histogram_1d), whose bins and window the
// spectrum takes. Throws std::invalid_argument when the span's size is not the voxel count or
// the histogram's counts are not the volume's (its total differs from the voxel count).
ContourSpectrum compute_contour_spectrum(const Volume& volume, const MagnitudeSource& gradient_magnitudes,
                                         const Histogram1D& histogram);

// Each curve divided by its own largest finite value, for drawing: in [0, 1], NaN stays NaN;
// all zeros (or no finite value) when the largest is not positive.
std::vector<float> normalized_curve(std::span<const double> values);

// CSV, one header line and one line per bin, numbers written to round-trip:
//   bin_lo,bin_hi,value_centre,count,area_mm2,enclosed_volume_mm3,mean_gradient
// An undefined value (the mean gradient of an empty bin, the area of a degenerate window) is
// written as nan, which strtod, numpy and pandas read as NaN.
std::string contour_spectrum_csv(const ContourSpectrum& spectrum);
// Atomically; throws tfwb::Error naming the file.
void write_contour_spectrum_csv(const std::filesystem::path& path, const ContourSpectrum& spectrum);

}  // namespace tfwb
