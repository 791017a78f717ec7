// VolVis SLC reader: neghip.slc against VTK's vtkSLCReader voxel for voxel, hand-made files with
// raw and run-length slices (also read by VTK), and each refusal naming the file and the byte
// (and the slice, in the data).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "classify/error.h"
#include "classify/io/slc_reader.h"
#include "classify/io/volume_io.h"
#include "support/expect_error.h"
#include "support/temp_folder_test.h"
#include "support/test_support.h"
#include "support/vtk_reference.h"

using namespace tfwb;

namespace {

using test::expect_error;
using test::position_is;

std::vector<std::byte> bytes_of(const std::string& text) {
  std::vector<std::byte> out(text.size());
  std::memcpy(out.data(), text.data(), text.size());
  return out;
}

void append(std::vector<std::byte>& out, const std::vector<std::uint8_t>& data) {
  for (std::uint8_t b : data) out.push_back(static_cast<std::byte>(b));
}

// 4 x 3 x 2 voxels, spacing 0.5 1.25 2, a 2 x 1 icon; the header and icon are 44 bytes.
std::vector<std::byte> slc_head(int compression, const std::string& magic = "11111", int bits = 8) {
  auto out = bytes_of(magic + "\n4 3 2 " + std::to_string(bits) + "\n0.5 1.25 2\n1 6 0 " +
                      std::to_string(compression) + "\n2 1 X");
  append(out, {10, 20, 30, 40, 50, 60});
  return out;
}

// One run-length slice: its size, the 'X' and its bytes.
void rle_slice(std::vector<std::byte>& out, const std::vector<std::uint8_t>& data) {
  const auto head = bytes_of(std::to_string(data.size()) + " X");
  out.insert(out.end(), head.begin(), head.end());
  append(out, data);
}

// Slice 0: 5 x 7, then 3 bytes as they are, then 4 x 9; slice 1: 12 bytes as they are (no end mark).
const std::vector<std::uint8_t> kSlice0{0x05, 7, 0x83, 1, 2, 3, 0x04, 9, 0x00};
const std::vector<std::uint8_t> kSlice1{0x8c, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 250, 255};
const std::vector<double> kExpected{7, 7, 7, 7, 7, 1, 2, 3, 9, 9, 9, 9, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 250, 255};

class SlcTest : public test::TempFolderTest {
 protected:
  void expect_refused(const std::vector<std::byte>& bytes, const std::string& position, const std::string& message) {
    const std::string path = write("bad.slc", bytes);
    expect_error([&] { read_slc(path); }, path, position_is(position), message);
  }
};

}  // namespace

TEST_F(SlcTest, NeghipAgreesWithVtk) {
  TFWB_REQUIRE_SHARED_DATA();
  TFWB_REQUIRE_VTK_PYTHON();
  const auto path = test::shared_data_dir() / "neghip/neghip.slc";
  const Volume v = load_volume(path.string());
  EXPECT_EQ(v.metadata().reader, "VolVis SLC");
  EXPECT_EQ(v.metadata().space, "");
  EXPECT_EQ(v.dims(), (Dims{66, 66, 66}));
  EXPECT_EQ(v.range().max, 255.0);
  test::expect_same_as_vtk(v, test::vtk_read("slc", path, dir.path()), "neghip.slc");
}

TEST_F(SlcTest, RunLengthSlicesDecoded) {
  auto bytes = slc_head(1);
  rle_slice(bytes, kSlice0);
  rle_slice(bytes, kSlice1);
  const std::string path = write("rle.slc", bytes);
  const Volume v = read_slc(path);
  EXPECT_EQ(v.dims(), (Dims{4, 3, 2}));
  EXPECT_EQ(v.type(), ScalarType::U8);
  EXPECT_EQ(v.spacing_mm(), (Vec3d{0.5, 1.25, 2}));
  EXPECT_EQ(v.origin_mm(), (Vec3d{0, 0, 0}));
  for (std::size_t i = 0; i < kExpected.size(); ++i) EXPECT_EQ(v.value(i), kExpected[i]) << i;
  if (test::vtk_python_available()) test::expect_same_as_vtk(v, test::vtk_read("slc", path, dir.path()), "rle.slc");
}

TEST_F(SlcTest, RawSlicesRead) {
  auto bytes = slc_head(0);
  std::vector<std::uint8_t> raw;
  for (double value : kExpected) raw.push_back(static_cast<std::uint8_t>(value));
  append(bytes, raw);
  const std::string path = write("raw.slc", bytes);
  const Volume v = read_slc(path);
  for (std::size_t i = 0; i < kExpected.size(); ++i) EXPECT_EQ(v.value(i), kExpected[i]) << i;
  if (test::vtk_python_available()) test::expect_same_as_vtk(v, test::vtk_read("slc", path, dir.path()), "raw.slc");
}

TEST_F(SlcTest, BadMagicBitsAndHeaderFields) {
  expect_refused(slc_head(1, "11112"), "byte 0", "not a VolVis SLC file: it starts with '11112', not the magic number 11111");
  expect_refused(bytes_of("NRRD0004\n"), "byte 0", "the magic number 11111 should be a number here, found 'N'");
  expect_refused(slc_head(1, "11111", 16), "byte 12", "bits per voxel is 16; tfwb reads 8-bit SLC files");
  expect_refused(bytes_of("11111\n4 0 2 8\n"), "byte 8", "the y size must be at least 1, not 0");
  expect_refused(bytes_of("11111\n4 3 2 8\n0.5 0 2\n"), "byte 18", "the y spacing must be a number greater than 0");
  expect_refused(bytes_of("11111\n4 3 2 8\n0.5 x 2\n"), "byte 18", "the y spacing should be a number here, found 'x'");
  expect_refused(bytes_of("11111\n4 3 2 8\n0.5 1"), "byte 19", "the file ends where the z spacing should be");
  expect_refused(bytes_of("11111\n4 3 2.5 8\n"), "byte 10", "the z size must be a whole number, not '2.5'");
  expect_refused(slc_head(2), "byte 31", "data compression is 2; SLC has 0 (none) and 1 (run-length)");
  expect_refused(bytes_of("11111\n4 3 2 8\n0.5 1.25 2\n1 6 0 1\n2 1 "), "byte 37", "expected the 'X' that ends the icon size");
  expect_refused(bytes_of("11111\n4 3 2 8\n0.5 1.25 2\n1 6 0 1\n2 1 X\x01"), "byte 38",
                 "the file is truncated: the icon of 2 x 1 needs 3 planes of that many bytes, the file has 1 left");
}

TEST_F(SlcTest, RunOverflowingTheSlice) {
  auto bytes = slc_head(1);
  rle_slice(bytes, kSlice0);
  rle_slice(bytes, {0x05, 1, 0x08, 2, 0});  // 5 + 8 > 12; the second control byte is at 44 + 12 + 3 + 2
  expect_refused(bytes, "byte 61", "slice 1: a run of 8 bytes after 5 goes past the end of the slice (12 bytes)");
}

TEST_F(SlcTest, RunPastTheCompressedSizeAndShortSlices) {
  auto past = slc_head(1);
  rle_slice(past, {0x8c, 1, 2, 3});  // 12 bytes promised, 3 given
  rle_slice(past, kSlice1);
  expect_refused(past, "byte 47", "slice 0: the run of 12 bytes here goes past the slice's compressed size (4 bytes)");
  auto shorter = slc_head(1);
  rle_slice(shorter, {0x05, 1, 0});
  expect_refused(shorter, "byte 47", "slice 0 decodes to 5 bytes, but a slice has 12");
  auto empty = slc_head(1);
  const auto zero = bytes_of("0 X");
  empty.insert(empty.end(), zero.begin(), zero.end());
  append(empty, std::vector<std::uint8_t>(30, 0));
  expect_refused(empty, "byte 44", "slice 0's compressed size must be at least 1, not 0");
}

TEST_F(SlcTest, TruncatedSlices) {
  auto bytes = slc_head(1);
  rle_slice(bytes, kSlice0);
  const auto head = bytes_of("13 X");
  bytes.insert(bytes.end(), head.begin(), head.end());
  append(bytes, {0x8c, 0, 1, 2});  // 13 bytes promised, 4 in the file
  expect_refused(bytes, "byte 60", "the file is truncated: slice 1 (compressed) needs 13 bytes here, the file has 4 left");
  auto raw = slc_head(0);
  append(raw, std::vector<std::uint8_t>(12 + 5, 1));
  expect_refused(raw, "byte 44", "the file is truncated: 2 slices of 4 x 3 voxels need at least 24 bytes after the icon, "
                 "the file has 17");
  // A huge grid declared by a small file fails before anything is allocated.
  expect_refused(bytes_of("11111\n3000 3000 3000 8\n1 1 1\n1 6 0 1\n0 0 X12 X"), "byte 42",
                 "the file is truncated: 3000 slices of 3000 x 3000 voxels need at least");
  // Sizes whose product passes 2^64 (found by fuzz_slc: the byte count was cast to an integer).
  expect_refused(bytes_of("11111\n660000 6333333333333333336 66 8\n1 1 1\n1 6 0 1\n0 0 X12 X"), "byte 57",
                 "the file is truncated: 66 slices of 660000 x 6333333333333333336 voxels need at least 4344566929133858");
}
