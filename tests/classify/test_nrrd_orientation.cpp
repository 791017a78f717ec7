// NRRD orientation: the writer's space and space directions come from the volume's metadata (the
// axes times the spacing), the reader fills the metadata from them, so that oriented volumes keep
// their frame through NRRD and between NRRD and NIfTI; identity axes write what they always did.
#include <gtest/gtest.h>

#include <string>

#include "classify/io/nifti_writer.h"
#include "classify/io/nrrd_reader.h"
#include "classify/io/nrrd_writer.h"
#include "classify/io/volume_io.h"
#include "support/orientation_support.h"
#include "support/test_nrrd_support.h"
#include "support/test_support.h"

using namespace tfwb;
using namespace tfwb::test;

namespace {

std::string header_line(const std::string& text, const std::string& field) {
  const std::size_t at = text.find("\n" + field + ": ");
  if (at == std::string::npos) return {};
  const std::size_t start = at + field.size() + 3;
  return text.substr(start, text.find('\n', start) - start);
}

// An attached raw NRRD of 2 x 2 x 2 bytes 0..7 with the given orientation lines.
std::string nrrd_with(const std::string& orientation_lines) {
  return "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\n" + orientation_lines + "encoding: raw\n\n" +
         std::string("\x00\x01\x02\x03\x04\x05\x06\x07", 8);
}

}  // namespace

TEST(NrrdOrientation, IdentityAxesWriteAxisAlignedDirectionsInLps) {
  TempDir dir;
  for (const char* space : {"", "LPS"}) {
    Volume v = volume_of<std::uint8_t>({2, 2, 2}, telling_values<std::uint8_t>(8), {0.5, 1.25, 3}, {1, 2, 3});
    v.mutable_metadata().space = space;
    write_nrrd(v, (dir / "i.nrrd").string());
    const std::string text = read_text(dir / "i.nrrd");
    EXPECT_EQ(header_line(text, "space"), "left-posterior-superior") << space;
    EXPECT_EQ(header_line(text, "space directions"), "(0.5,0,0) (0,1.25,0) (0,0,3)") << space;
    EXPECT_EQ(header_line(text, "space origin"), "(1,2,3)") << space;
  }
}

TEST(NrrdOrientation, OrientedLpsAndRasVolumesRoundTrip) {
  TempDir dir;
  const Vec3d origin{10.5, -20.25, 30.0};
  for (const char* space : {"LPS", "RAS"}) {
    for (const NamedAxes& set : oriented_axis_sets()) {
      for (const char* name : {"o.nrrd", "o.nhdr"}) {
        Volume v = volume_of<std::int16_t>({3, 2, 2}, telling_values<std::int16_t>(12), {0.5, 1.0, 2.0}, origin);
        v.mutable_metadata().space = space;
        v.mutable_metadata().axes = set.axes;
        const std::string what = set.name + " in " + space + " " + name;
        write_nrrd(v, (dir / name).string());
        EXPECT_EQ(header_line(read_text(dir / name), "space"),
                  std::string(space) == "RAS" ? "right-anterior-superior" : "left-posterior-superior")
            << what;
        const Volume back = read_nrrd((dir / name).string());
        EXPECT_EQ(back.metadata().space, space) << what;
        for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(back.spacing_mm()[i], v.spacing_mm()[i], 1e-15) << what;
        EXPECT_EQ(back.origin_mm(), origin) << what;
        for (std::size_t i = 0; i < 3; ++i)
          expect_near(back.metadata().axes[i], set.axes[i], 1e-15, what + " axis " + std::to_string(i));
        EXPECT_TRUE(same_bytes(back, v)) << what;
      }
    }
  }
}

TEST(NrrdOrientation, OrientationKeepsThroughNiftiAndBack) {
  TempDir dir;
  const Vec3d origin{10.5, -20.25, 30.0};
  for (const NamedAxes& set : oriented_axis_sets()) {
    Volume v = volume_of<float>({3, 2, 2}, telling_values<float>(12), {0.5, 1.0, 2.0}, origin);
    v.mutable_metadata().space = "LPS";
    v.mutable_metadata().axes = set.axes;
    write_nrrd(v, (dir / "a.nrrd").string());
    write_nifti(load_volume((dir / "a.nrrd").string()), (dir / "b.nii.gz").string());
    const Volume nifti = load_volume((dir / "b.nii.gz").string());
    write_nrrd(nifti, (dir / "c.nrrd").string());  // in RAS now
    const Volume back = load_volume((dir / "c.nrrd").string());
    EXPECT_EQ(back.metadata().space, "RAS") << set.name;
    expect_lps_frame(back, origin, set.axes, 1e-6, set.name);
    EXPECT_TRUE(same_bytes(back, v)) << set.name;
  }
}

TEST(NrrdOrientation, ReaderTakesTheFramesTheSpecificationNames) {
  TempDir dir;
  struct Case {
    std::string lines;
    std::string space;
    AxisSet axes;
    Vec3d origin;
  };
  const Case cases[] = {
      // Left-anterior-superior becomes LPS: y of the directions and of the origin negated.
      {"space: LAS\nspace directions: (0,2,0) (3,0,0) (0,0,-1)\nspace origin: (1,2,3)\n", "LPS",
       {{{0, -1, 0}, {1, 0, 0}, {0, 0, -1}}}, {1, -2, 3}},
      {"space: RAS\nspace directions: (0,0,2) (0,3,0) (4,0,0)\n", "RAS", {{{0, 0, 1}, {0, 1, 0}, {1, 0, 0}}}, {0, 0, 0}},
      // A space with a time axis: the first three components.
      {"space: LPST\nspace directions: (2,0,0,0) (0,0,3,0) (0,-4,0,0)\n", "LPS",
       {{{1, 0, 0}, {0, 0, 1}, {0, -1, 0}}}, {0, 0, 0}},
      // Frames that are not anatomical keep their directions and say no space.
      {"space: scanner-xyz\nspace directions: (0,1,0) (1,0,0) (0,0,1)\n", "", {{{0, 1, 0}, {1, 0, 0}, {0, 0, 1}}}, {0, 0, 0}},
      {"space dimension: 3\nspace directions: (0,0,1) (1,0,0) (0,1,0)\n", "", {{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}}, {0, 0, 0}},
      // A space without directions: the index axes.
      {"space: LPS\nspacings: 1 2 3\n", "LPS", {{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}}, {0, 0, 0}},
  };
  for (const Case& c : cases) {
    write_bytes(dir / "f.nrrd", nrrd_with(c.lines));
    const Volume v = read_nrrd((dir / "f.nrrd").string());
    EXPECT_EQ(v.metadata().space, c.space) << c.lines;
    EXPECT_EQ(v.metadata().axes, c.axes) << c.lines;
    EXPECT_EQ(v.origin_mm(), c.origin) << c.lines;
  }
}

TEST(NrrdOrientation, ASliceGetsTheNormalOfItsPlane) {
  TempDir dir;
  write_bytes(dir / "s.nrrd", "NRRD0004\ntype: uchar\ndimension: 2\nsizes: 2 2\nspace: LPS\n"
                              "space directions: (0,0,2) (0,3,0)\nencoding: raw\n\n" + std::string("\x01\x02\x03\x04", 4));
  const Volume v = read_nrrd((dir / "s.nrrd").string());
  EXPECT_EQ(v.dims(), (Dims{2, 2, 1}));
  EXPECT_EQ(v.metadata().axes, (AxisSet{{{0, 0, 1}, {0, 1, 0}, {-1, 0, 0}}}));  // z x y
}
