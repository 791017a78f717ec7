// Render options at the ends of double's range name the option and the real cause: `--azimuth
// nan` and `--light-dir 1e308,...` surfaced as "slice spacing must be positive"; a direction of
// huge but finite components is a direction; an image larger than OpenGL allows says its limits.
#include <gtest/gtest.h>

#include <string>

#include "render/gl/gl_context.h"
#include "render/gl/render_target.h"
#include "support/test_support.h"

using namespace tfwb;

namespace {

test::CommandResult render(const test::TempDir& dir, const std::string& args) {
  return test::run_command(test::tfwb_exe() + " render synthetic:sphere:16 --size 16x16 -o '" + (dir / "o.png").string() +
                           "' " + args + " 2>&1");
}

void expect_refused(const test::TempDir& dir, const std::string& args, const std::string& message) {
  const auto r = render(dir, args);
  EXPECT_NE(r.exit_code, 0) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(message), std::string::npos) << args << "\n" << r.output;
  EXPECT_EQ(r.output.find("slice spacing"), std::string::npos) << r.output;
}

}  // namespace

TEST(CliOptionCauses, NonFiniteCameraAnglesNameTheOption) {
  test::TempDir dir;
  expect_refused(dir, "--azimuth nan", "--azimuth must be a finite angle in degrees");
  expect_refused(dir, "--elevation inf", "--elevation must be a finite angle in degrees");
  expect_refused(dir, "--zoom inf", "--zoom must be positive and finite");
}

TEST(CliOptionCauses, LightDirectionOfHugeComponentsIsADirection) {
  test::TempDir dir;
  const auto r = render(dir, "--shade --light-dir 1e308,1e308,0");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  expect_refused(dir, "--shade --light-dir nan,0,1", "--light-dir expects a direction x,y,z, got 'nan,0,1'");
}

TEST(CliOptionCauses, RawSpacingOutsideTheRenderedRangeNamesTheOption) {
  test::TempDir dir;
  test::write_text(dir / "v.raw", std::string(8, '\x10'));
  const auto r = test::run_command(test::tfwb_exe() + " info '" + (dir / "v.raw").string() +
                                   "' --dims 2,2,2 --type u8 --spacing 1e308,1,1 2>&1");
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--spacing"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("outside 1e-9 to 1e9 mm"), std::string::npos) << r.output;
}

TEST(CliOptionCauses, RenderTargetBeyondTheGlLimitsSaysThem) {
  const auto context = create_osmesa_context();
  try {
    RenderTarget target(*context, 1 << 20, 10);
    FAIL() << "a 1048576x10 render target was made";
  } catch (const std::invalid_argument& e) {
    const std::string text = e.what();
    EXPECT_NE(text.find("image size 1048576x10 is outside what this OpenGL renders"), std::string::npos) << text;
    EXPECT_NE(text.find("GL_MAX_RENDERBUFFER_SIZE"), std::string::npos) << text;
    EXPECT_NE(text.find("GL_MAX_VIEWPORT_DIMS"), std::string::npos) << text;
  }
}

// A volume larger than the memory there is is refused before anything is allocated (the raw file
// itself is 16 bytes: its size is checked after), with its size, the memory available and the
// way to a smaller copy; no image is written.
TEST(CliOptionCauses, AVolumeLargerThanMemoryIsRefusedWithItsSizeAndTheWayOut) {
  const test::TempDir dir;
  const auto raw = dir / "huge.raw";
  test::write_text(raw, "0123456789abcdef");
  const auto r = test::run_command(test::tfwb_exe() + " render '" + raw.string() +
                                   "' --dims 16384,16384,16384 --type u16 --size 16x16 -o '" +
                                   (dir / "o.png").string() + "' 2>&1");
  EXPECT_NE(r.exit_code, 0) << r.output;
  for (const char* part : {"huge.raw", "16384 x 16384 x 16384 u16", "needs 8.0 TiB but only ", "of memory is available",
                           "tfwb convert", "--crop", "--downsample"})
    EXPECT_NE(r.output.find(part), std::string::npos) << part << "\n" << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "o.png"));
}
