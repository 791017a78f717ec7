// NIfTI and MetaImage: the data length is checked before the volume is allocated (a plain file's
// size, deflate's 1032:1 for gzip and zlib), and a compressed stream is inflated into the volume
// only up to the declared bytes: a 1 MB .nii.gz whose stream inflated to 1 GB past the data was
// accepted after 3.1 GB, and a small zlib MetaImage declaring 4.2 GB allocated it first.
#include <gtest/gtest.h>
#include <zlib.h>

#include <cstring>
#include <string>
#include <vector>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/metaimage_reader.h"
#include "classify/io/nifti_reader.h"
#include "classify/io/volume_io.h"
#include "support/largest_allocation.h"
#include "support/test_nrrd_support.h"
#include "support/test_support.h"

using namespace tfwb;
using namespace tfwb::test;

namespace {

constexpr std::size_t kSmallAllocation = std::size_t{16} << 20;  // the largest allocation a read may make

std::string gzip_text(const std::string& data) {
  const auto gz = gzip_bytes(std::span(reinterpret_cast<const std::byte*>(data.data()), data.size()));
  return std::string(reinterpret_cast<const char*>(gz.data()), gz.size());
}

// 48 MiB of zeros as 48 gzip members of 1 MiB each (gzip allows concatenated members): a stream
// far longer than the data it follows, made quickly.
std::string long_zero_members() {
  static const std::string member = gzip_text(std::string(std::size_t{1} << 20, '\0'));
  std::string stream;
  for (int i = 0; i < 48; ++i) stream += member;
  return stream;
}

std::string ramp(std::size_t n) {
  std::string bytes(n, '\0');
  for (std::size_t i = 0; i < n; ++i) bytes[i] = static_cast<char>(i * 7 + 1);
  return bytes;
}

// A little-endian NIfTI-1 single file header (vox_offset 352) for a uint8 volume, and its
// extension flag: the data follow.
std::string nii_header(std::int16_t nx, std::int16_t ny, std::int16_t nz) {
  std::string h(352, '\0');
  auto put = [&](std::size_t at, auto value) { std::memcpy(h.data() + at, &value, sizeof value); };
  put(0, std::int32_t{348});
  const std::int16_t dim[8] = {3, nx, ny, nz, 1, 1, 1, 1};
  for (std::size_t i = 0; i < 8; ++i) put(40 + 2 * i, dim[i]);
  put(70, std::int16_t{2});  // DT_UINT8
  put(72, std::int16_t{8});
  for (std::size_t i = 0; i < 4; ++i) put(76 + 4 * i, 1.0f);
  put(108, 352.0f);
  std::memcpy(h.data() + 344, "n+1", 4);
  return h;
}

template <class Read>
Error error_without_allocating(const Read& read) {
  Error error("", "", "");
  const std::size_t largest = largest_allocation([&] { error = capture_error(read); });
  EXPECT_LT(largest, kSmallAllocation) << "the refusal allocated " << largest << " bytes at once: " << error.what();
  EXPECT_FALSE(contains(error.what(), "std::")) << error.what();
  return error;
}

// A zlib stream (what MetaIO writes for CompressedData = True) of `data`.
std::string zlib_text(const std::string& data) {
  uLongf size = compressBound(static_cast<uLong>(data.size()));
  std::string out(size, '\0');
  EXPECT_EQ(compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(data.data()),
                      static_cast<uLong>(data.size()), 6),
            Z_OK);
  out.resize(size);
  return out;
}

}  // namespace

TEST(ReaderDataBoundsNifti, GzipStreamLongerThanTheDataIsInflatedOnlyUpToIt) {
  TempDir dir;
  const std::string path = (dir / "long.nii.gz").string();
  write_bytes(path, gzip_text(nii_header(4, 3, 2) + ramp(24)) + long_zero_members());
  Volume volume = Volume({1, 1, 1}, ScalarType::U8, {1, 1, 1}, {0, 0, 0}, "");
  const std::size_t largest = largest_allocation([&] { volume = read_nifti(path); });
  EXPECT_LT(largest, kSmallAllocation);
  ASSERT_EQ(volume.byte_size(), 24u);
  EXPECT_EQ(std::memcmp(volume.bytes().data(), ramp(24).data(), 24), 0);
}

TEST(ReaderDataBoundsNifti, GzipThatCannotHoldTheDeclaredDataIsRefusedBeforeAllocating) {
  TempDir dir;
  const std::string path = (dir / "big.nii.gz").string();
  write_bytes(path, gzip_text(nii_header(1024, 1024, 256) + ramp(24)));
  const Error e = error_without_allocating([&] { read_nifti(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_TRUE(contains(e.message(), "the header needs 268435456 bytes")) << e.what();
  EXPECT_TRUE(contains(e.message(), "at most")) << e.what();
}

TEST(ReaderDataBoundsNifti, GzipShortOfTheDeclaredDataSaysWhatItHeld) {
  TempDir dir;
  // 4 MiB declared, 1 MiB of noise given (it does not compress): within deflate's bound, so only
  // inflating finds it short.
  std::string noise(std::size_t{1} << 20, '\0');
  std::uint32_t state = 12345;
  for (char& c : noise) c = static_cast<char>((state = state * 1664525u + 1013904223u) >> 24);
  const std::string path = (dir / "short.nii.gz").string();
  write_bytes(path, gzip_text(nii_header(1024, 1024, 4) + noise));
  const Error e = capture_error([&] { read_nifti(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_TRUE(contains(e.message(), "the header needs 4194304 bytes")) << e.what();
  EXPECT_TRUE(contains(e.message(), "the file holds 1048576 after it")) << e.what();
}

TEST(ReaderDataBoundsMetaImage, RawDataLengthIsCheckedBeforeTheVolumeIsAllocated) {
  TempDir dir;
  const std::string head = "NDims = 3\nDimSize = 1024 1024 256\nElementType = MET_UCHAR\n";
  const std::string mha = (dir / "big.mha").string();
  write_bytes(mha, head + "ElementDataFile = LOCAL\n" + ramp(24));
  Error e = error_without_allocating([&] { read_metaimage(mha); });
  EXPECT_EQ(e.file(), mha);
  EXPECT_TRUE(contains(e.message(), "data is short: DimSize and ElementType need 268435456 bytes, the file holds 24"))
      << e.what();
  write_bytes(dir / "big.raw", ramp(24));
  write_bytes(dir / "big.mhd", head + "ElementDataFile = big.raw\n");
  e = error_without_allocating([&] { read_metaimage((dir / "big.mhd").string()); });
  EXPECT_EQ(e.file(), (dir / "big.raw").string());
  EXPECT_TRUE(contains(e.message(), "need 268435456 bytes, the file holds 24")) << e.what();
  // Text data: certainly short when the file has fewer bytes than values.
  write_bytes(mha, head + "BinaryData = False\nElementDataFile = LOCAL\n1 2 3\n");
  e = error_without_allocating([&] { read_metaimage(mha); });
  EXPECT_TRUE(contains(e.message(), "text data holds 3 values but DimSize needs 268435456")) << e.what();
}

TEST(ReaderDataBoundsMetaImage, ZlibThatCannotHoldTheDeclaredDataIsRefusedBeforeAllocating) {
  TempDir dir;
  const std::string mha = (dir / "big.mha").string();
  write_bytes(mha, "NDims = 3\nDimSize = 1024 1024 256\nElementType = MET_UCHAR\nCompressedData = True\n"
                   "ElementDataFile = LOCAL\n" + zlib_text(ramp(24)));
  const Error e = error_without_allocating([&] { read_metaimage(mha); });
  EXPECT_EQ(e.file(), mha);
  EXPECT_TRUE(contains(e.message(), "need 268435456 bytes, but")) << e.what();
  EXPECT_TRUE(contains(e.message(), "can hold at most")) << e.what();
}

TEST(ReaderDataBoundsMetaImage, ZlibLongerThanDeclaredIsReadUpToTheDeclaredBytes) {
  TempDir dir;
  const std::string mha = (dir / "long.mha").string();
  write_bytes(mha, "NDims = 3\nDimSize = 4 3 2\nElementType = MET_UCHAR\nCompressedData = True\n"
                   "ElementDataFile = LOCAL\n" + zlib_text(ramp(24) + std::string(std::size_t{8} << 20, '\0')));
  Volume volume = Volume({1, 1, 1}, ScalarType::U8, {1, 1, 1}, {0, 0, 0}, "");
  const std::size_t largest = largest_allocation([&] { volume = read_metaimage(mha); });
  EXPECT_LT(largest, kSmallAllocation);
  EXPECT_EQ(std::memcmp(volume.bytes().data(), ramp(24).data(), 24), 0);
}

TEST(ReaderDataBounds, StandardLibraryFailuresBecomeAnErrorNamingTheFile) {
  const Error memory = capture_error([] { read_guarded("v.nrrd", []() -> Volume { throw std::bad_alloc(); }); });
  EXPECT_EQ(memory.file(), "v.nrrd");
  EXPECT_EQ(memory.message(), "not enough memory to read this volume");
  const Error length = capture_error(
      [] { read_guarded("v.mha", []() -> Volume { throw std::length_error("cannot create std::vector larger than max_size()"); }); });
  EXPECT_EQ(length.file(), "v.mha");
  EXPECT_FALSE(contains(length.what(), "std::")) << length.what();
}
