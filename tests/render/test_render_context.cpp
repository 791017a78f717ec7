// The GL context backends and the float render target: a 4.5 core context exists headless,
// clear and readback are exact, and the window backend fails with a clear error without a display.
#include <gtest/gtest.h>

#include <cstdlib>

#include "render/gl/gl_context.h"
#include "render/gl/gl_error.h"
#include "render/gl/render_target.h"

namespace tfwb {
namespace {

TEST(OsmesaContext, CreatesAnOpenGl45CoreContext) {
  const auto context = create_osmesa_context();
  const GlContextInfo info = context->info();
  EXPECT_GE(info.major * 10 + info.minor, 45) << info.version;
  EXPECT_TRUE(info.core_profile) << info.version;
  EXPECT_FALSE(info.renderer.empty());
  EXPECT_EQ(context->backend_name(), "OSMesa");
}

TEST(RenderTarget, ClearAndReadbackAreExact) {
  const auto context = create_osmesa_context();
  RenderTarget target(*context, 37, 19);
  // Values that are not representable in 8 or 16 bits survive an RGBA32F target unchanged.
  const Rgbaf colour{0.123456789f, 0.5f + 1e-7f, 1.0f / 3.0f, 0.987654321f};
  target.clear(colour);
  const RgbaImage image = target.read();
  ASSERT_EQ(image.width, 37);
  ASSERT_EQ(image.height, 19);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x)
      for (int c = 0; c < 4; ++c) ASSERT_EQ(image.at(x, y)[c], colour[c]) << x << "," << y << " channel " << c;
}

TEST(RenderTarget, RejectsBadSizes) {
  const auto context = create_osmesa_context();
  EXPECT_THROW(RenderTarget(*context, 0, 10), std::invalid_argument);
  EXPECT_THROW(RenderTarget(*context, 10, -1), std::invalid_argument);
  EXPECT_THROW(RenderTarget(*context, 1 << 20, 10), std::invalid_argument);
}

TEST(GlfwWindow, FailsCleanlyWithoutADisplay) {
  if (std::getenv("DISPLAY") || std::getenv("WAYLAND_DISPLAY")) GTEST_SKIP() << "a display is available";
  try {
    WindowOptions options;
    options.visible = false;
    (void)create_glfw_window(options);
    FAIL() << "a window opened without a display";
  } catch (const GlError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
  }
}

// Runs where a display exists (for example under xvfb-run): the window backend gives the same
// 4.5 core context and the same exact readback.
TEST(GlfwWindow, OpensAnOpenGl45CoreWindowWhenADisplayExists) {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) GTEST_SKIP() << "no display";
  WindowOptions options;
  options.visible = false;
  options.width = 64;
  options.height = 48;
  const auto window = create_glfw_window(options);
  const GlContextInfo info = window->info();
  EXPECT_GE(info.major * 10 + info.minor, 45) << info.version;
  EXPECT_TRUE(info.core_profile);
  RenderTarget target(*window, 8, 8);
  target.clear({0.25f, 0.5f, 0.75f, 1.0f});
  EXPECT_EQ(target.read().at(3, 4), (Rgbaf{0.25f, 0.5f, 0.75f, 1.0f}));
}

}  // namespace
}  // namespace tfwb
