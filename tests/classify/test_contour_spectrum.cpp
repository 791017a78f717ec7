// The contour spectrum against fields whose isosurfaces are known: spheres of a distance field
// (area 4 pi r^2), a box and a ramp (enclosed volume counted by hand), linear ramps (mean
// gradient a), and the bins it shares with the 1D histogram.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "classify/analysis/contour_spectrum.h"
#include "classify/analysis/gradient.h"
#include "classify/analysis/histogram.h"
#include "classify/analysis/volume_analysis.h"

using namespace tfwb;

namespace {

// f = radius_mm - |p - centre| (mm): the isosurface f = v is the sphere of radius radius_mm - v,
// and |grad f| = 1 per mm. The centre lies near the middle of the grid, off its planes of symmetry
// (by a fraction of a voxel along each axis), so that the voxels of a thin shell are not counted in
// the grid's symmetric clumps.
Volume distance_field(Dims dims, Vec3d spacing, double radius_mm) {
  Volume v(dims, ScalarType::F32, spacing);
  auto voxels = v.mutable_voxels<float>();
  std::size_t i = 0;
  for (std::size_t z = 0; z < dims[2]; ++z)
    for (std::size_t y = 0; y < dims[1]; ++y)
      for (std::size_t x = 0; x < dims[0]; ++x, ++i) {
        const double px = (static_cast<double>(x) - 0.5 * static_cast<double>(dims[0]) + 0.19) * spacing[0];
        const double py = (static_cast<double>(y) - 0.5 * static_cast<double>(dims[1]) + 0.37) * spacing[1];
        const double pz = (static_cast<double>(z) - 0.5 * static_cast<double>(dims[2]) + 0.11) * spacing[2];
        voxels[i] = static_cast<float>(radius_mm - std::sqrt(px * px + py * py + pz * pz));
      }
  return v;
}

ContourSpectrum spectrum_of(const Volume& v, std::size_t bins, const ValueWindow& window) {
  const GradientField g = GradientField::compute(v, GradientParts::MagnitudesOnly);
  return compute_contour_spectrum(v, g.magnitudes(), compute_histogram_1d(v, bins, window));
}

// area(v) = 4 pi r(v)^2 for the bins whose radius (at the bin's centre) lies in [r_min, r_max].
void expect_sphere_areas(const Volume& v, double radius_mm, double r_min, double r_max, std::size_t bins) {
  const ContourSpectrum s = spectrum_of(v, bins, {0.0, radius_mm});
  int checked = 0;
  for (std::size_t i = 0; i < s.bins(); ++i) {
    const double r = radius_mm - s.bin_centre(i);
    if (r < r_min || r > r_max) continue;
    const double expected = 4.0 * std::numbers::pi * r * r;
    EXPECT_NEAR(s.area_mm2[i], expected, 0.02 * expected) << "bin " << i << ", r = " << r << " mm";
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

}  // namespace

TEST(ContourSpectrum, SphereAreasAreFourPiRSquaredOnUnitSpacing) {
  // 64^3 voxels of 1 mm; radii from 6 voxels to 6 voxels inside the box's faces, bins of 1 mm.
  const Volume v = distance_field({64, 64, 64}, {1.0, 1.0, 1.0}, 32.0);
  expect_sphere_areas(v, 32.0, 6.0, 26.0, 32);
}

TEST(ContourSpectrum, SphereAreasAreFourPiRSquaredOnAnisotropicSpacing) {
  // 48 mm along every axis in voxels of 0.5, 0.75 and 1.2 mm: the areas are in mm^2, whatever the
  // voxels' shape. Radii from 6 to 20 mm (at least 5 of the largest voxels), bins of 1 mm.
  const Volume v = distance_field({96, 64, 40}, {0.5, 0.75, 1.2}, 24.0);
  expect_sphere_areas(v, 24.0, 6.0, 20.0, 24);
}

TEST(ContourSpectrum, EnclosedVolumeOfABoxIsExact) {
  // 1 inside a box of 10 x 6 x 4 voxels of 0.5 x 2 x 1.25 mm (5 x 12 x 5 mm = 300 mm^3), 0 outside.
  Volume v({20, 16, 12}, ScalarType::U8, {0.5, 2.0, 1.25});
  auto voxels = v.mutable_voxels<std::uint8_t>();
  std::size_t i = 0;
  for (std::size_t z = 0; z < 12; ++z)
    for (std::size_t y = 0; y < 16; ++y)
      for (std::size_t x = 0; x < 20; ++x, ++i) voxels[i] = (x >= 3 && x < 13 && y >= 5 && y < 11 && z >= 2 && z < 6);
  const double all_mm3 = 20 * 16 * 12 * 0.5 * 2.0 * 1.25;
  const ContourSpectrum s = spectrum_of(v, 4, {0.0, 1.0});
  EXPECT_DOUBLE_EQ(s.voxel_volume_mm3, 1.25);
  EXPECT_EQ(s.enclosed_volume_mm3[0], all_mm3);  // f >= 0: everything
  for (std::size_t b = 1; b < 4; ++b) EXPECT_EQ(s.enclosed_volume_mm3[b], 300.0) << "bin " << b;
  // A window that stops below the box's value: the box is above it, still inside f >= v.
  const ContourSpectrum narrow = spectrum_of(v, 5, {0.0, 0.5});
  EXPECT_EQ(narrow.histogram.above, 240u);
  EXPECT_EQ(narrow.enclosed_volume_mm3[0], all_mm3);
  for (std::size_t b = 1; b < 5; ++b) EXPECT_EQ(narrow.enclosed_volume_mm3[b], 300.0) << "bin " << b;
}

TEST(ContourSpectrum, EnclosedVolumeOfARampCountsThePlanesAtOrAbove) {
  // f = x (0..31) in 16 bits, voxels of 0.25 x 1 x 3 mm: f >= v holds on the planes x >= ceil(v).
  Volume v({32, 5, 3}, ScalarType::U16, {0.25, 1.0, 3.0});
  auto voxels = v.mutable_voxels<std::uint16_t>();
  for (std::size_t i = 0; i < voxels.size(); ++i) voxels[i] = static_cast<std::uint16_t>(i % 32);
  const ContourSpectrum s = spectrum_of(v, 8, {0.0, 32.0});  // bins of 4 values
  for (std::size_t b = 0; b < 8; ++b)
    EXPECT_EQ(s.enclosed_volume_mm3[b], static_cast<double>(32 - 4 * b) * 5 * 3 * 0.25 * 1.0 * 3.0) << "bin " << b;
}

TEST(ContourSpectrum, MeanGradientOfALinearRampIsItsSlopeAndEmptyBinsAreNaN) {
  // f = a x_mm with a = 2.5 per mm and x voxels of 0.8 mm (every difference, the borders' too, is
  // exact for a linear f). The window runs past the data, so its top bins are empty.
  const double a = 2.5;
  Volume v({40, 6, 7}, ScalarType::F32, {0.8, 1.5, 0.6});
  auto voxels = v.mutable_voxels<float>();
  for (std::size_t i = 0; i < voxels.size(); ++i) voxels[i] = static_cast<float>(a * 0.8 * static_cast<double>(i % 40));
  const double top = a * 0.8 * 39;  // 78
  const ContourSpectrum s = spectrum_of(v, 25, {0.0, 100.0});
  int occupied = 0, empty = 0;
  for (std::size_t b = 0; b < s.bins(); ++b) {
    if (s.histogram.counts[b] > 0) {
      EXPECT_NEAR(s.mean_gradient[b], a, 1e-5) << "bin " << b;
      ++occupied;
    } else {
      EXPECT_GT(s.bin_lo(b), top - 4.0);
      EXPECT_TRUE(std::isnan(s.mean_gradient[b])) << "bin " << b;
      EXPECT_EQ(s.area_mm2[b], 0.0) << "bin " << b;
      ++empty;
    }
  }
  EXPECT_EQ(occupied, 20);
  EXPECT_EQ(empty, 5);
  // Each occupied bin (4 wide) holds two planes x = const (f = 2 x), and a plane's area is the
  // 6 x 7 voxels of 1.5 x 0.6 mm: 37.8 mm^2.
  for (std::size_t b = 0; b < 20; ++b) EXPECT_NEAR(s.area_mm2[b], 6 * 1.5 * 7 * 0.6, 1e-4) << "bin " << b;
}

TEST(ContourSpectrum, SharesTheHistogramsBinsAndLeavesOutNonFiniteGradients) {
  Volume v({9, 8, 7}, ScalarType::F32);
  auto voxels = v.mutable_voxels<float>();
  for (std::size_t i = 0; i < voxels.size(); ++i) voxels[i] = static_cast<float>((i * 37) % 101) * 0.5f - 3.0f;
  voxels[200] = std::numeric_limits<float>::quiet_NaN();
  const GradientField g = GradientField::compute(v, GradientParts::MagnitudesOnly);
  const Histogram1D h = compute_histogram_1d(v, 17, {0.0, 40.0});
  const ContourSpectrum s = compute_contour_spectrum(v, g.magnitudes(), h);
  ASSERT_EQ(s.bins(), 17u);
  EXPECT_EQ(s.histogram.counts, h.counts);
  // The mean of the finite magnitudes per bin, summed here voxel by voxel through the histogram's rule.
  std::vector<double> sum(17, 0.0), n(17, 0.0);
  std::size_t nonfinite = 0;
  for (std::size_t i = 0; i < v.voxel_count(); ++i) {
    const double value = v.value(i);
    if (!(value >= 0.0 && value <= 40.0)) continue;
    const std::size_t bin = std::min<std::size_t>(static_cast<std::size_t>(value * 17 / 40.0), 16);
    if (!std::isfinite(g.magnitudes()[i])) {
      ++nonfinite;
      continue;
    }
    sum[bin] += g.magnitudes()[i];
    n[bin] += 1.0;
  }
  EXPECT_GT(nonfinite, 0u);
  EXPECT_EQ(s.nonfinite_gradient, nonfinite);
  for (std::size_t b = 0; b < 17; ++b) {
    if (n[b] == 0) continue;
    EXPECT_NEAR(s.mean_gradient[b], sum[b] / n[b], 1e-9 * sum[b] / n[b]) << "bin " << b;
    EXPECT_NEAR(s.area_mm2[b], sum[b] / (40.0 / 17), 1e-9 * sum[b]) << "bin " << b;
  }
}

TEST(ContourSpectrum, ADegenerateWindowHasNoAreaAndMismatchedInputsAreRefused) {
  Volume constant({4, 4, 4}, ScalarType::U8);
  const ContourSpectrum s = spectrum_of(constant, 3, {0.0, 0.0});
  EXPECT_TRUE(std::isnan(s.area_mm2[0]));
  EXPECT_EQ(s.mean_gradient[0], 0.0);
  EXPECT_EQ(s.enclosed_volume_mm3[0], 64.0);

  const GradientField g = GradientField::compute(constant, GradientParts::MagnitudesOnly);
  const Histogram1D h = compute_histogram_1d(constant, 3, {0.0, 1.0});
  const std::vector<float> short_magnitudes(10, 0.0f);
  try {
    compute_contour_spectrum(constant, short_magnitudes, h);
    ADD_FAILURE() << "a span of 10 magnitudes for 64 voxels was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("10 gradient magnitudes for 64 voxels"), std::string::npos) << e.what();
  }
  const Histogram1D other = compute_histogram_1d(Volume({2, 2, 2}, ScalarType::U8), 3, {0.0, 1.0});
  try {
    compute_contour_spectrum(constant, g.magnitudes(), other);
    ADD_FAILURE() << "the histogram of another volume was taken";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("counts 8 voxels of a volume of 64"), std::string::npos) << e.what();
  }
}

TEST(ContourSpectrum, VolumeAnalysisComputesItOnceFromTheMagnitudesItKeeps) {
  VolumeAnalysis analysis(distance_field({16, 16, 16}, {1.0, 1.0, 1.0}, 8.0));
  analysis.gradient_magnitudes();  // held: the spectra and the 2D histogram read them
  const ContourSpectrum& a = analysis.contour_spectrum({.bins = 32, .window = ValueWindow{0.0, 8.0}});
  const ContourSpectrum& b = analysis.contour_spectrum({.bins = 32, .window = ValueWindow{0.0, 8.0}});
  EXPECT_EQ(&a, &b);
  analysis.histogram_2d({.value_bins = 32});
  analysis.contour_spectrum({.bins = 16});  // the default window: another spectrum
  auto counts = analysis.compute_counts();
  EXPECT_EQ(counts.contour_spectrum, 2);
  EXPECT_EQ(counts.gradient_magnitudes, 1);
  EXPECT_EQ(counts.gradient, 0);
  EXPECT_EQ(counts.histogram_1d, 2);
  analysis.release_gradient_data();
  EXPECT_EQ(&analysis.contour_spectrum({.bins = 32, .window = ValueWindow{0.0, 8.0}}), &a);
  EXPECT_EQ(analysis.compute_counts().contour_spectrum, 2);
  EXPECT_EQ(a.histogram.counts, analysis.histogram_1d({.bins = 32, .window = ValueWindow{0.0, 8.0}}).counts);
}

TEST(ContourSpectrum, CsvHasItsHeaderOneRowPerBinAndWritesNanForUndefinedValues) {
  Volume v({8, 1, 1}, ScalarType::U8, {2.0, 1.0, 1.0});
  auto voxels = v.mutable_voxels<std::uint8_t>();
  for (std::size_t i = 0; i < 8; ++i) voxels[i] = static_cast<std::uint8_t>(i < 4 ? 0 : 8);
  const ContourSpectrum s = spectrum_of(v, 4, {0.0, 8.0});
  // |grad f| (per mm, voxels 2 mm apart): 0 0 0 2 2 0 0 0; bins [0,2) [2,4) [4,6) [6,8]; voxels of
  // 2 mm^3, so each occupied bin has area 2 * 2 / 2 = 2 mm^2 (the step of 8 across 1 mm^2 is
  // the integral of the area over v: 2 mm^2 * 2 + 2 mm^2 * 2 = 8 * 1 mm^2).
  EXPECT_EQ(contour_spectrum_csv(s),
            "bin_lo,bin_hi,value_centre,count,area_mm2,enclosed_volume_mm3,mean_gradient\n"
            "0,2,1,4,2,16,0.5\n"
            "2,4,3,0,0,8,nan\n"
            "4,6,5,0,0,8,nan\n"
            "6,8,7,4,2,8,0.5\n");
}

TEST(ContourSpectrum, CurvesAreNormalizedToTheirOwnMaximum) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> values{0.0, 2.0, nan, 8.0, 4.0};
  const std::vector<float> n = normalized_curve(values);
  EXPECT_EQ(n[0], 0.0f);
  EXPECT_EQ(n[1], 0.25f);
  EXPECT_TRUE(std::isnan(n[2]));
  EXPECT_EQ(n[3], 1.0f);
  EXPECT_EQ(n[4], 0.5f);
  const std::vector<float> zeros = normalized_curve(std::vector<double>{0.0, 0.0, nan});
  EXPECT_EQ(zeros[0], 0.0f);
  EXPECT_EQ(zeros[1], 0.0f);
  EXPECT_TRUE(std::isnan(zeros[2]));
}
