// OutputBatch, behind every command with several outputs (render -o/--float/--progressive's
// interactive files, histogram -o/--csv, preset bake -o/--csv): all outputs replace their
// destinations together, or none does. A failed write, an exception before commit, or a rename
// that fails during commit leaves every existing destination as it was and no temporary behind.
#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>

#include "classify/error.h"
#include "classify/io/output_batch.h"
#include "support/test_support.h"

using namespace tfwb;
namespace fs = std::filesystem;

namespace {

std::size_t entries(const fs::path& folder) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(folder)) ++n;
  return n;
}

}  // namespace

TEST(OutputBatch, CommitReplacesEveryDestination) {
  test::TempDir dir;
  test::write_text(dir / "a.png", "old a");
  OutputBatch batch;
  batch.stage(dir / "a.png", std::string("new a"));
  batch.stage_with(dir / "b.csv", [](const fs::path& p) { test::write_text(p, "new b"); });
  EXPECT_EQ(test::read_text(dir / "a.png"), "old a");  // nothing replaced before commit
  EXPECT_FALSE(fs::exists(dir / "b.csv"));
  batch.commit();
  EXPECT_EQ(test::read_text(dir / "a.png"), "new a");
  EXPECT_EQ(test::read_text(dir / "b.csv"), "new b");
  EXPECT_EQ(entries(dir.path()), 2u);  // no temporaries or backups left
}

TEST(OutputBatch, AFailedStageLeavesEveryDestinationAndNoTemporary) {
  test::TempDir dir;
  test::write_text(dir / "b.png", "old b");
  try {
    OutputBatch batch;
    batch.stage(dir / "b.png", std::string("new b"));
    batch.stage(dir / "missing" / "b.csv", std::string("csv"));
    FAIL() << "a file in a missing folder was staged";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), (dir / "missing" / "b.csv").string());  // the destination, not a temporary
  }
  EXPECT_EQ(test::read_text(dir / "b.png"), "old b");
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(OutputBatch, AnExceptionBeforeCommitWritesNothing) {
  test::TempDir dir;
  test::write_text(dir / "o.png", "old");
  try {
    OutputBatch batch;
    batch.stage(dir / "o.png", std::string("new"));
    batch.stage_with(dir / "o.pfm", [](const fs::path&) { throw std::runtime_error("the writer failed"); });
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(test::read_text(dir / "o.png"), "old");
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(OutputBatch, ARenameThatFailsDuringCommitPutsBackTheReplacedDestinations) {
  test::TempDir dir;
  test::write_text(dir / "o.png", "old png");
  OutputBatch batch;
  batch.stage(dir / "o.png", std::string("new png"));
  batch.stage(dir / "o_interactive.png", std::string("new interactive"));
  // After staging, the second destination becomes a folder that is not empty: its rename fails.
  fs::create_directories(dir / "o_interactive.png" / "inside");
  try {
    batch.commit();
    FAIL() << "a file replaced a folder";
  } catch (const Error& e) {
    EXPECT_EQ(e.file(), (dir / "o_interactive.png").string());
    EXPECT_NE(e.message().find("no output of this command was written"), std::string::npos) << e.what();
  }
  EXPECT_EQ(test::read_text(dir / "o.png"), "old png");
  EXPECT_TRUE(fs::is_directory(dir / "o_interactive.png" / "inside"));
  EXPECT_EQ(entries(dir.path()), 2u);
}

TEST(OutputBatch, ARenameThatFailsRemovesADestinationThatDidNotExist) {
  test::TempDir dir;
  OutputBatch batch;
  batch.stage(dir / "h.csv", std::string("csv"));
  batch.stage(dir / "h.png", std::string("png"));
  fs::create_directories(dir / "h.png" / "inside");
  EXPECT_THROW(batch.commit(), Error);
  EXPECT_FALSE(fs::exists(dir / "h.csv"));
  EXPECT_EQ(entries(dir.path()), 1u);
}
