// `tfwb render`: files written, the error report, and clear failures for bad options.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "render/image/image_io.h"
#include "render/slicer/interactive_settings.h"
#include "support/refusal.h"
#include "support/test_support.h"
#include "widgets/preset_json.h"

namespace tfwb {
namespace {

using test::render_cmd;

TEST(RenderCli, WritesPngAndPfmOfTheSameImage) {
  test::TempDir dir;
  const auto r = test::run_command(render_cmd("--size 40x30 --slices-per-voxel 2 -o " + (dir / "a.png").string() +
                                              " --float " + (dir / "a.pfm").string() + " --background 0.1,0.2,0.3"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const RgbaImage png = read_png(dir / "a.png"), pfm = read_pfm(dir / "a.pfm");
  ASSERT_EQ(png.width, 40);
  ASSERT_EQ(png.height, 30);
  EXPECT_LE(compare_images(png, pfm).max_abs, 0.5 / 255.0 + 1e-6);
  // The corner shows the background; the centre shows the sphere.
  EXPECT_NEAR(pfm.at(0, 0)[2], 0.3f, 1e-6);
  EXPECT_GT(std::abs(pfm.at(20, 15)[0] - 0.1f), 0.05f);
}

TEST(RenderCli, ReportsTheErrorAgainstTheReference) {
  test::TempDir dir;
  const auto r = test::run_command(render_cmd("--size 32x32 --frames 2 --error-vs-reference -o " + (dir / "a.png").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto rmse = test::number_after(r.output, "RMSE "), max_abs = test::number_after(r.output, "max abs "),
             psnr = test::number_after(r.output, "PSNR ");
  ASSERT_TRUE(rmse && max_abs && psnr) << r.output;
  EXPECT_GT(*rmse, 0.0);
  EXPECT_LT(*rmse, 5e-3);
  EXPECT_GE(*max_abs, *rmse);
  EXPECT_NEAR(*psnr, 20.0 * std::log10(1.0 / *rmse), 0.01);
  EXPECT_NE(r.output.find("GPU frame time"), std::string::npos);
}

// The EGL backend gives the same image as OSMesa (both llvmpipe here) and says so.
TEST(RenderCli, EglAndOsmesaBackendsGiveTheSameImage) {
  test::TempDir dir;
  const auto osmesa = test::run_command(render_cmd("--size 32x24 --backend osmesa --float " + (dir / "o.pfm").string() +
                                                   " -o " + (dir / "o.png").string()));
  ASSERT_EQ(osmesa.exit_code, 0) << osmesa.output;
  EXPECT_NE(osmesa.output.find("GL: OSMesa"), std::string::npos) << osmesa.output;
  const auto egl = test::run_command(render_cmd("--size 32x24 --backend egl --float " + (dir / "e.pfm").string() +
                                                " -o " + (dir / "e.png").string()));
  if (egl.exit_code != 0 && egl.output.find("no OpenGL context through egl") != std::string::npos)
    GTEST_SKIP() << "EGL initialisation failed here: " << egl.output;
  ASSERT_EQ(egl.exit_code, 0) << egl.output;
  EXPECT_NE(egl.output.find("GL: EGL ("), std::string::npos) << egl.output;
  EXPECT_LT(compare_images(read_pfm(dir / "o.pfm"), read_pfm(dir / "e.pfm")).max_abs, 1e-5);
}

TEST(RenderCli, ReferenceImageMatchesTheGlImageClosely) {
  test::TempDir dir;
  ASSERT_EQ(test::run_command(render_cmd("--size 32x32 --view -y --slices-per-voxel 4 --mode mip --float " +
                                         (dir / "gl.pfm").string() + " -o " + (dir / "gl.png").string()))
                .exit_code,
            0);
  const auto r = test::run_command(render_cmd("--size 32x32 --view -y --mode mip --reference --float " +
                                              (dir / "ref.pfm").string() + " -o " + (dir / "ref.png").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_LT(compare_images(read_pfm(dir / "gl.pfm"), read_pfm(dir / "ref.pfm")).rmse, 2e-3);
}

// Every mode with the data it needs computed by the command (gradients, tables), against the
// reference: shaded default 2D TF, iso, preint with the 2D and the 1D TF.
TEST(RenderCli, EveryModeRendersCloseToItsReference) {
  test::TempDir dir;
  // Measured 1.3e-4, 1.3e-4, 1.4e-4, 2.1e-4 and (pre-classification error) 1.2e-3.
  const std::pair<const char*, double> cases[] = {
      {"--mode post --shade", 5e-4},       {"--mode iso --iso 0.6", 5e-4}, {"--mode preint", 5e-4},
      {"--mode preint --tf ramp --shade", 5e-4}, {"--mode preclass --tf ramp", 3e-3}};
  for (const auto& [options, bound] : cases) {
    const auto r = test::run_command(render_cmd(std::string("--size 32x32 --frames 1 --error-vs-reference ") + options +
                                                " -o " + (dir / "a.png").string()));
    ASSERT_EQ(r.exit_code, 0) << options << ": " << r.output;
    const auto rmse = test::number_after(r.output, "RMSE ");
    ASSERT_TRUE(rmse) << r.output;
    EXPECT_LT(*rmse, bound) << options;
    EXPECT_GT(read_png(dir / "a.png").at(16, 16)[0], 0.02f) << options << ": the centre shows something";
  }
}

TEST(RenderCli, PresetBringsItsTfWindowAndSettingsAndOptionsWin) {
  TFWB_REQUIRE_SHARED_DATA();
  test::TempDir dir;
  const std::string engine = (test::shared_data_dir() / "engine" / "engine.nii.gz").string();
  const std::string preset = std::string(TFWB_SOURCE_DIR) + "/presets/engine_block.json";
  const std::string common = test::tfwb_exe() + " render " + engine + " --preset " + preset + " --size 48x48 -o " +
                             (dir / "a.png").string();
  // The preset asks for shaded preint at 2 samples per voxel (0.5 mm for 1 mm voxels), drawn
  // several to a slice.
  const auto own = test::run_command(common + " 2>&1");
  ASSERT_EQ(own.exit_code, 0) << own.output;
  EXPECT_NE(own.output.find("preint shaded"), std::string::npos) << own.output;
  EXPECT_NE(own.output.find("(samples 0.5 mm apart)"), std::string::npos) << own.output;
  EXPECT_GT(read_png(dir / "a.png").at(24, 24)[0], 0.05f);
  const auto overridden = test::run_command(common + " --mode post --no-shade --slices-per-voxel 1 2>&1");
  ASSERT_EQ(overridden.exit_code, 0) << overridden.output;
  EXPECT_NE(overridden.output.find("post,"), std::string::npos) << overridden.output;
  EXPECT_NE(overridden.output.find("(samples 1 mm apart)"), std::string::npos) << overridden.output;
  // A missing preset is named.
  const auto missing = test::run_command(test::tfwb_exe() + " render " + engine + " --preset " + (dir / "no.json").string() +
                                         " -o " + (dir / "b.png").string() + " 2>&1");
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.output.find("no.json"), std::string::npos) << missing.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "b.png"));
}

TEST(RenderCli, BadOptionsFailWithAReasonAndWriteNothing) {
  test::TempDir dir;
  const std::string out = " -o " + (dir / "a.png").string();
  for (const std::string bad : {"--size 0x10", "--size 64", "--mode dvr", "--view +w", "--background 1,2,3",
                                 "--zoom -1", "--perspective 200", "--slices-per-voxel 0", "--tf rainbow",
                                 "--eye-distance 5", "--perspective 40 --eye-distance -2",
                                 "--backend glx"}) {
    const auto r = test::run_command(render_cmd(bad + out));
    EXPECT_NE(r.exit_code, 0) << bad;
    EXPECT_NE(r.output.find("error"), std::string::npos) << bad << ": " << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "a.png")) << bad;
  }
  const auto missing = test::run_command(test::tfwb_exe() + " render " + (dir / "none.nrrd").string() + out + " 2>&1");
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.output.find("none.nrrd"), std::string::npos) << missing.output;
}

// --reference-step once took any positive value: 1e-20 never ended and 1e-300 rounded the step
// count to nothing (rc 0, an empty image). The range is [1/1024, 1] voxels.
TEST(RenderCli, ReferenceStepOutsideItsRangeIsRefusedNamingTheRange) {
  test::TempDir dir;
  const std::string out = " -o " + (dir / "a.png").string() + " --reference --size 16x16";
  for (const std::string bad : {"1e-20", "1e-300", "0.0009", "1.5", "0", "-1", "nan", "inf"}) {
    const auto r = test::run_command(render_cmd("--reference-step " + bad + out));
    EXPECT_NE(r.exit_code, 0) << bad;
    EXPECT_NE(r.output.find("--reference-step must be in [1/1024, 1] voxels"), std::string::npos) << bad << ": " << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir / "a.png")) << bad;
  }
  const auto edge = test::run_command(render_cmd("--reference-step 0.0009765625" + out));
  EXPECT_EQ(edge.exit_code, 0) << edge.output;
  EXPECT_TRUE(std::filesystem::exists(dir / "a.png"));
}

// A volume one voxel thick through the whole command: gradients (one-sided along z), the default
// 2D TF, shading and a pre-integration table per gradient node; every pixel finite.
TEST(RenderCli, OneVoxelThickVolumeRendersInEveryClassifyingMode) {
  test::TempDir dir;
  {
    std::ofstream raw(dir / "thin.raw", std::ios::binary);
    for (int y = 0; y < 16; ++y)
      for (int x = 0; x < 16; ++x) raw.put(static_cast<char>((x * 16 + y * 7) % 256));
  }
  for (const std::string mode : {"post --shade", "preint --shade", "preclass", "iso", "mip"}) {
    const auto pfm = dir / "thin.pfm";
    const auto r = test::run_command(test::tfwb_exe() + " render " + (dir / "thin.raw").string() +
                                     " --dims 16,16,1 --type u8 --size 24x24 --mode " + mode + " --float " + pfm.string() +
                                     " -o " + (dir / "thin.png").string() + " 2>&1");
    ASSERT_EQ(r.exit_code, 0) << mode << ": " << r.output;
    const RgbaImage image = read_pfm(pfm);
    for (float v : image.pixels) ASSERT_TRUE(std::isfinite(v)) << mode;
  }
}

// --no-surface-scalar shades by the TF's shading weight alone: on the phantom with the 1D ramp
// the bone's homogeneous inside (g near 0) gets Blinn-Phong, which the surface scalar kept off it.
// Unshaded the switch changes nothing; a preset's value holds unless the option is given.
TEST(RenderCli, NoSurfaceScalarChangesAShadedRenderAndPresetsCarryIt) {
  test::TempDir dir;
  const auto render = [&](const std::string& name, const std::string& options) {
    const auto pfm = dir / (name + ".pfm");
    const auto r = test::run_command(test::tfwb_exe() + " render synthetic:phantom:32 --size 32x32 " + options + " --float " +
                                     pfm.string() + " -o " + (dir / (name + ".png")).string() + " 2>&1");
    EXPECT_EQ(r.exit_code, 0) << options << ": " << r.output;
    return std::pair{read_pfm(pfm), r.output};
  };
  const auto [shaded, shaded_says] = render("shaded", "--tf ramp --shade");
  const auto [no_scalar, no_scalar_says] = render("no_scalar", "--tf ramp --shade --no-surface-scalar");
  EXPECT_EQ(shaded_says.find("without the surface scalar"), std::string::npos) << shaded_says;
  EXPECT_NE(no_scalar_says.find("post shaded without the surface scalar"), std::string::npos) << no_scalar_says;
  const ImageError change = compare_images(shaded, no_scalar);
  std::printf("  --no-surface-scalar against the surface scalar: RMSE %.3g, max abs %.3g\n", change.rmse, change.max_abs);
  EXPECT_GT(change.max_abs, 0.05);
  EXPECT_GT(change.rmse, 0.005);
  EXPECT_EQ(compare_images(render("plain", "--tf ramp").first, render("plain_off", "--tf ramp --no-surface-scalar").first)
                .max_abs,
            0.0);

  // The phantom's preset (shaded preint, surface scalar on) saved with it off.
  const std::string shipped = std::string(TFWB_SOURCE_DIR) + "/presets/phantom_head.json";
  Preset off = load_preset(shipped);
  ASSERT_TRUE(off.document.render.shading && off.document.render.surface_scalar);
  off.document.render.surface_scalar = false;
  save_preset(dir / "off.json", off);
  const RgbaImage preset_on = render("preset_on", "--preset " + shipped).first;
  const RgbaImage preset_off = render("preset_off", "--preset " + (dir / "off.json").string()).first;
  EXPECT_GT(compare_images(preset_on, preset_off).max_abs, 0.01) << "the preset's switch is used";
  EXPECT_EQ(compare_images(render("flag_off", "--preset " + shipped + " --no-surface-scalar").first, preset_off).max_abs, 0.0);
  EXPECT_EQ(compare_images(render("flag_on", "--preset " + (dir / "off.json").string() + " --surface-scalar").first,
                           preset_on).max_abs,
            0.0);
}

// A preset of no widgets with these render fields (mode, slices_per_voxel, shading,
// background) and TF channels; the rest of its render settings unlit defaults.
void write_preset(const std::filesystem::path& path, const std::string& render_fields, const std::string& channels) {
  std::ofstream(path) << R"({"format": "tfwb-preset", "version": 1, "name": "test", "description": "", "window": null,
    "resolution": {"entries_1d": 256, "value_bins": 256, "gradient_bins": 128}, "faux_shading": false,
    "render": {)" << render_fields
                      << R"(, "light_direction": [0, 0, 1], "light_color": [1, 1, 1], "lighting": "none",
      "blur_angle_deg": 30, "phase_g": 0, "iso_value": 0.5},
    "channels": )" << channels
                      << R"(, "widgets": [], "paint": null})";
}

// A preset whose TF is transparent everywhere renders exactly its background.
TEST(RenderCli, TransparentPresetRendersTheBackgroundExactly) {
  test::TempDir dir;
  write_preset(dir / "empty.json", R"("mode": "preint", "slices_per_voxel": 1.0, "shading": true, "background": [0.25, 0.5, 0.75, 1])",
               R"({"color": [], "opacity": [], "indirect": [], "shading": []})");
  const auto pfm = dir / "empty.pfm";
  const auto r = test::run_command(render_cmd("--preset " + (dir / "empty.json").string() + " --size 20x20 --float " +
                                              pfm.string() + " -o " + (dir / "empty.png").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const RgbaImage image = read_pfm(pfm);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) ASSERT_EQ(image.at(x, y), (Rgbaf{0.25f, 0.5f, 0.75f, 1.f})) << x << "," << y;
}

// The reduced frame the workbench draws while dragging, which --progressive measures.
TEST(InteractiveSettings, HalveTheSizeQuarterTheSliceRateAndDrawPreintAsPost) {
  FrameSettings full;
  full.mode = RenderMode::Preint;
  full.shading = true;
  full.width = 577;
  full.height = 300;
  full.slices_per_voxel = 1.0;
  full.filter = ReconstructionFilter::BSpline;
  const FrameSettings reduced = interactive_settings(full);
  EXPECT_EQ(reduced.filter, ReconstructionFilter::Trilinear);  // the still frame shows the cubic
  EXPECT_EQ(reduced.width, 288);
  EXPECT_EQ(reduced.height, 150);
  EXPECT_EQ(reduced.slices_per_voxel, 0.25);
  EXPECT_EQ(reduced.mode, RenderMode::Post);
  EXPECT_TRUE(reduced.shading);
  full.slices_per_voxel = 8.0;  // a quarter, but at most 0.5 slices per voxel
  EXPECT_EQ(interactive_settings(full).slices_per_voxel, 0.5);
  full.slice_count = 40;
  full.mode = RenderMode::Mip;
  full.width = full.height = 1;
  const FrameSettings counted = interactive_settings(full);
  EXPECT_EQ(counted.slice_count, 10);
  EXPECT_EQ(counted.mode, RenderMode::Mip);
  EXPECT_EQ(counted.width, 1);
}

// The line of `output` that starts with `label`.
std::string line_starting(const std::string& output, const std::string& label) {
  std::istringstream in(output);
  for (std::string line; std::getline(in, line);)
    if (line.rfind(label, 0) == 0) return line;
  return "";
}

// --progressive on a white TF (premultiplied R = G = B = A, so the PFMs over black hold every
// channel): both frames written at their sizes, both measured, and the interactive frame's
// error lies between the full frame's and the triangle inequality's bound
//   RMSE(up(I), ref) <= RMSE(F, ref) + RMSE(up(I), F),
// the last term measured here on the written images (RMSE is a norm of the difference).
TEST(RenderCli, ProgressiveRendersAndMeasuresTheInteractiveAndTheFullFrame) {
  test::TempDir dir;
  write_preset(dir / "white.json", R"("mode": "preint", "slices_per_voxel": 2.0, "shading": false, "background": [0, 0, 0, 1])",
               R"({"color": [], "opacity": [[0.3, 0.0], [0.7, 0.3], [1.0, 0.05]], "indirect": [], "shading": []})");
  const auto r = test::run_command(render_cmd("--preset " + (dir / "white.json").string() +
                                              " --size 48x40 --frames 2 --progressive --float " + (dir / "a.pfm").string() +
                                              " -o " + (dir / "a.png").string()));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(read_png(dir / "a.png").width, 48);
  const RgbaImage full = read_pfm(dir / "a.pfm"), interactive = read_pfm(dir / "a_interactive.pfm");
  const RgbaImage interactive_png = read_png(dir / "a_interactive.png");
  EXPECT_EQ(interactive_png.width, 24);
  EXPECT_EQ(interactive_png.height, 20);
  ASSERT_EQ(interactive.width, 24);
  ASSERT_EQ(full.height, 40);

  const std::string full_line = line_starting(r.output, "full quality: "), fast_line = line_starting(r.output, "interactive: ");
  ASSERT_FALSE(full_line.empty()) << r.output;
  ASSERT_FALSE(fast_line.empty()) << r.output;
  EXPECT_NE(full_line.find(" 48x40 preint"), std::string::npos) << full_line;
  EXPECT_NE(fast_line.find(" 24x20 post"), std::string::npos) << fast_line;
  const auto full_ms = test::number_after(full_line, "full quality: "), fast_ms = test::number_after(fast_line, "interactive: ");
  const auto full_slices = test::number_after(full_line, " ms, "), fast_slices = test::number_after(fast_line, " ms, ");
  const auto full_rmse = test::number_after(full_line, "RMSE "), fast_rmse = test::number_after(fast_line, "RMSE ");
  const auto full_psnr = test::number_after(full_line, "PSNR "), fast_psnr = test::number_after(fast_line, "PSNR ");
  ASSERT_TRUE(full_ms && fast_ms && full_slices && fast_slices && full_rmse && fast_rmse && full_psnr && fast_psnr) << r.output;
  EXPECT_GT(*full_ms, 0.0);
  EXPECT_GT(*fast_ms, 0.0);
  // A quarter of 2 samples per voxel: a quarter of the samples (give or take the box's rounding
  // by a slice of each frame).
  const double full_m = test::number_after(full_line, "slices of ").value_or(1.0);
  const double fast_m = test::number_after(fast_line, "slices of ").value_or(1.0);
  EXPECT_NEAR(*fast_slices * fast_m, *full_slices * full_m / 4.0, 2.0 * std::max(full_m / 4.0, fast_m)) << r.output;
  EXPECT_NEAR(*fast_psnr, 20.0 * std::log10(1.0 / *fast_rmse), 0.01);
  EXPECT_NEAR(*full_psnr, 20.0 * std::log10(1.0 / *full_rmse), 0.01);

  // RMSE between the written frames, the interactive one upscaled as the command measures it;
  // one channel stands for all four (white TF, black background).
  const RgbaImage upscaled = resize_bilinear(interactive, full.width, full.height);
  double sum = 0.0;
  for (std::size_t i = 0; i < full.pixel_count(); ++i) {
    const double d = double(upscaled.pixels[4 * i]) - double(full.pixels[4 * i]);
    sum += d * d;
  }
  const double between = std::sqrt(sum / static_cast<double>(full.pixel_count()));
  EXPECT_GT(*fast_rmse, *full_rmse) << r.output;
  EXPECT_LE(*fast_rmse, (*full_rmse + between) * (1.0 + 1e-5)) << r.output << "between the frames: " << between;
  EXPECT_GE(*fast_rmse, (between - *full_rmse) * (1.0 - 1e-5)) << r.output << "between the frames: " << between;
}

TEST(RenderCli, ProgressiveAndReferenceExcludeEachOther) {
  test::TempDir dir;
  test::expect_refused(render_cmd("--progressive --reference -o " + (dir / "a.png").string()), "--reference", dir / "a.png");
}

}  // namespace
}  // namespace tfwb
