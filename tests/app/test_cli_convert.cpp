// `tfwb convert`, run as the real executable: every voxel type through every output format reads
// back equal (values, geometry, orientation, value mapping), --crop and --downsample by hand, and
// every refusal names the option or file and leaves the destination as it was.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "classify/io/nrrd_writer.h"
#include "classify/io/volume_io.h"
#include "classify/io/volume_writers.h"
#include "support/orientation_support.h"
#include "support/test_nrrd_support.h"
#include "support/test_support.h"

using namespace tfwb;
using namespace tfwb::test;
namespace fs = std::filesystem;

namespace {

const ScalarType kAllTypes[] = {ScalarType::U8,  ScalarType::I8,  ScalarType::U16, ScalarType::I16,
                                ScalarType::U32, ScalarType::I32, ScalarType::F32, ScalarType::F64};

CommandResult convert(const std::string& arguments) { return run_command(tfwb_exe() + " convert " + arguments + " 2>&1"); }

std::string q(const fs::path& path) { return "'" + path.string() + "'"; }

// An oriented volume with telling values, mapped values for the integer types (float32-exact
// numbers, so that NIfTI's float fields hold them).
Volume oriented_volume(ScalarType type) {
  Volume v = visit_scalar(type, [](auto tag) {
    using T = decltype(tag);
    return volume_of<T>({5, 4, 3}, telling_values<T>(60), {0.5, 0.25, 2.0}, {-12.25, 0.5, 7.0});
  });
  if (!is_floating(type)) v.set_value_mapping(0.5, -3.0);
  v.mutable_metadata().space = "LPS";
  v.mutable_metadata().axes = oriented_axis_sets()[3].axes;  // rotated about z and x
  return v;
}

}  // namespace

TEST(CliConvert, EveryTypeThroughEveryFormatReadsBackEqual) {
  TempDir dir;
  for (ScalarType type : kAllTypes) {
    const Volume v = oriented_volume(type);
    const fs::path in = dir / "in.nrrd";
    write_nrrd(v, in.string());
    std::vector<std::string> outs{"out.nii", "out.nii.gz", "out.nrrd", "out.nhdr"};
    if (type == ScalarType::I16) outs.insert(outs.end(), {"gz.nrrd --gzip", "gz.nhdr --gzip"});
    for (const std::string& out : outs) {
      const std::string what = std::string(scalar_name(type)) + " -> " + out;
      const CommandResult r = convert(q(in) + " " + (dir / out).string());
      ASSERT_EQ(r.exit_code, 0) << what << "\n" << r.output;
      const Volume back = load_volume((dir / out.substr(0, out.find(' '))).string());
      EXPECT_EQ(back.type(), type) << what;
      EXPECT_EQ(back.dims(), v.dims()) << what;
      EXPECT_EQ(back.spacing_mm(), v.spacing_mm()) << what;
      EXPECT_TRUE(same_bytes(back, v)) << what;
      EXPECT_EQ(back.scale(), v.scale()) << what;
      EXPECT_EQ(back.offset(), v.offset()) << what;
      // NIfTI holds the frame in float32 and in RAS.
      expect_lps_frame(back, v.origin_mm(), v.metadata().axes, out.find(".nii") != std::string::npos ? 1e-6 : 1e-15,
                       what);
    }
  }
}

TEST(CliConvert, PrintsWhatItWrote) {
  TempDir dir;
  const CommandResult r = convert("synthetic:sphere:8 " + (dir / "s.nrrd").string() + " --gzip");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output, "wrote " + (dir / "s.nrrd").string() + ": 8 x 8 x 8 f32, spacing 1 x 1 x 1 mm, NRRD (gzip)\n");
  const CommandResult n = convert("synthetic:sphere:8 " + (dir / "s.nii").string());
  EXPECT_EQ(n.output, "wrote " + (dir / "s.nii").string() + ": 8 x 8 x 8 f32, spacing 1 x 1 x 1 mm, NIfTI-1\n");
  const CommandResult help = convert("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("File to write: " + known_output_suffixes()), std::string::npos) << help.output;
  EXPECT_NE(help.output.find("--downsample"), std::string::npos) << help.output;
  EXPECT_NE(convert("synthetic:sphere:8").exit_code, 0);  // OUT is required
}

TEST(CliConvert, CropsThenDownsamples) {
  TempDir dir;
  // value = x + 10 y on 6 x 4 x 2, z adding 100; spacing 1, 2, 3; origin (1, 2, 3) in LPS.
  std::vector<std::uint8_t> values;
  for (int z = 0; z < 2; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 6; ++x) values.push_back(static_cast<std::uint8_t>(x + 10 * y + 100 * z));
  write_nrrd(volume_of<std::uint8_t>({6, 4, 2}, values, {1, 2, 3}, {1, 2, 3}), (dir / "in.nrrd").string());
  const fs::path out = dir / "out.nrrd";
  const CommandResult r = convert(q(dir / "in.nrrd") + " " + q(out) + " --crop 1:6,0:4,1:2 --downsample 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(": 3 x 2 x 1 u8, spacing 2 x 4 x 6 mm, NRRD"), std::string::npos) << r.output;
  const Volume v = load_volume(out.string());
  ASSERT_EQ(v.dims(), (Dims{3, 2, 1}));
  // Kept: x 1..5, y 0..3, z 1. Blocks: x {1,2} {3,4} {5}, y {0,1} {2,3}, z {1}.
  // (101+102+111+112)/4 = 106.5 -> 107, 108.5 -> 109, (105+115)/2 = 110; y + 20 in the second row.
  const std::vector<std::uint8_t> expected{107, 109, 110, 127, 129, 130};
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(v.voxels<std::uint8_t>()[i], expected[i]) << i;
  EXPECT_EQ(v.spacing_mm(), (Vec3d{2, 4, 6}));
  // Origin: the first kept voxel (1, 0, 1) is (2, 2, 6); the first block's centre half a voxel on.
  EXPECT_EQ(v.origin_mm(), (Vec3d{2.5, 3, 6}));
}

TEST(CliConvert, RefusalsNameTheOptionOrFileAndLeaveTheDestinationAlone) {
  TempDir dir;
  const fs::path in = dir / "in.nrrd";
  write_nrrd(volume_of<std::uint8_t>({4, 3, 2}, telling_values<std::uint8_t>(24)), in.string());
  const fs::path kept = dir / "kept.nrrd";
  write_text(kept, "old contents");
  const struct {
    std::string out, options, message;
  } cases[] = {
      {"kept.nrrd", "--crop 0:2,0:2", "--crop: expects X0:X1,Y0:Y1,Z0:Z1"},
      {"kept.nrrd", "--crop 0:2,0:2,0:1,0:1", "--crop: expects X0:X1,Y0:Y1,Z0:Z1"},
      {"kept.nrrd", "--crop=-1:2,0:2,0:1", "--crop: expects X0:X1,Y0:Y1,Z0:Z1"},
      {"kept.nrrd", "--crop 0:2,0:x,0:1", "--crop: expects X0:X1,Y0:Y1,Z0:Z1"},
      {"kept.nrrd", "--crop 0:5,0:2,0:1", in.string() + ": --crop: the crop box 0:5 along x reaches past the volume's 4 voxels"},
      {"kept.nrrd", "--crop 0:2,2:2,0:1", in.string() + ": --crop: the crop box 2:2 along y is empty"},
      {"kept.nrrd", "--downsample 0", "--downsample: needs a whole number N >= 1, got 0"},
      {"kept.nrrd", "--downsample=-3", "--downsample: needs a whole number N >= 1, got -3"},
      {"new.xyz", "", "new.xyz: unknown output format; tfwb convert writes " + known_output_suffixes()},
      {"new.nii", "--gzip", "new.nii: compression asked for, but a .nii file is uncompressed: name the file .nii.gz"},
      {"no/new.nrrd", "", "no/new.nrrd: OUT: cannot write: the folder"},
  };
  for (const auto& c : cases) {
    const CommandResult r = convert(q(in) + " " + (dir / c.out).string() + " " + c.options);
    EXPECT_NE(r.exit_code, 0) << c.options << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.options << "\n" << r.output;
    EXPECT_EQ(read_text(kept), "old contents") << c.options;
  }
  // Nothing new in the folder: no output, no temporary file.
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir.path())) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"in.nrrd", "kept.nrrd"}));
  // A missing input leaves the destination too.
  const CommandResult missing = convert(q(dir / "none.nrrd") + " " + q(kept));
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.output.find((dir / "none.nrrd").string()), std::string::npos) << missing.output;
  EXPECT_EQ(read_text(kept), "old contents");
}

TEST(CliConvert, RealHeadsqToNiftiGzAndAvg152T1ToNrrd) {
  TFWB_REQUIRE_SHARED_DATA();
  const fs::path quarter = shared_data_dir() / "headsq" / "quarter.nhdr";
  const fs::path avg = shared_data_dir() / "avg152T1" / "avg152T1_RL_nifti.nii.gz";
  if (!fs::exists(quarter) || !fs::exists(avg)) GTEST_SKIP() << "headsq or avg152T1 not in " << shared_data_dir();
  TempDir dir;
  {
    const Volume original = load_volume(quarter.string());
    ASSERT_EQ(convert(q(quarter) + " " + q(dir / "q.nii.gz")).exit_code, 0);
    const Volume back = load_volume((dir / "q.nii.gz").string());
    EXPECT_EQ(back.dims(), (Dims{64, 64, 93}));
    EXPECT_EQ(back.type(), ScalarType::I16);
    EXPECT_TRUE(same_bytes(back, original));
    for (std::size_t i = 0; i < 3; ++i)  // 3.2 mm in float32
      EXPECT_NEAR(back.spacing_mm()[i], original.spacing_mm()[i], 1e-6 * original.spacing_mm()[i]);
    expect_lps_frame(back, original.origin_mm(), original.metadata().axes, 1e-6, "headsq");
  }
  {
    const Volume original = load_volume(avg.string());
    ASSERT_EQ(convert(q(avg) + " " + q(dir / "a.nrrd")).exit_code, 0);
    const Volume back = load_volume((dir / "a.nrrd").string());
    EXPECT_EQ(back.dims(), (Dims{91, 109, 91}));
    EXPECT_TRUE(same_bytes(back, original));
    EXPECT_EQ(back.spacing_mm(), original.spacing_mm());
    EXPECT_EQ(back.origin_mm(), original.origin_mm());
    EXPECT_EQ(back.metadata().space, "RAS");
    EXPECT_EQ(back.metadata().axes, original.metadata().axes);
    EXPECT_EQ(back.scale(), original.scale());
    EXPECT_EQ(back.offset(), original.offset());
  }
  const fs::path pitch = shared_data_dir() / "ct_pitch_head" / "CT_pitch.nii.gz";
  if (fs::exists(pitch)) {  // a gantry tilt: sheared axes, through NRRD and back to NIfTI
    const Volume original = load_volume(pitch.string());
    ASSERT_EQ(convert(q(pitch) + " " + q(dir / "p.nrrd")).exit_code, 0);
    ASSERT_EQ(convert(q(dir / "p.nrrd") + " " + q(dir / "p.nii")).exit_code, 0);
    const Volume back = load_volume((dir / "p.nii").string());
    EXPECT_TRUE(same_bytes(back, original));
    EXPECT_GT(std::fabs(original.metadata().axes[1][2]), 0.2);  // y tilts towards z
    expect_lps_frame(back, lps_of(original.origin_mm(), "RAS"), {lps_of(original.metadata().axes[0], "RAS"),
                     lps_of(original.metadata().axes[1], "RAS"), lps_of(original.metadata().axes[2], "RAS")}, 1e-6,
                     "CT_pitch");
  }
}
