// The numbered and listed data file names of NRRD and MetaImage are bounded whatever a header
// asks for: at most 1,000,000 files and 64 MiB of names. A 2 KB NRRD whose pattern made
// 16,777,216 names of 2,000 characters took 7.4 GB and ended in "std::bad_alloc"; MetaImage had
// no cap at all. Each is now refused at once, naming the file, the line and the bound.
#include <gtest/gtest.h>

#include <string>

#include "classify/error.h"
#include "classify/io/metaimage_reader.h"
#include "classify/io/nrrd_reader.h"
#include "support/test_nrrd_support.h"
#include "support/test_support.h"

using namespace tfwb;
using namespace tfwb::test;

namespace {

const std::string kU8Fields = "type: uchar\ndimension: 3\nsizes: 2 3 4\nencoding: raw\n";

Error nrrd_error(const TempDir& dir, const std::string& name, const std::string& text) {
  write_bytes(dir / name, text);
  return capture_error([&] { read_nrrd((dir / name).string()); });
}

Error metaimage_error(const TempDir& dir, const std::string& name, const std::string& text) {
  write_bytes(dir / name, text);
  return capture_error([&] { read_metaimage((dir / name).string()); });
}

}  // namespace

TEST(DataFileNameBounds, NrrdPatternOfSixteenMillionLongNamesIsRefusedByItsCount) {
  TempDir dir;
  const std::string pattern = std::string(2000, 'n') + "%d";
  const Error e = nrrd_error(dir, "many.nhdr", "NRRD0004\n" + kU8Fields + "data file: " + pattern + " 1 16777216 1\n");
  EXPECT_EQ(e.file(), (dir / "many.nhdr").string());
  EXPECT_EQ(e.position(), "line 6");
  EXPECT_TRUE(contains(e.message(), "16777216 data files is more than this reader accepts (at most 1000000)"))
      << e.what();
}

TEST(DataFileNameBounds, NrrdPatternWithinTheCountIsRefusedByItsNamesBytes) {
  TempDir dir;
  // 999,999 names of 2,000 characters would be 2 GB of names; the bound stops after 64 MiB.
  const std::string pattern = std::string(2000, 'n') + "%d";
  const Error e = nrrd_error(dir, "long.nhdr", "NRRD0004\n" + kU8Fields + "data file: " + pattern + " 1 999999 1\n");
  EXPECT_EQ(e.position(), "line 6");
  EXPECT_TRUE(contains(e.message(), "data file names come to more than 64 MiB")) << e.what();
}

TEST(DataFileNameBounds, NrrdListOfMoreThanAMillionNamesIsRefused) {
  TempDir dir;
  std::string names;
  names.reserve(3'000'004);
  for (int i = 0; i < 1'000'001; ++i) names += "a\n";
  const Error e = nrrd_error(dir, "list.nhdr", "NRRD0004\n" + kU8Fields + "data file: LIST\n" + names);
  EXPECT_EQ(e.file(), (dir / "list.nhdr").string());
  EXPECT_TRUE(contains(e.message(), "more than 1000000 data files")) << e.what();
}

TEST(DataFileNameBounds, MetaImagePatternAndListCountsAreBounded) {
  TempDir dir;
  const std::string head = "NDims = 3\nDimSize = 2 2 16777216\nElementType = MET_UCHAR\n";
  Error e = metaimage_error(dir, "p.mhd", head + "ElementDataFile = " + std::string(2000, 'n') + "%d.raw 1 16777216 1\n");
  EXPECT_EQ(e.file(), (dir / "p.mhd").string());
  EXPECT_EQ(e.position(), "line 4");
  EXPECT_TRUE(contains(e.message(), "DimSize calls for 16777216 data files; this reader accepts at most 1000000"))
      << e.what();
  e = metaimage_error(dir, "l.mhd", head + "ElementDataFile = LIST\na.raw\n");
  EXPECT_EQ(e.position(), "line 4");
  EXPECT_TRUE(contains(e.message(), "16777216 data files")) << e.what();
}

TEST(DataFileNameBounds, MetaImagePatternNamesBytesAreBounded) {
  TempDir dir;
  const Error e = metaimage_error(dir, "p.mhd",
                                  "NDims = 3\nDimSize = 1 1 999999\nElementType = MET_UCHAR\nElementDataFile = " +
                                      std::string(2000, 'n') + "%d.raw 1 999999 1\n");
  EXPECT_EQ(e.position(), "line 4");
  EXPECT_TRUE(contains(e.message(), "data file names come to more than 64 MiB")) << e.what();
}
