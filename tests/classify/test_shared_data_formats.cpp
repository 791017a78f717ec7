// The NIfTI-1 and MetaImage readers on the real third-party volumes of ../shared/data
// (MANIFEST.md): dims, type and spacing as listed there, and the voxel values checked
// against sums computed independently (Python's gzip and struct over the same files).
#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <string>

#include "classify/io/volume_io.h"
#include "support/test_support.h"

using namespace tfwb;

namespace {

struct Expected {
  const char* file;
  Dims dims;
  Vec3d spacing_mm;
  double spacing_tolerance;
  std::uint64_t sum;  // of all voxel values
};

void check(const Expected& e) {
  const std::string path = (test::shared_data_dir() / e.file).string();
  const Volume v = load_volume(path);
  EXPECT_EQ(v.dims(), e.dims) << e.file;
  EXPECT_EQ(v.type(), ScalarType::U8) << e.file;
  for (std::size_t axis = 0; axis < 3; ++axis)
    EXPECT_NEAR(v.spacing_mm()[axis], e.spacing_mm[axis], e.spacing_tolerance) << e.file << " axis " << axis;
  EXPECT_DOUBLE_EQ(v.scale(), 1.0) << e.file;
  EXPECT_DOUBLE_EQ(v.offset(), 0.0) << e.file;
  // A non-degenerate value range, and every voxel where it should be.
  EXPECT_DOUBLE_EQ(v.range().min, 0.0) << e.file;
  EXPECT_DOUBLE_EQ(v.range().max, 255.0) << e.file;
  const auto voxels = v.voxels<std::uint8_t>();
  EXPECT_EQ(std::accumulate(voxels.begin(), voxels.end(), std::uint64_t{0}), e.sum) << e.file;
}

}  // namespace

TEST(SharedDataFormats, FuelNiftiGz) {
  TFWB_REQUIRE_SHARED_DATA();
  check({"fuel/fuel.nii.gz", {64, 33, 32}, {1, 1, 1}, 0.0, 509815});
}

TEST(SharedDataFormats, EngineNiftiGz) {
  TFWB_REQUIRE_SHARED_DATA();
  check({"engine/engine.nii.gz", {256, 256, 128}, {1, 1, 1}, 0.0, 173590544});
}

TEST(SharedDataFormats, CtPitchHeadAnisotropicSpacing) {
  TFWB_REQUIRE_SHARED_DATA();
  check({"ct_pitch_head/CT_pitch.nii.gz", {175, 248, 58}, {0.8125, 0.8125, 2.397}, 1e-4, 95678796});
}

TEST(SharedDataFormats, Avg152T1BigEndianHeader) {
  TFWB_REQUIRE_SHARED_DATA();
  check({"avg152T1/avg152T1_RL_nifti.nii.gz", {91, 109, 91}, {2, 2, 2}, 0.0, 74825382});
  // Its sform (code 4, MNI) places voxel (0,0,0) at (-90, -126, -72) mm.
  const Volume v = load_volume((test::shared_data_dir() / "avg152T1/avg152T1_RL_nifti.nii.gz").string());
  EXPECT_EQ(v.origin_mm(), (Vec3d{-90, -126, -72}));
}

TEST(SharedDataFormats, HeadMrMetaImageWithDetachedRaw) {
  TFWB_REQUIRE_SHARED_DATA();
  check({"headmr_vtk/HeadMRVolume.mhd", {48, 62, 42}, {4, 4, 4}, 0.0, 3058332});
}
