// The .vti reader and writer against VTK itself: vtkXMLImageDataWriter writes a 7x5x3 volume of
// every type in every encoding (ascii, inline binary, appended raw and base64; no compression,
// zlib, LZ4, LZMA; UInt32 and UInt64 headers; both byte orders; two arrays; several pieces)
// and tfwb reads each equal to what vtkXMLImageDataReader reads; the real hydrogen orbital;
// and VTK reads what tfwb writes.
#include <gtest/gtest.h>

#include <fstream>

#include "classify/io/synthetic_volumes.h"
#include "classify/io/volume_io.h"
#include "classify/io/vti_reader.h"
#include "classify/io/vti_writer.h"
#include "support/test_support.h"
#include "support/vti_vtk_check.h"

using namespace tfwb;

namespace {

TEST(VtiAgainstVtk, ReadsEveryEncodingVtkWrites) {
  test::TempDir dir;
  const auto written = test::run_vti_vtk("write " + dir.path().string());
  TFWB_SKIP_WITHOUT_VTK(written);
  std::ifstream cases(dir / "cases.txt");
  std::string name, array;
  std::size_t count = 0;
  while (cases >> name >> array) {
    const auto dump = test::read_vtk_dump(dir / (name + ".txt"));
    ASSERT_TRUE(dump) << name;
    ReadOptions options;
    if (array != "-") options.array = array;
    const Volume v = read_vti((dir / (name + ".vti")).string(), options);
    test::expect_matches_dump(v, *dump, name);
    ++count;
  }
  // 8 types x (ascii + 3 modes x 4 compressors x 2 headers + 2 big-endian) and 5 more.
  EXPECT_EQ(count, 8u * 27u + 5u);
}

TEST(VtiAgainstVtk, LoadVolumeFindsTheReaderByItsEnding) {
  test::TempDir dir;
  const auto written = test::run_vti_vtk("write " + dir.path().string());
  TFWB_SKIP_WITHOUT_VTK(written);
  std::filesystem::copy_file(dir / "raw_zlib_64_Int16.vti", dir / "COPY.VTI");
  const Volume v = load_volume((dir / "COPY.VTI").string());
  EXPECT_EQ(v.metadata().reader, "VTK XML image data");
  test::expect_matches_dump(v, *test::read_vtk_dump(dir / "raw_zlib_64_Int16.txt"), "COPY.VTI");
}

TEST(VtiAgainstVtk, HydrogenOrbitalEqualsVtksReading) {
  TFWB_REQUIRE_SHARED_DATA();
  const auto path = test::shared_data_dir() / "hydrogen_orbital" / "hydrogen.vti";
  test::TempDir dir;
  const auto result = test::run_vti_vtk("dump " + path.string() + " - " + (dir / "h.txt").string());
  TFWB_SKIP_WITHOUT_VTK(result);
  const Volume v = read_vti(path.string());
  EXPECT_EQ(v.dims(), (Dims{64, 64, 64}));
  EXPECT_EQ(v.type(), ScalarType::F32);
  test::expect_matches_dump(v, *test::read_vtk_dump(dir / "h.txt"), "hydrogen.vti");
  EXPECT_GT(v.range().max, 0.5);
}

// A volume with a non-trivial geometry: origin, anisotropic spacing and rotated axes.
Volume geometry_volume(Volume v) {
  v.set_spacing_mm({0.5, 1.25, 3.0});
  v.set_origin_mm({-10.5, 4.0, 2.25});
  v.mutable_metadata().axes = {{{0.0, 1.0, 0.0}, {-1.0, 0.0, 0.0}, {0.0, 0.0, 1.0}}};
  return v;
}

TEST(VtiAgainstVtk, VtkReadsWhatTfwbWrites) {
  test::TempDir dir;
  const Volume i16 = geometry_volume(make_synthetic("synthetic:phantom:40"));  // 4 zlib blocks
  for (bool compress : {false, true}) {
    const std::string path = (dir / (compress ? "z.vti" : "r.vti")).string();
    write_vti(i16, path, {compress});
    const auto result = test::run_vti_vtk("dump " + path + " - " + path + ".txt");
    TFWB_SKIP_WITHOUT_VTK(result);
    test::expect_matches_dump(i16, *test::read_vtk_dump(path + ".txt"), path);
  }
}

TEST(VtiAgainstVtk, VtkReadsTheDataValuesOfAScaledVolume) {
  test::TempDir dir;
  Volume v = geometry_volume(make_synthetic("synthetic:phantom:16"));
  v.set_value_mapping(0.5, -1024.0);  // exact in f32
  const std::string path = (dir / "scaled.vti").string();
  write_vti(v, path, {true});
  const auto result = test::run_vti_vtk("dump " + path + " - " + path + ".txt");
  TFWB_SKIP_WITHOUT_VTK(result);
  const auto dump = test::read_vtk_dump(path + ".txt");
  EXPECT_EQ(dump->type, "float");
  test::expect_matches_dump(v, *dump, path, false);
}

}  // namespace
