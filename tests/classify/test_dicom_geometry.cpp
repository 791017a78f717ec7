// The geometry of a DICOM series without files: slices ordered along their normal whatever order
// they come in, the spacing from their positions, gantry tilt and uneven gaps found and
// resampled, repeated and mixed slices refused. The resampler is checked against a linear field,
// which linear interpolation reproduces exactly, at every grid voxel's own patient position.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "classify/io/dicom_geometry.h"
#include "support/expect_error.h"

using namespace tfwb;
using tfwb::test::expect_error;

namespace {

std::vector<std::string> names_for(std::size_t n) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < n; ++i) names.push_back("IM" + std::to_string(i));
  return names;
}

// Axial slices at the given z positions, 0.5 x 0.7 mm pixels.
std::vector<DicomSliceGeometry> axial(const std::vector<double>& z) {
  std::vector<DicomSliceGeometry> out;
  for (double position : z) out.push_back({{-10.0, 20.0, position}, {1, 0, 0}, {0, 1, 0}, 0.5, 0.7});
  return out;
}

bool has_note(const DicomGrid& grid, const std::string& part) {
  for (const std::string& note : grid.notes)
    if (note.find(part) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST(DicomGeometry, SlicesAreOrderedByTheirPositionAlongTheNormalNotByTheirOrderGiven) {
  const DicomGrid grid = plan_dicom_grid(axial({7.5, 0.0, 5.0, 2.5}), names_for(4), "series");
  EXPECT_EQ(grid.order, (std::vector<std::size_t>{1, 3, 2, 0}));
  EXPECT_FALSE(grid.resample);
  EXPECT_EQ(grid.slices, 4u);
  EXPECT_DOUBLE_EQ(grid.spacing[0], 0.5);
  EXPECT_DOUBLE_EQ(grid.spacing[1], 0.7);
  EXPECT_DOUBLE_EQ(grid.spacing[2], 2.5);  // from the positions, whatever SliceThickness says
  EXPECT_EQ(grid.origin, (Vec3d{-10.0, 20.0, 0.0}));
  EXPECT_EQ(grid.axes[2], (Vec3d{0, 0, 1}));
}

TEST(DicomGeometry, AFeetFirstNormalSortsTheOtherWay) {
  // Row x column points to -z (row along x, column along -y): ascending depth is descending z.
  std::vector<DicomSliceGeometry> slices = axial({0.0, 3.0, 6.0});
  for (DicomSliceGeometry& s : slices) s.column = {0, -1, 0};
  const DicomGrid grid = plan_dicom_grid(slices, names_for(3), "series");
  EXPECT_EQ(grid.order, (std::vector<std::size_t>{2, 1, 0}));
  EXPECT_EQ(grid.axes[2], (Vec3d{0, 0, -1}));
  EXPECT_DOUBLE_EQ(grid.spacing[2], 3.0);
}

TEST(DicomGeometry, RepeatedAndMixedSlicesAreRefusedNamingTheFiles) {
  expect_error([] { plan_dicom_grid(axial({0.0, 2.0, 2.0}), names_for(3), "series"); }, "series", {},
               "IM1 and IM2 lie at the same position");
  std::vector<DicomSliceGeometry> mixed = axial({0.0, 2.0, 4.0});
  mixed[2].row = {0, 1, 0}, mixed[2].column = {0, 0, 1};
  expect_error([&] { plan_dicom_grid(mixed, names_for(3), "series"); }, "series", {}, "different orientations (IM0 and IM2)");
  std::vector<DicomSliceGeometry> spacing = axial({0.0, 2.0});
  spacing[1].spacing_x = 0.6;
  expect_error([&] { plan_dicom_grid(spacing, names_for(2), "series"); }, "series", {}, "different pixel spacings");
  std::vector<DicomSliceGeometry> skew = axial({0.0, 2.0});
  skew[0].column = {0.3, 1, 0};
  expect_error([&] { plan_dicom_grid(skew, names_for(2), "series"); }, "IM0", tfwb::test::position_is("ImageOrientationPatient"),
               "not perpendicular unit vectors");
  expect_error([] { plan_dicom_grid({}, {}, "series"); }, "series", {}, "no image slices");
}

TEST(DicomGeometry, AGapWellAboveTheSpacingIsNotedWithItsPositionAndResampled) {
  const DicomGrid grid = plan_dicom_grid(axial({0, 2, 4, 8, 10}), names_for(5), "series");
  EXPECT_TRUE(grid.uneven);
  EXPECT_TRUE(grid.resample);
  EXPECT_FALSE(grid.tilted);
  EXPECT_TRUE(has_note(grid, "a gap of 4 mm between IM2 and IM3 (at 4 mm .. 8 mm")) << grid.notes[0];
  EXPECT_EQ(grid.slices, 6u);  // 0, 2, ..., 10: the missing slice at 6 is interpolated
  EXPECT_DOUBLE_EQ(grid.spacing[2], 2.0);
}

TEST(DicomGeometry, GantryTiltIsMeasuredAndResampledAlongTheNormal) {
  // Rows tilted by 18.5 degrees about x: the slices' planes hold x and the tilted column, and the
  // table moves along z, so successive positions shift along the column direction.
  const double tilt = 18.5 * M_PI / 180.0;
  std::vector<DicomSliceGeometry> slices;
  for (int k = 0; k < 5; ++k)
    slices.push_back({{0.0, 0.0, 4.0 * k}, {1, 0, 0}, {0, std::cos(tilt), -std::sin(tilt)}, 0.5, 0.5});
  const DicomGrid grid = plan_dicom_grid(slices, names_for(5), "series");
  EXPECT_TRUE(grid.tilted);
  EXPECT_FALSE(grid.uneven);
  EXPECT_NEAR(grid.tilt_degrees, 18.5, 1e-9);
  EXPECT_NEAR(grid.spacing[2], 4.0 * std::cos(tilt), 1e-12);  // the gap along the normal
  EXPECT_TRUE(has_note(grid, "tilted 18.50 degrees")) << grid.notes[0];
}

TEST(DicomGeometry, ResamplingReproducesALinearFieldAtEveryGridVoxelsPatientPosition) {
  // A tilted series with uneven gaps; pixel values are a linear function of patient position.
  const double tilt = 12.0 * M_PI / 180.0;
  const Vec3d row{1, 0, 0}, column{0, std::cos(tilt), -std::sin(tilt)};
  const std::vector<double> table{0.0, 3.0, 4.0, 9.0, 12.5};
  std::vector<DicomSliceGeometry> slices;
  for (double z : table) slices.push_back({{-4.0, 2.0, z}, row, column, 0.5, 0.8});
  const auto field = [](const Vec3d& p) { return 3.0 * p[0] - 2.0 * p[1] + 0.75 * p[2] + 10.0; };
  const std::size_t nx = 24, ny = 40;
  const DicomGrid grid = plan_dicom_grid(slices, names_for(slices.size()), "series");
  ASSERT_TRUE(grid.resample);
  std::vector<DicomSliceGeometry> sorted;
  for (std::size_t k : grid.order) sorted.push_back(slices[k]);
  const auto slice = [&](std::size_t k, std::vector<double>& values) {
    values.resize(nx * ny);
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        Vec3d p = sorted[k].position;
        for (int a = 0; a < 3; ++a) p[a] += double(i) * 0.5 * row[a] + double(j) * 0.8 * column[a];
        values[i + nx * j] = field(p);
      }
  };
  const double background = -1e6;
  std::size_t checked = 0;
  resample_onto_grid(grid, sorted, nx, ny, slice, [&](std::size_t k, const std::vector<double>& plane) {
    for (std::size_t j = 0; j < ny; ++j)
      for (std::size_t i = 0; i < nx; ++i) {
        if (plane[i + nx * j] == background) continue;
        Vec3d p = grid.origin;
        for (int a = 0; a < 3; ++a)
          p[a] += double(i) * grid.spacing[0] * grid.axes[0][a] + double(j) * grid.spacing[1] * grid.axes[1][a] +
                  double(k) * grid.spacing[2] * grid.axes[2][a];
        ASSERT_NEAR(plane[i + nx * j], field(p), 1e-9) << "voxel " << i << ", " << j << ", " << k;
        ++checked;
      }
  }, background);
  EXPECT_GT(checked, nx * ny * grid.slices / 2) << "most of the grid lies inside the slices";
}
