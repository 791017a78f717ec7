// The NIfTI-1 reader's orientation, on headers made here field by field (nifti1.h offsets): the
// sform's normalised columns, else the qform's quaternion and qfac, else no frame; the refusals
// of non-finite transform fields name the field.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "classify/io/nifti_orientation.h"
#include "classify/io/nifti_reader.h"
#include "support/expect_error.h"
#include "support/orientation_support.h"
#include "support/temp_folder_test.h"

using namespace tfwb;
using namespace tfwb::test;

namespace {

template <class T>
void put(std::vector<std::byte>& b, std::size_t offset, T value) {
  std::memcpy(b.data() + offset, &value, sizeof(T));
}

// A 2 x 2 x 2 u8 single-file header with spacing 1, 2, 3 and no transform yet.
std::vector<std::byte> header() {
  std::vector<std::byte> b(352 + 8, std::byte{0});
  put<std::int32_t>(b, 0, 348);
  const std::int16_t dim[8] = {3, 2, 2, 2, 1, 1, 1, 1};
  for (std::size_t i = 0; i < 8; ++i) put(b, 40 + 2 * i, dim[i]);
  put<std::int16_t>(b, 70, 2);
  put<std::int16_t>(b, 72, 8);
  const float pixdim[4] = {1, 1, 2, 3};
  for (std::size_t i = 0; i < 4; ++i) put(b, 76 + 4 * i, pixdim[i]);
  put<float>(b, 108, 352.0f);
  b[123] = std::byte{2};
  std::memcpy(b.data() + 344, "n+1", 4);
  return b;
}

void set_sform(std::vector<std::byte>& b, const float rows[3][4]) {
  put<std::int16_t>(b, 254, 1);
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 4; ++c) put(b, 280 + 16 * r + 4 * c, rows[r][c]);
}

void set_qform(std::vector<std::byte>& b, float qb, float qc, float qd, float qfac, const float offset[3]) {
  put<std::int16_t>(b, 252, 1);
  put(b, 256, qb);
  put(b, 260, qc);
  put(b, 264, qd);
  put(b, 76, qfac);
  for (std::size_t i = 0; i < 3; ++i) put(b, 268 + 4 * i, offset[i]);
}

class NiftiOrientation : public TempFolderTest {};

}  // namespace

TEST_F(NiftiOrientation, SformColumnsNormalisedAreTheAxes) {
  std::vector<std::byte> b = header();
  // x along -y (1 mm), y along +x (2 mm), z along -z (3 mm), origin (4, 5, 6).
  const float rows[3][4] = {{0, 2, 0, 4}, {-1, 0, 0, 5}, {0, 0, -3, 6}};
  set_sform(b, rows);
  const Volume v = read_nifti(write("s.nii", b));
  EXPECT_EQ(v.metadata().space, "RAS");
  EXPECT_EQ(v.metadata().axes, (AxisSet{{{0, -1, 0}, {1, 0, 0}, {0, 0, -1}}}));
  EXPECT_EQ(v.origin_mm(), (Vec3d{4, 5, 6}));
  EXPECT_EQ(v.spacing_mm(), (Vec3d{1, 2, 3}));
}

TEST_F(NiftiOrientation, AnSformColumnWithoutLengthLeavesTheIndexAxes) {
  std::vector<std::byte> b = header();
  const float rows[3][4] = {{1, 0, 0, 4}, {0, 0, 0, 5}, {0, 0, 0, 6}};
  set_sform(b, rows);
  const Volume v = read_nifti(write("z.nii", b));
  EXPECT_EQ(v.metadata().space, "RAS");
  EXPECT_EQ(v.metadata().axes, (AxisSet{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}));
  EXPECT_EQ(v.origin_mm(), (Vec3d{4, 5, 6}));
}

TEST_F(NiftiOrientation, QformQuaternionAndQfac) {
  // 90 degrees about z: a = cos 45, d = sin 45; x -> +y, y -> -x. qfac -1 flips z.
  const float h = static_cast<float>(std::sqrt(0.5));
  const float offset[3] = {-1, -2, -3};
  for (float qfac : {1.0f, -1.0f, 0.0f}) {
    std::vector<std::byte> b = header();
    set_qform(b, 0, 0, h, qfac, offset);
    const Volume v = read_nifti(write("q.nii", b));
    EXPECT_EQ(v.metadata().space, "RAS");
    const double z = qfac < 0 ? -1.0 : 1.0;  // qfac 0 counts as 1
    expect_near(v.metadata().axes[0], {0, 1, 0}, 1e-7, "x");
    expect_near(v.metadata().axes[1], {-1, 0, 0}, 1e-7, "y");
    expect_near(v.metadata().axes[2], {0, 0, z}, 1e-7, "z");
    EXPECT_EQ(v.origin_mm(), (Vec3d{-1, -2, -3}));
  }
  // A rotation by 180 degrees about (1, 1, 0) / sqrt 2 stored in floats whose squares sum to just
  // under 1: read with a = 0, as nifti1_io does, not with a = sqrt of the rounding noise.
  std::vector<std::byte> b = header();
  set_qform(b, h, h, 0, 1, offset);
  const Volume v = read_nifti(write("r.nii", b));
  expect_near(v.metadata().axes[0], {0, 1, 0}, 1e-7, "x");
  expect_near(v.metadata().axes[1], {1, 0, 0}, 1e-7, "y");
  expect_near(v.metadata().axes[2], {0, 0, -1}, 1e-7, "z");
}

TEST_F(NiftiOrientation, NoTransformNoFrame) {
  const Volume v = read_nifti(write("n.nii", header()));
  EXPECT_EQ(v.metadata().space, "");
  EXPECT_EQ(v.metadata().axes, (AxisSet{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}));
  EXPECT_EQ(v.origin_mm(), (Vec3d{0, 0, 0}));
}

TEST_F(NiftiOrientation, NonFiniteQuaternionIsRefusedNamingTheField) {
  std::vector<std::byte> b = header();
  const float offset[3] = {0, 0, 0};
  set_qform(b, 0, std::numeric_limits<float>::quiet_NaN(), 0, 1, offset);
  const std::string path = write("bad.nii", b);
  expect_error([&] { read_nifti(path); }, path, position_is("header field quatern_c (byte 260)"),
               "quatern_c is not finite");
}

TEST(NiftiQuaternion, StoredFloatsOfAHalfTurnSumToOne) {
  // The exact quaternion of a half turn about (1, 1, 0) / sqrt 2; its float rounding sums to less.
  const double h = std::sqrt(0.5);
  const std::array<float, 3> f = nifti_stored_quaternion({h, h, 0.0, 1.0});
  const double sum = static_cast<double>(f[0]) * f[0] + static_cast<double>(f[1]) * f[1] + static_cast<double>(f[2]) * f[2];
  EXPECT_GE(sum, 1.0);
  EXPECT_LT(sum, 1.0 + 1e-6);
  // Away from a half turn the floats are the plain rounding.
  const std::array<float, 3> g = nifti_stored_quaternion({0.1, 0.2, 0.3, 1.0});
  EXPECT_EQ(g, (std::array<float, 3>{0.1f, 0.2f, 0.3f}));
}
