// The EGL backend: a headless 4.5 core context without a display (Mesa's surfaceless platform
// here, the device platform on a GPU server), and the same images through EGL as through OSMesa.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>

#include "render/gl/gl_context.h"
#include "render/gl/gl_error.h"
#include "render/gl/render_target.h"
#include "render/slicer/slice_renderer.h"
#include "support/render_test_scenes.h"

namespace tfwb {
namespace {

// The EGL context, or a skip that says why EGL could not start on this machine.
#define TFWB_EGL_CONTEXT_OR_SKIP(name)                                           \
  std::unique_ptr<GlContext> name;                                             \
  try {                                                                        \
    name = create_egl_context();                                               \
  } catch (const GlError& e) {                                                 \
    GTEST_SKIP() << "EGL initialisation failed, so the EGL tests cannot run here: " << e.what(); \
  }

TEST(EglContext, CreatesAnOpenGl45CoreContextWithoutADisplay) {
  TFWB_EGL_CONTEXT_OR_SKIP(context);
  const GlContextInfo info = context->info();
  std::printf("  %s: %s, %s\n", context->backend_name().c_str(), info.renderer.c_str(), info.version.c_str());
  EXPECT_GE(info.major * 10 + info.minor, 45) << info.version;
  EXPECT_TRUE(info.core_profile) << info.version;
  EXPECT_EQ(context->backend_name().rfind("EGL (", 0), 0u) << context->backend_name();
  RenderTarget target(*context, 13, 7);
  const Rgbaf colour{0.123456789f, 0.5f + 1e-7f, 1.0f / 3.0f, 0.987654321f};
  target.clear(colour);
  EXPECT_EQ(target.read().at(12, 6), colour);
}

TEST(EglContext, TwoContextsLiveSideBySide) {
  TFWB_EGL_CONTEXT_OR_SKIP(first);
  auto second = create_egl_context();  // current now
  first->make_current();
  RenderTarget a(*first, 4, 4);
  second->make_current();
  {
    RenderTarget b(*second, 4, 4);
    b.clear({0.f, 1.f, 0.f, 1.f});
    EXPECT_EQ(b.read().at(1, 2), (Rgbaf{0.f, 1.f, 0.f, 1.f}));
  }
  second.reset();  // the first context keeps working after the second one (same display) is gone
  first->make_current();
  a.clear({1.f, 0.f, 0.f, 1.f});
  EXPECT_EQ(a.read().at(1, 2), (Rgbaf{1.f, 0.f, 0.f, 1.f}));
}

// Every image through EGL equals the OSMesa image to float rounding (both are Mesa's llvmpipe
// here; on a GPU the images differ only by its float arithmetic).
TEST(EglContext, RendersTheSameImagesAsOsmesa) {
  TFWB_EGL_CONTEXT_OR_SKIP(egl);
  const ScalarField field = test::blob_field(24);
  const TfTable1D tf = test::ramp_tf(0.2, 0.9, 0.4);
  const GradientVolume gradients = GradientVolume::from_vectors(field.dims, test::blob_gradient(24), 0.1);
  const SceneData scene{.volume = &field, .gradients = &gradients, .tf_1d = &tf};
  FrameSettings settings;
  settings.width = 48;
  settings.height = 40;
  for (RenderMode mode : {RenderMode::Post, RenderMode::Mip, RenderMode::Iso})
    for (bool shading : {false, true}) {
      settings.mode = mode;
      settings.shading = shading;
      egl->make_current();
      RgbaImage through_egl;
      {
        SliceRenderer renderer(*egl);
        load_scene(renderer, scene, settings);
        through_egl = renderer.render(settings);
      }
      RgbaImage through_osmesa;
      {
        const auto osmesa = create_osmesa_context();
        SliceRenderer renderer(*osmesa);
        load_scene(renderer, scene, settings);
        through_osmesa = renderer.render(settings);
      }
      const ImageError e = compare_images(through_egl, through_osmesa);
      EXPECT_LT(e.max_abs, 1e-5) << mode_name(mode) << " shading " << shading;
      // The images are not empty: the comparison means something.
      EXPECT_GT(compare_images(through_egl, RgbaImage(settings.width, settings.height)).rmse, 1e-2) << mode_name(mode);
    }
}

TEST(HeadlessBackend, ParsesItsNames) {
  EXPECT_EQ(parse_headless_backend("osmesa"), HeadlessBackend::OSMesa);
  EXPECT_EQ(parse_headless_backend("egl"), HeadlessBackend::Egl);
  EXPECT_EQ(parse_headless_backend("auto"), HeadlessBackend::Auto);
  EXPECT_FALSE(parse_headless_backend("glx"));
  // Auto always gives a context: EGL on a hardware device, else OSMesa.
  const auto context = create_headless_context(HeadlessBackend::Auto);
  EXPECT_GE(context->info().major, 4);
}

}  // namespace
}  // namespace tfwb
