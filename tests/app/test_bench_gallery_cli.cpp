// `tfwb bench gallery` on a small volume: it reports the runs' median, the thumbnails' error
// against the document's rate and the machine; bad options fail with a message.
#include <gtest/gtest.h>

#include <string>

#include "support/test_support.h"

using tfwb::test::run_command;
using tfwb::test::tfwb_exe;

TEST(BenchGalleryCli, ReportsTheMedianTheThumbnailErrorAndTheMachine) {
  const auto r = run_command(tfwb_exe() + " bench gallery synthetic:phantom:32 --count 6 --clusters 2 --size 24 --repeats 2 2>&1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("run 2: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("6 thumbnails of 24 x 24 at 0.5 samples/voxel, 2 shown: median "), std::string::npos) << r.output;
  const auto rmse = tfwb::test::number_after(r.output, "same mode (post): mean ");
  ASSERT_TRUE(rmse.has_value()) << r.output;
  EXPECT_GE(*rmse, 0.0);
  EXPECT_LT(*rmse, 0.5);
  EXPECT_NE(r.output.find("machine: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("load average "), std::string::npos) << r.output;
}

TEST(BenchGalleryCli, BadOptionsFailWithAMessage) {
  const auto repeats = run_command(tfwb_exe() + " bench gallery synthetic:phantom:32 --repeats 0 2>&1");
  EXPECT_NE(repeats.exit_code, 0);
  EXPECT_NE(repeats.output.find("--repeats must be at least 1"), std::string::npos) << repeats.output;
  const auto clusters = run_command(tfwb_exe() + " bench gallery synthetic:phantom:32 --count 3 --clusters 4 2>&1");
  EXPECT_NE(clusters.exit_code, 0);
  EXPECT_NE(clusters.output.find("shows 1 to count (3) TFs, asked for 4"), std::string::npos) << clusters.output;
  const auto from = run_command(tfwb_exe() + " bench gallery synthetic:phantom:32 --from /nonexistent/start.json 2>&1");
  EXPECT_NE(from.exit_code, 0);
  EXPECT_NE(from.output.find("/nonexistent/start.json"), std::string::npos) << from.output;
}
