// Values at the ends of double's range are refused with their real cause, naming the file: a
// MET_FLOAT text value of 1e39 became Inf with rc 0 (NRRD refuses it); a space direction of
// (1e300,1e300,0) was called "zero-length"; a ParaView range of +-1.7e308 "spanned the single
// value"; a spacing of 1e308 surfaced in the renderer as "slice spacing must be positive".
#include <gtest/gtest.h>

#include <string>

#include "classify/error.h"
#include "classify/io/metaimage_reader.h"
#include "classify/io/nrrd_reader.h"
#include "classify/io/volume_io.h"
#include "support/test_nrrd_support.h"
#include "support/test_support.h"
#include "widgets/paraview_preset.h"

using namespace tfwb;
using namespace tfwb::test;

TEST(MessageCauses, MetaImageFloatTextBeyondTheTypeIsRefused) {
  TempDir dir;
  const std::string head = "NDims = 3\nDimSize = 2 1 1\nElementType = MET_FLOAT\nBinaryData = False\nElementDataFile = LOCAL\n";
  write_bytes(dir / "f.mha", head + "1 1e39\n");
  const Error e = capture_error([&] { read_metaimage((dir / "f.mha").string()); });
  EXPECT_EQ(e.file(), (dir / "f.mha").string());
  EXPECT_TRUE(contains(e.message(), "text value 1 '1e39' is beyond the range of f32")) << e.what();
  // In range, tiny (rounding to a denormal or zero) and written-out infinities stay accepted.
  write_bytes(dir / "g.mha", head + "3.4e38 1e-50\n");
  EXPECT_FLOAT_EQ(read_metaimage((dir / "g.mha").string()).voxels<float>()[0], 3.4e38f);
}

TEST(MessageCauses, NrrdSpaceDirectionWhoseLengthOverflowsSaysSo) {
  TempDir dir;
  write_bytes(dir / "d.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1 1 1\nspace: RAS\n"
                              "space directions: (1e300,1e300,0) (0,1,0) (0,0,1)\nencoding: raw\n\nx");
  const Error e = capture_error([&] { read_nrrd((dir / "d.nrrd").string()); });
  EXPECT_EQ(e.position(), "line 6");
  EXPECT_TRUE(contains(e.message(), "the length of axis 0's direction overflows")) << e.what();
  EXPECT_FALSE(contains(e.message(), "zero-length")) << e.what();
}

TEST(MessageCauses, SpacingOutsideTheRenderedRangeNamesTheFile) {
  TempDir dir;
  write_bytes(dir / "s.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 1 1 1\nspacings: 1e308 1 1\nencoding: raw\n\nx");
  const std::string path = (dir / "s.nrrd").string();
  Error e = capture_error([&] { load_volume(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_TRUE(contains(e.message(), "voxel spacing 1e+308 mm along axis 0 is outside 1e-9 to 1e9 mm")) << e.what();
  write_bytes(dir / "v.raw", "x");
  RawOptions raw;
  raw.dims = {1, 1, 1};
  raw.spacing_mm = {1.0, 1e-12, 1.0};
  e = capture_error([&] { load_volume((dir / "v.raw").string(), {.raw = raw, .read = {}}); });
  EXPECT_EQ(e.position(), "--spacing");
  EXPECT_TRUE(contains(e.message(), "along axis 1")) << e.what();
}

TEST(MessageCauses, ParaViewRangeWhoseWidthOverflowsSaysSo) {
  const Error e = capture_error([] {
    import_paraview_preset(R"([{"Name": "wide", "RGBPoints": [-1.7e308, 0, 0, 0, 1.7e308, 1, 1, 1]}])", "wide.json");
  });
  EXPECT_EQ(e.file(), "wide.json");
  EXPECT_TRUE(contains(e.message(), "too wide: its width overflows")) << e.what();
  EXPECT_FALSE(contains(e.message(), "single value")) << e.what();
}
