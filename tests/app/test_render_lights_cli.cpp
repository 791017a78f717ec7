// tfwb render --extra-light, --environment and --reflectivity: more lights and a reflection map
// light the shaded image (and its reference), a preset's extra lights are used unless the
// command line gives its own, and wrong values, too many lights, unreadable or misshapen maps,
// and exports that cannot carry them are refused writing nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "render/image/image.h"
#include "render/image/image_io.h"
#include "support/refusal.h"
#include "support/test_support.h"
#include "widgets/preset_json.h"
#include "widgets/tf_document.h"

namespace tfwb {
namespace {

// A 2:1 map: red above the horizon, blue below.
void write_sky(const std::filesystem::path& path, int width, int height) {
  RgbaImage sky(width, height);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      float* p = sky.pixel(i, j);
      p[0] = j < height / 2 ? 1.f : 0.f, p[2] = j < height / 2 ? 0.f : 1.f, p[3] = 1.f;
    }
  write_png(path, sky);
}

const std::string kShaded = "--tf ramp --shade --size 32x32 --frames 1 ";

TEST(RenderLightsCli, ExtraLightsAndAReflectionMapChangeTheImageAndItsReference) {
  const test::TempDir dir;
  write_sky(dir / "sky.png", 32, 16);
  const auto plain = test::run_command(test::render_cmd(kShaded + "--float " + test::quoted(dir / "plain.pfm") + " -o " +
                                                        test::quoted(dir / "plain.png")));
  ASSERT_EQ(plain.exit_code, 0) << plain.output;
  // The option before the volume takes one value: the volume is not swallowed as a second light.
  const auto lights = test::run_command(test::tfwb_exe() + " render --extra-light 1,0,0,1,0,0 synthetic:sphere:32 " + kShaded +
                                        "--extra-light 0,-1,0.5 --error-vs-reference --float " +
                                        test::quoted(dir / "lights.pfm") + " -o " + test::quoted(dir / "lights.png") + " 2>&1");
  ASSERT_EQ(lights.exit_code, 0) << lights.output;
  const auto mapped = test::run_command(test::render_cmd(kShaded + "--environment " + test::quoted(dir / "sky.png") +
                                                         " --reflectivity 0.8 --error-vs-reference --float " +
                                                         test::quoted(dir / "env.pfm") + " -o " + test::quoted(dir / "env.png")));
  ASSERT_EQ(mapped.exit_code, 0) << mapped.output;
  const RgbaImage p = read_pfm(dir / "plain.pfm"), l = read_pfm(dir / "lights.pfm"), e = read_pfm(dir / "env.pfm");
  EXPECT_GT(compare_images(p, l).rmse, 1e-3);
  EXPECT_GT(compare_images(p, e).rmse, 1e-3);
  for (const auto* run : {&lights, &mapped}) {
    const auto rmse = test::number_after(run->output, "RMSE");
    ASSERT_TRUE(rmse) << run->output;
    EXPECT_LT(*rmse, 2e-3) << run->output;  // the reference lit the same way
  }
}

TEST(RenderLightsCli, APresetsExtraLightsAreUsedUnlessTheCommandLineGivesItsOwn) {
  const test::TempDir dir;
  Preset preset{"Lights", "", default_document()};
  preset.document.render.mode = RenderMode::Post;
  preset.document.render.extra_lights = {{{1.0, 0.0, 0.0}, {1.0, 0.0, 0.0}}};
  test::write_text(dir / "p.json", preset_to_json(preset));
  Preset plain = preset;
  plain.document.render.extra_lights.clear();
  test::write_text(dir / "plain.json", preset_to_json(plain));
  auto render = [&](const std::string& args, const char* out) {
    const auto r = test::run_command(test::render_cmd("--size 32x32 --frames 1 " + args + " --float " + test::quoted(dir / out) +
                                                      " -o " + test::quoted(dir / "x.png")));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return read_pfm(dir / out);
  };
  const RgbaImage with = render("--preset " + test::quoted(dir / "p.json"), "with.pfm");
  const RgbaImage without = render("--preset " + test::quoted(dir / "plain.json"), "without.pfm");
  const RgbaImage same = render("--preset " + test::quoted(dir / "plain.json") + " --extra-light 1,0,0,1,0,0", "same.pfm");
  EXPECT_GT(compare_images(with, without).rmse, 1e-3);
  EXPECT_LT(compare_images(with, same).max_abs, 1e-6);
}

TEST(RenderLightsCli, WrongLightsAndMapsAreRefusedWritingNothing) {
  const test::TempDir dir;
  const std::filesystem::path out = dir / "out.png";
  const std::string o = " -o " + test::quoted(out);
  test::expect_refused(test::render_cmd(kShaded + "--extra-light 1,0,0 --extra-light 0,1,0 --extra-light 0,0,1 "
                                                  "--extra-light 1,1,0" + o),
                       "at most 3", out);
  test::expect_refused(test::render_cmd(kShaded + "--extra-light 1,0" + o), "--extra-light expects x,y,z or x,y,z,r,g,b", out);
  test::expect_refused(test::render_cmd(kShaded + "--extra-light 0,0,0" + o), "zero vector", out);
  test::expect_refused(test::render_cmd(kShaded + "--extra-light 1,0,0,1,-1,0" + o), "each in [0, 1000]", out);
  test::expect_refused(test::render_cmd(kShaded + "--reflectivity 0.5" + o), "needs --environment", out);
  // Unshaded frames would not change with them (iso shades whatever --shade says).
  const std::string unshaded = "--tf ramp --no-shade --size 32x32 --frames 1 ";
  test::expect_refused(test::render_cmd(unshaded + "--extra-light 1,0,0" + o), "--extra-light lights shaded frames only", out);
  write_sky(dir / "sky.png", 16, 8);
  test::expect_refused(test::render_cmd(unshaded + "--environment " + test::quoted(dir / "sky.png") + o),
                       "--environment lights shaded frames only", out);
  const auto iso = test::run_command(test::render_cmd(unshaded + "--mode iso --extra-light 1,0,0" + o));
  EXPECT_EQ(iso.exit_code, 0) << iso.output;
  std::filesystem::remove(out);
  test::expect_refused(test::render_cmd(kShaded + "--environment " + test::quoted(dir / "none.png") + o),
                       (dir / "none.png").string(), out);
  write_sky(dir / "square.png", 16, 16);
  test::expect_refused(test::render_cmd(kShaded + "--environment " + test::quoted(dir / "square.png") + o),
                       "latitude-longitude", out);
  // The scene export's peers take one light and no map.
  test::expect_refused(test::render_cmd(kShaded + "--extra-light 1,0,0 --export-scene " + test::quoted(dir / "scene") + o),
                       "key light alone", dir / "scene");
}

}  // namespace
}  // namespace tfwb
