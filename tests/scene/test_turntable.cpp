// Turntables (scene/turntable.h) without OpenGL: the cameras, the output names and their
// refusals, and the files written together at the end or not at all, for PNG frames and videos
// (read back with OpenCV's VideoCapture).
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <filesystem>
#include <string>
#include <vector>

#include "classify/error.h"
#include "render/image/image_io.h"
#include "scene/turntable.h"
#include "support/expect_error.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

namespace fs = std::filesystem;

std::size_t entries(const fs::path& folder) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(folder)) ++n;
  return n;
}

FrameSettings small_settings(int width, int height) {
  FrameSettings s;
  s.width = width;
  s.height = height;
  return s;
}

// Frame `k`: opaque grey k / 10 in every pixel, so frames can be told apart.
RgbaImage grey_frame(int width, int height, int k) {
  RgbaImage image(width, height);
  for (std::size_t i = 0; i < image.pixel_count(); ++i)
    for (int c = 0; c < 4; ++c) image.pixels[4 * i + c] = c == 3 ? 1.f : 0.1f * static_cast<float>(k);
  return image;
}

TEST(TurntableCamera, AdvancesTheAzimuthByAFractionOfATurn) {
  CameraSpec start;
  start.azimuth_deg = 30.0;
  start.elevation_deg = 20.0;
  start.zoom = 1.5;
  start.pan_mm = {2.0, -1.0};
  for (int k = 0; k < 4; ++k) {
    const CameraSpec c = turntable_camera(start, k, 4);
    EXPECT_EQ(c.azimuth_deg, 30.0 + 90.0 * k);  // exactly: tfwb render --azimuth gives the same frame
    EXPECT_EQ(c.elevation_deg, 20.0);
    EXPECT_EQ(c.zoom, 1.5);
    EXPECT_EQ(c.pan_mm, start.pan_mm);
  }
  EXPECT_DOUBLE_EQ(turntable_camera(start, 7, 36).azimuth_deg, 100.0);
}

// An axis view becomes the orbit looking the same way: its direction from the centre to the eye
// is (cos E cos A, cos E sin A, sin E) = minus the view direction.
TEST(TurntableCamera, AnAxisViewStartsTheOrbitLookingTheSameWay) {
  for (const char* name : {"+x", "-x", "+y", "-y", "+z", "-z"}) {
    const CameraSpec view = *axis_view(name);
    const CameraSpec c = turntable_camera(view, 0, 8);
    EXPECT_FALSE(c.axis.has_value()) << name;
    const double a = c.azimuth_deg * M_PI / 180.0, e = c.elevation_deg * M_PI / 180.0;
    glm::dvec3 forward(0.0);
    forward[view.axis->axis] = view.axis->sign;
    EXPECT_NEAR(std::cos(e) * std::cos(a), -forward.x, 1e-12) << name;
    EXPECT_NEAR(std::cos(e) * std::sin(a), -forward.y, 1e-12) << name;
    EXPECT_NEAR(std::sin(e), -forward.z, 1e-12) << name;
    EXPECT_EQ(turntable_camera(view, 2, 8).azimuth_deg, c.azimuth_deg + 90.0) << name;
  }
}

TEST(TurntableOutput, PatternsAndVideos) {
  const TurntableOutput frames = parse_turntable_output("out/f_%03d.png", "", "-o");
  EXPECT_FALSE(frames.video);
  EXPECT_EQ(turntable_frame_path(frames, 7), "out/f_007.png");
  EXPECT_EQ(turntable_frame_path(parse_turntable_output("100%%_%i.png", "", "-o"), 12), "100%_12.png");
  EXPECT_EQ(turntable_frame_path(parse_turntable_output("f%-4d.png", "", "-o"), 3), "f3   .png");
  EXPECT_EQ(parse_turntable_output("m.avi", "", "-o").codec, "MJPG");
  EXPECT_EQ(parse_turntable_output("m.MP4", "", "-o").codec, "avc1");
  EXPECT_EQ(parse_turntable_output("m.mkv", "", "-o").codec, "avc1");
  const TurntableOutput video = parse_turntable_output("m.mp4", "mp4v", "-o");
  EXPECT_TRUE(video.video);
  EXPECT_EQ(video.codec, "mp4v");
  EXPECT_EQ(turntable_frame_path(video, 3), "m.mp4");
}

TEST(TurntableOutput, RefusesPatternsWithoutExactlyOneIntegerConversion) {
  const auto refused = [](const std::string& path, const std::string& message) {
    test::expect_error([&] { parse_turntable_output(path, "", "-o"); }, path, test::position_is("-o"), message);
  };
  refused("frames.png", "names no frame number");
  refused("f_%d_%d.png", "has 2 conversions");
  refused("f_%s.png", "conversion '%s' is not an integer one");
  refused("f_%5.2d.png", "conversion '%5.' is not an integer one");
  refused("f_%ld.png", "conversion '%l' is not an integer one");
  refused("f_%100d.png", "width of at most two digits");
  refused("f_%", "conversion '%' is not an integer one");
  refused("f_%d.jpg", "must end in .png");
  refused("m_%d.avi", "takes no % conversion");
  test::expect_error([] { parse_turntable_output("m.avi", "MJPEG", "-o"); }, "m.avi", test::position_is("--codec"),
                     "four characters");
  test::expect_error([] { parse_turntable_output("f_%d.png", "MJPG", "-o"); }, "f_%d.png", test::position_is("--codec"),
                     "--codec is for videos");
}

TEST(Turntable, WritesEveryFrameOnlyAtTheEnd) {
  test::TempDir dir;
  Turntable t(small_settings(6, 4), parse_turntable_output((dir / "f_%02d.png").string(), "", "-o"),
              {.frames = 3, .background = {0.f, 0.f, 1.f}});
  EXPECT_EQ(t.next_settings().camera.azimuth_deg, 30.0);
  t.add_frame(grey_frame(6, 4, 0));
  EXPECT_EQ(t.next_settings().camera.azimuth_deg, 150.0);
  t.add_frame(grey_frame(6, 4, 1));
  EXPECT_FALSE(fs::exists(dir / "f_00.png"));  // staged, not yet in place
  t.add_frame(grey_frame(6, 4, 2));
  EXPECT_TRUE(t.done());
  EXPECT_EQ(entries(dir.path()), 3u);  // no temporaries left
  for (int k = 0; k < 3; ++k) {
    const RgbaImage png = read_png(dir / ("f_0" + std::to_string(k) + ".png"));
    ASSERT_EQ(png.width, 6);
    EXPECT_NEAR(png.at(2, 1)[0], 0.1f * k, 0.5f / 255.f);
  }
  EXPECT_EQ(t.summary(), (dir / "f_00.png").string() + " .. " + (dir / "f_02.png").string() + " (3 frames)");
}

TEST(Turntable, AnUnfinishedTurntableLeavesNothing) {
  test::TempDir dir;
  {
    Turntable t(small_settings(6, 4), parse_turntable_output((dir / "f_%d.png").string(), "", "-o"), {.frames = 4});
    t.add_frame(grey_frame(6, 4, 0));
    t.add_frame(grey_frame(6, 4, 1));
  }
  {
    Turntable v(small_settings(16, 16), parse_turntable_output((dir / "m.avi").string(), "", "-o"), {.frames = 4});
    v.add_frame(grey_frame(16, 16, 0));
  }
  EXPECT_EQ(entries(dir.path()), 0u);
}

// Frame 3's name turns into a folder after the checks: the commit fails naming it, and frames 0
// to 2 are not left behind.
TEST(Turntable, AFrameThatCannotBeRenamedLeavesNoFrames) {
  test::TempDir dir;
  const std::string pattern = (dir / "f_%d.png").string();
  Turntable t(small_settings(6, 4), parse_turntable_output(pattern, "", "-o"), {.frames = 4});
  fs::create_directory(dir / "f_3.png");
  for (int k = 0; k < 3; ++k) t.add_frame(grey_frame(6, 4, k));
  test::expect_error([&] { t.add_frame(grey_frame(6, 4, 3)); }, (dir / "f_3.png").string(), "no output of this command was written");
  EXPECT_EQ(entries(dir.path()), 1u);  // the folder only
}

TEST(Turntable, RefusesBadCountsRatesAndOutputs) {
  test::TempDir dir;
  const std::string pattern = (dir / "f_%d.png").string(), video = (dir / "m.avi").string();
  const auto make = [&](const std::string& path, TurntableOptions options, const std::string& codec = "") {
    Turntable t(small_settings(8, 8), parse_turntable_output(path, codec, "-o"), options);
  };
  test::expect_error([&] { make(pattern, {.frames = 0}); }, pattern, test::position_is("--turntable"), "at least 1 frame, got 0");
  test::expect_error([&] { make(video, {.frames = 2, .fps = 0.0}); }, video, test::position_is("--fps"), "(0, 1000], got 0");
  test::expect_error([&] { make(video, {.frames = 2, .bit_depth = PngDepth::Bits16}); }, video,
                     test::position_is("--bit-depth"), "videos are 8-bit");
  test::expect_error([&] { make(video, {.frames = 2}, "ZZZZ"); }, video, test::position_is("-o"),
                     "cannot write a .avi video with codec ZZZZ");
  fs::create_directory(dir / "f_2.png");
  test::expect_error([&] { make(pattern, {.frames = 4}); }, (dir / "f_2.png").string(), "is a folder");
  const std::string missing = (dir / "no" / "f_%d.png").string();
  test::expect_error([&] { make(missing, {.frames = 2}); }, (dir / "no" / "f_0.png").string(), "does not exist");
  EXPECT_EQ(entries(dir.path()), 1u);  // the folder f_2.png only
  test::expect_error(
      [&] {
        Turntable t(small_settings(8, 8), parse_turntable_output(pattern, "", "-o"), {.frames = 1});
        t.add_frame(grey_frame(4, 4, 0));
      },
      pattern, "a frame of 4x4 for a turntable of 8x8");
}

// Each container with its default codec: VideoCapture reads back N frames of the chosen size,
// in order (grey levels rising).
TEST(Turntable, VideosHoldEveryFrameAtTheChosenSize) {
  test::TempDir dir;
  for (const char* name : {"m.avi", "m.mp4", "m.mkv"}) {
    const std::string path = (dir / name).string();
    Turntable t(small_settings(48, 32), parse_turntable_output(path, "", "-o"), {.frames = 6, .fps = 10.0});
    for (int k = 0; k < 6; ++k) t.add_frame(grey_frame(48, 32, k + 2));
    cv::VideoCapture capture(path, cv::CAP_FFMPEG);
    ASSERT_TRUE(capture.isOpened()) << path;
    int count = 0;
    double last_grey = -1.0;
    for (cv::Mat frame; capture.read(frame); ++count) {
      EXPECT_EQ(frame.cols, 48) << path;
      EXPECT_EQ(frame.rows, 32) << path;
      const double grey = cv::mean(frame)[1] / 255.0;
      EXPECT_NEAR(grey, 0.1 * (count + 2), 0.03) << path << " frame " << count;
      EXPECT_GT(grey, last_grey) << path;
      last_grey = grey;
    }
    EXPECT_EQ(count, 6) << path;
    EXPECT_NEAR(capture.get(cv::CAP_PROP_FPS), 10.0, 1e-6) << path;
  }
  EXPECT_EQ(entries(dir.path()), 3u);
}

}  // namespace
}  // namespace tfwb
