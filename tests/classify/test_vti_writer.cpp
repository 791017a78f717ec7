// The .vti writer: every type read back equal with its geometry, uncompressed and in zlib blocks
// (several, the last partial or full), the data values of a scaled volume as Float32 or Float64,
// the header VTK needs, the writers' table, and an atomic write that leaves nothing behind.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <type_traits>

#include "classify/error.h"
#include "classify/io/synthetic_volumes.h"
#include "classify/io/volume_writers.h"
#include "classify/io/vti_reader.h"
#include "classify/io/vti_writer.h"
#include "support/expect_error.h"
#include "support/test_support.h"

using namespace tfwb;

namespace {

// dims of `type` filled with a ramp that includes the type's extremes.
Volume ramp_volume(ScalarType type, Dims dims) {
  Volume v(dims, type, {0.25, 1.5, 2.0}, {-3.0, 7.5, 0.125}, "ramp");
  v.mutable_metadata().axes = {{{0.0, 0.0, 1.0}, {1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}}};
  visit_scalar(type, [&](auto tag) {
    using T = decltype(tag);
    const auto out = v.mutable_voxels<T>();
    const double step = std::is_floating_point_v<T> ? 1.5 : 1.0, shift = std::is_signed_v<T> ? 50.0 : 0.0;
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = static_cast<T>(static_cast<double>(i % 101) * step - shift);
    out[0] = std::numeric_limits<T>::lowest();
    out[1] = std::numeric_limits<T>::max();
  });
  return v;
}

void expect_same(const Volume& a, const Volume& b) {
  ASSERT_EQ(a.dims(), b.dims());
  EXPECT_EQ(a.spacing_mm(), b.spacing_mm());
  EXPECT_EQ(a.origin_mm(), b.origin_mm());
  EXPECT_EQ(a.metadata().axes, b.metadata().axes);
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.voxel_count(); ++i) differing += a.value(i) != b.value(i);
  EXPECT_EQ(differing, 0u);
}

TEST(VtiWriter, EveryTypeReadsBackEqualUncompressedAndInZlibBlocks) {
  test::TempDir dir;
  for (ScalarType type : {ScalarType::U8, ScalarType::I8, ScalarType::U16, ScalarType::I16, ScalarType::U32,
                          ScalarType::I32, ScalarType::F32, ScalarType::F64})
    for (bool compress : {false, true}) {
      SCOPED_TRACE(std::string(scalar_name(type)) + (compress ? " zlib" : " raw"));
      const Volume v = ramp_volume(type, {13, 11, 9});
      const std::string path = (dir / "v.vti").string();
      write_vti(v, path, {compress});
      const Volume back = read_vti(path);
      EXPECT_EQ(back.type(), type);
      expect_same(v, back);
    }
}

TEST(VtiWriter, SeveralBlocksTheLastPartialOrFull) {
  test::TempDir dir;
  // 40^3 i16: 128000 bytes, 4 blocks of 32768, the last 29696; 32x32x16 u16: one full block.
  for (const Volume& v : {make_synthetic("synthetic:phantom:40"), ramp_volume(ScalarType::U16, {32, 32, 16})}) {
    const std::string path = (dir / "b.vti").string();
    write_vti(v, path, {true});
    expect_same(v, read_vti(path));
    EXPECT_LT(std::filesystem::file_size(path), v.byte_size());
  }
}

TEST(VtiWriter, ScaledVolumesAreWrittenAsTheirDataValues) {
  test::TempDir dir;
  Volume exact = make_synthetic("synthetic:phantom:12");
  exact.set_value_mapping(0.5, -1024.0);
  Volume inexact = make_synthetic("synthetic:sphere:12");
  inexact.set_value_mapping(0.1, 0.3);
  for (const auto& [v, type] : {std::pair{&exact, ScalarType::F32}, std::pair{&inexact, ScalarType::F64}}) {
    const std::string path = (dir / "s.vti").string();
    write_vti(*v, path, {});
    const Volume back = read_vti(path);
    EXPECT_EQ(back.type(), type);
    EXPECT_EQ(back.scale(), 1.0);
    EXPECT_EQ(back.offset(), 0.0);
    expect_same(*v, back);
  }
}

TEST(VtiWriter, HeaderSaysWhatVtkNeeds) {
  test::TempDir dir;
  const std::string path = (dir / "h.vti").string();
  write_vti(ramp_volume(ScalarType::I16, {3, 2, 1}), path, {true});
  const std::string text = test::read_text(path);
  EXPECT_NE(text.find("<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\" "
                      "compressor=\"vtkZLibDataCompressor\">"),
            std::string::npos);
  EXPECT_NE(text.find("WholeExtent=\"0 2 0 1 0 0\" Origin=\"-3 7.5 0.125\" Spacing=\"0.25 1.5 2\" "
                      "Direction=\"0 1 0 0 0 1 1 0 0\""),
            std::string::npos);
  EXPECT_NE(text.find("<DataArray type=\"Int16\" Name=\"scalars\" format=\"appended\" offset=\"0\"/>"),
            std::string::npos);
  EXPECT_NE(text.find("<AppendedData encoding=\"raw\">\n   _"), std::string::npos);
  write_vti(ramp_volume(ScalarType::I16, {3, 2, 1}), path, {false});
  EXPECT_EQ(test::read_text(path).find("compressor"), std::string::npos);
}

TEST(VtiWriter, RegisteredForVtiInAnyCase) {
  const VolumeWriter* writer = writer_for("OUT.VTI");
  ASSERT_NE(writer, nullptr);
  EXPECT_EQ(writer->name, "VTK XML image data");
  EXPECT_NE(known_output_suffixes().find(".vti"), std::string::npos);
}

TEST(VtiWriter, AFailedWriteLeavesNothingBehind) {
  test::TempDir dir;
  const std::string folder = (dir / "out.vti").string();
  std::filesystem::create_directory(folder);
  test::expect_error([&] { write_vti(ramp_volume(ScalarType::U8, {2, 2, 2}), folder, {}); }, folder, "cannot replace");
  EXPECT_TRUE(std::filesystem::is_directory(folder));
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), std::filesystem::directory_iterator()), 1);
  const std::string missing = (dir / "no" / "v.vti").string();
  test::expect_error([&] { write_vti(ramp_volume(ScalarType::U8, {2, 2, 2}), missing, {}); }, missing, "cannot write");
}

}  // namespace
