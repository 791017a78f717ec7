// tfwb render --timings: one line naming each stage the command ran, in the order they ended,
// the first frame's drawing and the total, every time a number of seconds that adds up.
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <string>
#include <vector>

#include "support/test_support.h"

namespace tfwb {
namespace {

struct Stage {
  std::string name;
  double seconds;
};

std::vector<Stage> timings(const std::string& output) {
  const auto at = output.find("timings:");
  if (at == std::string::npos) return {};
  const std::string line = output.substr(at + 8, output.find('\n', at) - at - 8);
  std::vector<Stage> stages;
  const std::regex part(R"(\s*([^;]+?) ([0-9.e+-]+) s;?)");
  for (auto it = std::sregex_iterator(line.begin(), line.end(), part); it != std::sregex_iterator(); ++it)
    stages.push_back({(*it)[1].str(), std::stod((*it)[2].str())});
  return stages;
}

TEST(RenderTimingsCli, NamesEachStageTheDrawingAndTheTotal) {
  const test::TempDir dir;
  const auto r = test::run_command(test::render_cmd("--tf default --shade --mode preint --size 32x32 --timings -o " +
                                                    test::quoted(dir / "out.png")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::vector<Stage> stages = timings(r.output);
  ASSERT_GE(stages.size(), 4u) << r.output;
  std::vector<std::string> names;
  double sum = 0.0;
  for (const Stage& s : stages) {
    names.push_back(s.name);
    EXPECT_GE(s.seconds, 0.0) << s.name;
    if (s.name != "total") sum += s.seconds;
  }
  EXPECT_EQ(names.back(), "total");
  EXPECT_EQ(names[names.size() - 2], "drawing");
  for (const char* stage : {"scalar texture", "pre-integration table"})
    EXPECT_NE(std::find(names.begin(), names.end(), stage), names.end()) << stage << " in " << r.output;
  EXPECT_LE(sum, stages.back().seconds * 1.001 + 1e-3) << "the stages and the drawing fit into the total";

  // Without the option, no such line.
  const auto quiet = test::run_command(test::render_cmd("--size 32x32 -o " + test::quoted(dir / "quiet.png")));
  ASSERT_EQ(quiet.exit_code, 0) << quiet.output;
  EXPECT_EQ(quiet.output.find("timings:"), std::string::npos);
}

}  // namespace
}  // namespace tfwb
