// `tfwb bench preint` at a tiny size: the table it prints and writes has its rows and columns,
// its errors are finite, and the reference's own error is 0. Timings are not asserted.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/test_support.h"

namespace tfwb {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
  if (!line.empty() && line.back() == ',') cells.push_back("");
  return cells;
}

TEST(BenchPreintCli, TableShapeFiniteErrorsAndAReferenceOfErrorZero) {
  test::TempDir dir;
  const auto csv = dir / "preint.csv";
  const auto r = test::run_command(test::tfwb_exe() + " bench preint --sizes 16,20 --repeats 2 --error-grid 8 --csv " +
                                   csv.string() + " 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::istringstream in(test::read_text(csv));
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  ASSERT_EQ(line, "kind,tf,n,method,median_ms,min_ms,cpu_median_ms,max_abs_error,mean_abs_error,repeats");
  std::set<std::string> builds, updates;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line);
    ASSERT_EQ(cells.size(), header.size()) << line;
    std::map<std::string, std::string> row;
    for (std::size_t i = 0; i < header.size(); ++i) row[header[i]] = cells[i];
    EXPECT_GE(std::stod(row["median_ms"]), std::stod(row["min_ms"])) << line;
    EXPECT_GE(std::stod(row["cpu_median_ms"]), 0.0) << line << ": one thread, so its CPU time is measured";
    EXPECT_EQ(row["repeats"], "2") << line;
    if (row["kind"] == "update") {
      updates.insert(row["tf"] + " " + row["n"] + " " + row["method"]);
      EXPECT_EQ(row["max_abs_error"], "") << "an update is timed, not compared";
      continue;
    }
    ASSERT_EQ(row["kind"], "build") << line;
    builds.insert(row["tf"] + " " + row["n"] + " " + row["method"]);
    const double max_abs = std::stod(row["max_abs_error"]), mean_abs = std::stod(row["mean_abs_error"]);
    EXPECT_TRUE(std::isfinite(max_abs) && std::isfinite(mean_abs)) << line;
    EXPECT_LE(mean_abs, max_abs) << line;
    if (row["method"] == "reference") {
      EXPECT_EQ(max_abs, 0.0) << line;
      EXPECT_EQ(mean_abs, 0.0) << line;
    }
  }
  EXPECT_EQ(builds.size(), 4u * 2u * 3u) << "4 TFs x 2 sizes x 3 methods";
  std::set<std::string> expected_updates;
  for (const char* tf : {"smooth", "smooth-indirect"})
    for (const char* n : {"16", "20"})
      for (const char* m : {"exact", "approx"}) expected_updates.insert(std::string(tf) + " " + n + " " + m);
  EXPECT_EQ(updates, expected_updates);
  // The printed table: a header line and one line per row.
  EXPECT_NE(r.output.find("kind    tf                  N method    median_ms     min_ms     cpu_ms    max_abs   mean_abs"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("build   opaque             20 reference"), std::string::npos) << r.output;
}

TEST(BenchPreintCli, BadOptionsAreRefusedByName) {
  for (const auto& [args, message] : {std::pair{"--sizes 8", "--sizes takes whole table sizes from 16 to 4096, got 8"},
                                      std::pair{"--tfs smooth,flat", "--tfs takes smooth, spike, opaque and smooth-indirect, got 'flat'"},
                                      std::pair{"--repeats 0", "--repeats must be at least 1"},
                                      std::pair{"--step 0", "--step must be in (0, 1e6] l0"},
                                      std::pair{"--error-grid 1", "--error-grid must be at least 2 nodes"},
                                      std::pair{"--threads -1", "--threads must be 0 (every core) or more"},
                                      std::pair{"--reference-max -1", "--reference-max must be 0 (never) or more nodes"}}) {
    const auto r = test::run_command(test::tfwb_exe() + " bench preint " + args + " 2>&1");
    EXPECT_NE(r.exit_code, 0) << args;
    EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  }
}

}  // namespace
}  // namespace tfwb
