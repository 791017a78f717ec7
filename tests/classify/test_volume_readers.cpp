// The table of volume readers load_volume chooses from: every suffix belongs to one reader, a
// file is matched by its ending whatever its case, and the unknown-format message lists what the
// table reads.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "classify/error.h"
#include "classify/io/volume_io.h"
#include "classify/io/text_parse.h"
#include "classify/io/volume_readers.h"

using namespace tfwb;

TEST(VolumeReaders, EverySuffixBelongsToOneReaderAndIsLowerCase) {
  std::set<std::string> seen;
  ASSERT_FALSE(volume_readers().empty());
  for (const VolumeReader& reader : volume_readers()) {
    EXPECT_FALSE(reader.name.empty());
    EXPECT_NE(reader.read, nullptr) << reader.name;
    ASSERT_FALSE(reader.suffixes.empty()) << reader.name;
    for (std::string_view suffix : reader.suffixes) {
      EXPECT_EQ(suffix.front(), '.') << reader.name;
      for (char c : suffix) EXPECT_FALSE(c >= 'A' && c <= 'Z') << suffix;
      EXPECT_TRUE(seen.insert(std::string(suffix)).second) << suffix << " is registered twice";
      EXPECT_EQ(reader_for("folder/volume" + std::string(suffix)), &reader) << suffix;
    }
  }
}

TEST(VolumeReaders, AFileIsMatchedByItsEndingInAnyCase) {
  ASSERT_NE(reader_for("HEAD.NII.GZ"), nullptr);
  EXPECT_EQ(reader_for("HEAD.NII.GZ")->name, "NIfTI-1");
  EXPECT_EQ(reader_for("a/b.Nhdr")->name, "NRRD");
  EXPECT_EQ(reader_for("scan.mha")->name, "MetaImage");
  EXPECT_EQ(reader_for("scan.vti.bak"), nullptr);
  EXPECT_EQ(reader_for("nrrd"), nullptr);
  EXPECT_TRUE(iends_with("X.RAW", ".raw"));
  EXPECT_FALSE(iends_with("raw", ".raw"));
}

TEST(VolumeReaders, AnUnknownFormatNamesTheFileAndEveryRegisteredSuffix) {
  try {
    load_volume("volume.xyz");
    FAIL() << "an unknown ending was accepted";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("volume.xyz"), std::string::npos) << message;
    for (const VolumeReader& reader : volume_readers())
      for (std::string_view suffix : reader.suffixes) EXPECT_NE(message.find(suffix), std::string::npos) << suffix;
    EXPECT_NE(message.find("synthetic:NAME"), std::string::npos) << message;
  }
  EXPECT_EQ(known_suffixes().find(".nrrd, .nhdr, .nii"), 0u) << known_suffixes();
}
