// Commands with several outputs check every destination before they write any: a bad second
// output once destroyed or replaced the first (preset bake -o b.png --csv /nonexistent/b.csv
// deleted an existing b.png; render -o o.png --float /nonexistent/o.pfm replaced o.png; render
// --progressive replaced o.png when its _interactive file could not be written; histogram -o
// /nonexistent/h.png --csv h.csv created h.csv). Run as the real executable.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/test_support.h"

namespace fs = std::filesystem;
using namespace tfwb;

namespace {

const std::string kOld = "the user's earlier file";

// The path in single quotes for the shell (appended piece by piece: GCC 12 warns falsely on
// "'" + string).
std::string q(const fs::path& p) {
  std::string quoted("'");
  quoted.append(p.string()).append("'");
  return quoted;
}

// Runs `args` (after "tfwb "), which must fail naming `named`, with `kept` unchanged and
// `absent` not created.
void expect_nothing_written(const std::string& args, const std::string& named, const fs::path& kept,
                            const fs::path& absent = {}) {
  const auto r = test::run_command(test::tfwb_exe() + " " + args + " 2>&1");
  EXPECT_NE(r.exit_code, 0) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(named), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("nothing was written"), std::string::npos) << r.output;
  EXPECT_EQ(test::read_text(kept), kOld) << args;
  if (!absent.empty()) {
    EXPECT_FALSE(fs::exists(absent)) << args;
  }
}

}  // namespace

TEST(CliOutputs, ABadSecondOutputLeavesTheFirstAlone) {
  test::TempDir dir;
  const fs::path missing = dir / "no-such-folder";
  for (const char* name : {"b.png", "o.png", "h.csv"}) test::write_text(dir / name, kOld);

  expect_nothing_written("preset bake " + q(fs::path(TFWB_SOURCE_DIR) / "presets/engine_block.json") + " -o " +
                             q(dir / "b.png") + " --csv " + q(missing / "b.csv"),
                         (missing / "b.csv").string(), dir / "b.png");
  expect_nothing_written("render synthetic:sphere:16 --size 16x16 -o " + q(dir / "o.png") + " --float " +
                             q(missing / "o.pfm"),
                         (missing / "o.pfm").string(), dir / "o.png");
  expect_nothing_written("histogram synthetic:sphere:16 -o " + q(missing / "h.png") + " --csv " + q(dir / "h.csv"),
                         (missing / "h.png").string(), dir / "h.csv");
  expect_nothing_written("histogram synthetic:sphere:16 -o " + q(missing / "h.png") + " --csv " + q(dir / "new.csv"),
                         (missing / "h.png").string(), dir / "b.png", dir / "new.csv");
}

TEST(CliOutputs, AProgressiveRenderChecksItsInteractiveFileFirst) {
  test::TempDir dir;
  test::write_text(dir / "o.png", kOld);
  fs::create_directory(dir / "o_interactive.png");  // where the interactive frame would go
  const auto r = test::run_command(test::tfwb_exe() + " render synthetic:sphere:16 --size 16x16 --progressive -o " +
                                   q(dir / "o.png") + " 2>&1");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("o_interactive.png"), std::string::npos) << r.output;
  EXPECT_EQ(test::read_text(dir / "o.png"), kOld);
}

TEST(CliOutputs, AnEmptyNameOrTwoOptionsNamingOneFileAreRefused) {
  test::TempDir dir;
  const auto empty = test::run_command(test::tfwb_exe() + " render synthetic:sphere:16 --size 16x16 -o '' 2>&1");
  EXPECT_NE(empty.exit_code, 0);
  EXPECT_NE(empty.output.find("-o names no file"), std::string::npos) << empty.output;
  const auto same = test::run_command(test::tfwb_exe() + " histogram synthetic:sphere:16 -o " + q(dir / "h.png") +
                                      " --csv " + q(dir / "." / "h.png") + " 2>&1");
  EXPECT_NE(same.exit_code, 0);
  EXPECT_NE(same.output.find("--csv and -o name the same file"), std::string::npos) << same.output;
  EXPECT_FALSE(fs::exists(dir / "h.png"));
}
