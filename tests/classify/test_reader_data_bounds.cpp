// What the readers allocate is bounded by what the header declares, and checked against the data
// before the volume is allocated wherever the file's size tells: a ~100-byte NRRD declaring
// gigabytes allocated them before "data too short"; gzip and zlib streams were inflated without a
// bound (past the declared data, or into a buffer sized by a huge byte skip). The small malicious
// files are written here; each read must fail (or succeed) at once, with a message naming the file,
// and without allocating what the header declares (the largest single allocation stays small).
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/metaimage_reader.h"
#include "classify/io/nifti_reader.h"
#include "classify/io/nrrd_reader.h"
#include "classify/io/volume_io.h"
#include "support/largest_allocation.h"
#include "support/test_nrrd_support.h"
#include "support/test_support.h"

using namespace tfwb;
using namespace tfwb::test;

namespace {

constexpr std::size_t kDeclaredBytes = std::size_t{256} << 20;  // what the malicious headers declare
constexpr std::size_t kSmallAllocation = std::size_t{16} << 20;  // the largest allocation a read may make
const std::string kDeclaredSizes = "sizes: 1024 1024 256\n";       // 256 MiB of uchar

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

template <class Read>
Error error_without_allocating(const Read& read) {
  Error error("", "", "");
  const std::size_t largest = largest_allocation([&] { error = capture_error(read); });
  EXPECT_LT(largest, kSmallAllocation) << "the refusal allocated " << largest << " bytes at once: " << error.what();
  EXPECT_FALSE(contains(error.what(), "std::")) << error.what();
  return error;
}

}  // namespace

TEST(ReaderDataBounds, NrrdRawDataLengthIsCheckedBeforeTheVolumeIsAllocated) {
  TempDir dir;
  const std::string path = (dir / "big.nrrd").string();
  write_bytes(path, "NRRD0004\ntype: uchar\ndimension: 3\n" + kDeclaredSizes + "encoding: raw\n\n" + ramp(24));
  Error e = error_without_allocating([&] { read_nrrd(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_TRUE(contains(e.message(), "expected 268435456 bytes but found 24")) << e.what();
  // Detached, after a byte skip: the data file is named.
  write_bytes(dir / "big.raw", ramp(100));
  write_bytes(dir / "big.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\n" + kDeclaredSizes +
                                    "encoding: raw\nbyte skip: 10\ndata file: big.raw\n");
  e = error_without_allocating([&] { read_nrrd((dir / "big.nhdr").string()); });
  EXPECT_EQ(e.file(), (dir / "big.raw").string());
  EXPECT_TRUE(contains(e.message(), "expected 268435456 bytes but found 90 bytes after skipping 10 bytes")) << e.what();
}

TEST(ReaderDataBounds, NrrdGzipThatCannotHoldTheDeclaredDataIsRefusedBeforeInflating) {
  TempDir dir;
  const std::string path = (dir / "big.nrrd").string();
  write_bytes(path, "NRRD0004\ntype: uchar\ndimension: 3\n" + kDeclaredSizes + "encoding: gzip\n\n" +
                        gzip_text(ramp(24)));
  const Error e = error_without_allocating([&] { read_nrrd(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_TRUE(contains(e.message(), "expected 268435456 bytes")) << e.what();
  EXPECT_TRUE(contains(e.message(), "can hold at most")) << e.what();
}

TEST(ReaderDataBounds, NrrdGzipHugeByteSkipSizesNoBuffer) {
  TempDir dir;
  const std::string path = (dir / "skip.nrrd").string();
  write_bytes(path, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: gzip\nbyte skip: 9223372036854775000\n\n" +
                        gzip_text(ramp(24)));
  const Error e = error_without_allocating([&] { read_nrrd(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_TRUE(contains(e.message(), "after skipping 9223372036854775000 bytes")) << e.what();
  EXPECT_TRUE(contains(e.message(), "can hold at most")) << e.what();
  // A skip the stream could hold but does not: the count inflated is said.
  write_bytes(path, "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: gzip\nbyte skip: 20000\n\n" +
                        gzip_text(ramp(24)));
  const Error short_skip = capture_error([&] { read_nrrd(path); });
  EXPECT_TRUE(contains(short_skip.message(), "the gzip data hold 24 bytes")) << short_skip.what();
}

TEST(ReaderDataBounds, NrrdGzipByteSkipMinusOneKeepsOnlyTheLastBytesOfALongStream) {
  TempDir dir;
  // 48 MiB of zeros, then the 24 data bytes: -1 takes the last 24.
  write_bytes(dir / "tail.raw.gz", long_zero_members() + gzip_text(ramp(24)));
  write_bytes(dir / "tail.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: gzip\nbyte skip: -1\n"
                                 "data file: tail.raw.gz\n");
  Volume volume = Volume({1, 1, 1}, ScalarType::U8, {1, 1, 1}, {0, 0, 0}, "");
  const std::size_t largest = largest_allocation([&] { volume = read_nrrd((dir / "tail.nhdr").string()); });
  EXPECT_LT(largest, kSmallAllocation);
  ASSERT_EQ(volume.byte_size(), 24u);
  EXPECT_EQ(std::memcmp(volume.bytes().data(), ramp(24).data(), 24), 0);
}

TEST(ReaderDataBounds, NrrdGzipLongerThanDeclaredIsReadUpToTheDeclaredBytes) {
  TempDir dir;
  write_bytes(dir / "long.nrrd", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: gzip\n\n" +
                                     gzip_text(ramp(24)) + long_zero_members());
  Volume volume = Volume({1, 1, 1}, ScalarType::U8, {1, 1, 1}, {0, 0, 0}, "");
  const std::size_t largest = largest_allocation([&] { volume = read_nrrd((dir / "long.nrrd").string()); });
  EXPECT_LT(largest, kSmallAllocation);
  EXPECT_EQ(std::memcmp(volume.bytes().data(), ramp(24).data(), 24), 0);
}

TEST(ReaderDataBounds, NrrdAsciiAndHexCertainlyShortAreCountedNotAllocated) {
  TempDir dir;
  const std::string path = (dir / "text.nrrd").string();
  write_bytes(path, "NRRD0004\ntype: uchar\ndimension: 3\n" + kDeclaredSizes + "encoding: ascii\n\n1 2 3\n4");
  Error e = error_without_allocating([&] { read_nrrd(path); });
  EXPECT_EQ(e.file(), path);
  EXPECT_EQ(e.position(), "line 8");
  EXPECT_TRUE(contains(e.message(), "expected 268435456 ascii values but found 4")) << e.what();
  write_bytes(path, "NRRD0004\ntype: uchar\ndimension: 3\n" + kDeclaredSizes + "encoding: hex\n\n0102 03\n");
  e = error_without_allocating([&] { read_nrrd(path); });
  EXPECT_TRUE(contains(e.message(), "expected 268435456 bytes of hex data but found 3 bytes")) << e.what();
}
