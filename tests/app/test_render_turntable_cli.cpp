// `tfwb render --turntable N`: frame k is the image `tfwb render --azimuth a0 + 360 k / N` gives,
// byte for byte; the frames' names and the video's frames; and the refusals, which leave no
// frame behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <string>

#include "render/image/image_io.h"
#include "support/refusal.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

namespace fs = std::filesystem;
using test::render_cmd;

std::size_t entries(const fs::path& folder) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(folder)) ++n;
  return n;
}

// Shaded preint with shadows: every table and texture of the scene is made once and reused.
const std::string kScene = "--size 40x30 --mode preint --shade --lighting shadows --background 0.1,0.2,0.3";

TEST(RenderTurntableCli, FrameKIsTheRenderAtTheAzimuthAdvancedByAQuarterTurn) {
  test::TempDir dir;
  const auto r = test::run_command(render_cmd(kScene + " --azimuth 25 --turntable 4 -o " + (dir / "t_%03d.png").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("wrote " + (dir / "t_000.png").string() + " .. " + (dir / "t_003.png").string() + " (4 frames): 40x30 preint shaded"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(entries(dir.path()), 4u);
  for (int k = 0; k < 4; ++k) {
    const std::string single = (dir / ("single_" + std::to_string(k) + ".png")).string();
    const auto s = test::run_command(render_cmd(kScene + " --azimuth " + std::to_string(25 + 90 * k) + " -o " + single));
    ASSERT_EQ(s.exit_code, 0) << s.output;
    const std::string frame = test::read_text(dir / ("t_00" + std::to_string(k) + ".png"));
    ASSERT_FALSE(frame.empty());
    EXPECT_EQ(frame, test::read_text(single)) << "frame " << k;
  }
  // The frames differ: the camera turned.
  EXPECT_NE(test::read_text(dir / "t_000.png"), test::read_text(dir / "t_001.png"));
}

// --view +x starts at the orbit looking along +x: azimuth 180, elevation 0 (16-bit PNGs).
TEST(RenderTurntableCli, AViewStartsTheTurnLookingThatWay) {
  test::TempDir dir;
  const auto r = test::run_command(render_cmd("--size 32x32 --bit-depth 16 --view +x --turntable 2 -o " + (dir / "v%d.png").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const auto& [k, azimuth] : {std::pair{0, "180"}, std::pair{1, "360"}}) {
    const std::string single = (dir / ("s" + std::to_string(k) + ".png")).string();
    ASSERT_EQ(test::run_command(render_cmd("--size 32x32 --bit-depth 16 --elevation 0 --azimuth " + std::string(azimuth) +
                                           " -o " + single)).exit_code,
              0);
    EXPECT_EQ(test::read_text(dir / ("v" + std::to_string(k) + ".png")), test::read_text(single)) << "frame " << k;
  }
}

TEST(RenderTurntableCli, TheCpuReferenceTurnsToo) {
  test::TempDir dir;
  const auto r = test::run_command(render_cmd("--size 16x16 --mode mip --reference --reference-step 0.5 --turntable 2 -o " +
                                              (dir / "r%d.png").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("(2 frames): 16x16 mip, CPU reference"), std::string::npos) << r.output;
  const std::string single = (dir / "s.png").string();
  ASSERT_EQ(test::run_command(render_cmd("--size 16x16 --mode mip --reference --reference-step 0.5 --azimuth 210 -o " + single))
                .exit_code,
            0);
  EXPECT_EQ(test::read_text(dir / "r1.png"), test::read_text(single));
}

TEST(RenderTurntableCli, WritesAVideoOfEveryFrameAtTheChosenSize) {
  test::TempDir dir;
  const std::string video = (dir / "turn.avi").string();
  const auto r = test::run_command(render_cmd("--size 64x48 --turntable 5 --fps 12 -o " + video));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("wrote " + video + " (5 frames, MJPG, 12 fps): 64x48"), std::string::npos) << r.output;
  EXPECT_EQ(entries(dir.path()), 1u);
  cv::VideoCapture capture(video, cv::CAP_FFMPEG);
  ASSERT_TRUE(capture.isOpened());
  int count = 0;
  for (cv::Mat frame; capture.read(frame); ++count) {
    EXPECT_EQ(frame.cols, 64);
    EXPECT_EQ(frame.rows, 48);
  }
  EXPECT_EQ(count, 5);
}

TEST(RenderTurntableCli, RefusesWhatATurntableCannotBe) {
  test::TempDir dir;
  const std::string pattern = (dir / "f_%d.png").string();
  const fs::path first = dir / "f_0.png";
  test::expect_refused(render_cmd("--turntable 0 -o " + pattern), "--turntable needs at least 1 frame, got 0", first);
  test::expect_refused(render_cmd("--turntable 3 -o " + (dir / "f.png").string()),
                       (dir / "f.png").string() + ": -o: names no frame number", dir / "f.png");
  test::expect_refused(render_cmd("--turntable 3 -o " + (dir / "f_%d_%d.png").string()), "has 2 conversions");
  test::expect_refused(render_cmd("--turntable 3 -o " + (dir / "f_%s.png").string()), "is not an integer one");
  test::expect_refused(render_cmd("--turntable 3 --float " + (dir / "a.pfm").string() + " -o " + pattern),
                       "--float excludes --turntable", first);
  test::expect_refused(render_cmd("--turntable 3 --error-vs-reference -o " + pattern), "excludes --turntable", first);
  test::expect_refused(render_cmd("--fps 10 -o " + (dir / "a.png").string()), "--fps is for --turntable videos", dir / "a.png");
  test::expect_refused(render_cmd("--codec MJPG -o " + (dir / "a.png").string()), "--codec is for --turntable videos");
  test::expect_refused(render_cmd("--turntable 2 --fps 0 -o " + (dir / "m.avi").string()), "--fps expects frames per second",
                       dir / "m.avi");
  test::expect_refused(render_cmd("--turntable 2 --codec ZZZZ -o " + (dir / "m.avi").string()),
                       (dir / "m.avi").string() + ": -o: OpenCV's FFmpeg writer cannot write a .avi video with codec ZZZZ",
                       dir / "m.avi");
  test::expect_refused(render_cmd("--turntable 2 --bit-depth 16 -o " + (dir / "m.mp4").string()), "videos are 8-bit");
  test::expect_refused(render_cmd("--turntable 2 -o " + (dir / "none" / "f%d.png").string()),
                       (dir / "none" / "f0.png").string() + ": -o: cannot write: the folder");
  EXPECT_EQ(entries(dir.path()), 0u);  // nothing written, no temporaries
}

// Frame 3's name is a folder: the run stops before drawing, naming it, and writes no frame.
TEST(RenderTurntableCli, AFrameNameThatIsAFolderLeavesNoFrames) {
  test::TempDir dir;
  fs::create_directory(dir / "f_3.png");
  test::expect_refused(render_cmd("--turntable 6 -o " + (dir / "f_%d.png").string()),
                       (dir / "f_3.png").string() + ": -o: is a folder", dir / "f_0.png");
  EXPECT_EQ(entries(dir.path()), 1u);
}

TEST(RenderTurntableCli, AnUnwritableFolderIsRefused) {
  test::TempDir dir;
  fs::create_directory(dir / "ro");
  fs::permissions(dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  // Root writes into read-only folders: a read-only mount instead, where there is one.
  fs::path folder = dir / "ro";
  if (::access(folder.c_str(), W_OK) == 0) folder = "/proc/sys";
  if (::access(folder.c_str(), W_OK) == 0) GTEST_SKIP() << "no folder here refuses this user's writes";
  test::expect_refused(render_cmd("--turntable 2 -o " + (folder / "m.mkv").string()),
                       (folder / "m.mkv").string() + ": -o: cannot write into " + folder.string(), folder / "m.mkv");
  test::expect_refused(render_cmd("--turntable 2 -o " + (folder / "f%d.png").string()),
                       (folder / "f0.png").string() + ": -o: cannot write into " + folder.string(), folder / "f0.png");
  fs::permissions(dir / "ro", fs::perms::owner_all);
}

}  // namespace
}  // namespace tfwb
