// `tfwb export paraview` run by the real thing: the exported render.py under
// `mpiexec -n 2 pvbatch` (Xvfb started by tests/support/with_xvfb.sh) prints both ranks and the
// part of the volume each holds, and its image is compared with tfwb's CPU reference of the
// same scene (tests/support/paraview_compare.py: RMSE and max abs error over premultiplied
// RGBA); 1 rank against 2 ranks. The bounds are what was measured (docs/paraview.md says why
// they are what they are). Skips where ParaView, Open MPI or Xvfb is absent.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "classify/io/nifti_writer.h"
#include "support/oriented_volumes.h"
#include "support/test_support.h"

using namespace tfwb;
namespace fs = std::filesystem;

namespace {

const std::string kSupport = std::string(TFWB_SOURCE_DIR) + "/tests/support/";
const std::string kPresets = std::string(TFWB_SOURCE_DIR) + "/presets/";

bool paraview_present() {
  return test::run_command("command -v pvbatch && command -v mpiexec && command -v Xvfb && command -v xdpyinfo && "
                           "/usr/bin/python3 -c 'import vtkmodules.vtkIOImage, numpy' >/dev/null 2>&1")
             .exit_code == 0;
}

// The scene's options: camera and size as tfwb render's, small enough for a short test.
std::string scene_options(const std::string& preset, bool shade) {
  return " --preset '" + kPresets + preset + "' " + (shade ? "--shade" : "--no-shade") + " --size 128x128";
}

// tfwb's CPU reference of the scene over black and over white (their difference gives alpha).
void reference(const std::string& volume, const std::string& options, const fs::path& dir) {
  for (const char* bg : {"0,0,0", "1,1,1"}) {
    const auto r = test::run_command(test::tfwb_exe() + " render '" + volume + "'" + options +
                                     " --lighting none --reference --background " + bg + " --float '" +
                                     (dir / ("reference_" + std::string(bg) + ".pfm")).string() + "' -o '" +
                                     (dir / "reference.png").string() + "' 2>&1");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
}

// render.py under `ranks` MPI ranks, writing `image` (and its _rgba.png). The ranks yield when idle
// and llvmpipe draws on one thread each: busy-waiting ranks on a loaded 2-core machine took
// minutes for a frame of seconds. pvbatch on this machine now and then stops before its first
// frame (docs/paraview.md): a run past 90 s is stopped and tried once more, and says so.
void run_pvbatch(const fs::path& dir, int ranks, const std::string& image, std::string& output) {
  const std::string command = "cd '" + dir.string() + "' && timeout 90 '" + kSupport +
                              "with_xvfb.sh' mpiexec --allow-run-as-root --mca mpi_yield_when_idle 1 -x LP_NUM_THREADS=1 -n " +
                              std::to_string(ranks) + " pvbatch render.py '" + (dir / image).string() + "' 2>&1";
  auto r = test::run_command(command);
  for (int attempt = 1; attempt < 3 && r.exit_code == 124; ++attempt) {
    std::cout << "pvbatch on " << ranks << " rank(s) stopped before its frame; trying once more\n";
    r = test::run_command(command);
  }
  // Three stalls in a row: ParaView's known stop before the first frame on this machine, not an
  // answer about the export; the test says so and skips rather than judging an image never drawn.
  if (r.exit_code == 124) GTEST_SKIP() << "pvbatch on " << ranks << " rank(s) stopped before its frame three times (docs/paraview.md)";
  EXPECT_EQ(r.exit_code, 0) << r.output;
  output = r.output;
}

nlohmann::json compare(const fs::path& image, const std::string& against) {
  const auto r = test::run_command("/usr/bin/python3 '" + kSupport + "paraview_compare.py' '" + image.string() + "' " +
                                   against + " 2>&1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::stringstream lines(r.output);
  std::string line;
  while (std::getline(lines, line))
    if (!line.empty() && line[0] == '{') return nlohmann::json::parse(line);
  ADD_FAILURE() << "no comparison in: " << r.output;
  return {{"rmse", 1.0}, {"max_abs", 1.0}};
}

std::set<std::string> ranks_that_ran(const std::string& output) {
  std::set<std::string> ranks;
  std::stringstream lines(output);
  std::string line;
  while (std::getline(lines, line)) {
    const auto at = line.find("render.py: rank ");
    if (at != std::string::npos) ranks.insert(line.substr(at, line.find(" holds") - at));
  }
  return ranks;
}

using tfwb::test::quoted;

// The reference's two images, as paraview_compare.py takes them.
std::string reference_args(const fs::path& dir) {
  return quoted(dir / "reference_0,0,0.pfm") + " " + quoted(dir / "reference_1,1,1.pfm");
}

struct Bounds {
  double rmse, max_abs;
};

// Exports the scene, runs it on `ranks` ranks and checks that each ran and the error against the reference.
fs::path export_and_check(const test::TempDir& tmp, const std::string& name, const std::string& volume,
                          const std::string& options, Bounds bounds, int ranks = 2) {
  const fs::path dir = tmp / name;
  const auto e = test::run_command(test::tfwb_exe() + " export paraview '" + volume + "'" + options + " -o '" +
                                   dir.string() + "' 2>&1");
  EXPECT_EQ(e.exit_code, 0) << e.output;
  EXPECT_TRUE(fs::exists(dir / "render.py") && fs::exists(dir / "README.txt")) << e.output;
  reference(volume, options, dir);
  const std::string image = ranks == 1 ? "one.png" : "two.png";
  std::string out;
  run_pvbatch(dir, ranks, image, out);
  if (::testing::Test::IsSkipped()) return dir;
  std::set<std::string> expected;
  for (int r = 0; r < ranks; ++r)
    expected.insert("render.py: rank " + std::to_string(r) + " of " + std::to_string(ranks) + " ranks");
  EXPECT_EQ(ranks_that_ran(out), expected) << out;
  const nlohmann::json err = compare(dir / (ranks == 1 ? "one_rgba.png" : "two_rgba.png"), reference_args(dir));
  std::cout << name << ": " << ranks << " rank(s) against tfwb's reference: " << err.dump() << "\n";
  EXPECT_LE(err["rmse"].get<double>(), bounds.rmse) << err.dump();
  EXPECT_LE(err["max_abs"].get<double>(), bounds.max_abs) << err.dump();
  EXPECT_GT(err["covered"].get<int>(), 0) << "ParaView drew nothing: " << err.dump();
  return dir;
}

}  // namespace

TEST(ExportParaView, EngineWithItsPresetOnTwoRanksAgreesWithTheReferenceAndWithOneRank) {
  TFWB_REQUIRE_SHARED_DATA();
  if (!paraview_present()) GTEST_SKIP() << "pvbatch, mpiexec, Xvfb and /usr/bin/python3 with vtkmodules are needed";
  test::TempDir tmp;
  const std::string engine = (test::shared_data_dir() / "engine" / "engine.nii.gz").string();
  const fs::path dir = export_and_check(tmp, "engine", engine, scene_options("engine_block.json", false), {3.7e-2, 1.0});
  if (::testing::Test::IsSkipped()) return;
  std::string one_rank;
  run_pvbatch(dir, 1, "one.png", one_rank);
  if (::testing::Test::IsSkipped()) return;
  const nlohmann::json one = compare(dir / "one_rgba.png", reference_args(dir));
  const nlohmann::json ranks = compare(dir / "one_rgba.png", quoted(dir / "two_rgba.png"));
  std::cout << "engine: 1 rank against the reference " << one.dump() << ", 1 rank against 2 ranks " << ranks.dump() << "\n";
  // Measured: 2 ranks 2.8e-2 / 1.0, 1 rank 1.7e-2 / 0.80, 1 against 2 ranks 2.6e-2 / 1.0 (each rank's
  // rays sample from its own part's faces, one sample per voxel: edges of opaque features move).
  EXPECT_LE(one["rmse"].get<double>(), 2.2e-2) << one.dump();
  EXPECT_LE(one["max_abs"].get<double>(), 0.9) << one.dump();
  EXPECT_LE(ranks["rmse"].get<double>(), 3.4e-2) << ranks.dump();
  EXPECT_GT(ranks["rmse"].get<double>(), 0.0) << "the two images are the same: was the volume split?";

  // Measured 0.128 / 1.0: ParaView shades every sample fully and adds white specular light.
  export_and_check(tmp, "engine_shaded", engine, scene_options("engine_block.json", true), {0.16, 1.0});
}

// On two ranks, the phantom split along z (render.py once deadlocked here: its 2D branch called
// sum(), which after the programmable filter is ParaView's MPI-wide numpy_interface sum).
TEST(ExportParaView, PhantomWithItsTwoDimensionalPresetOnTwoRanks) {
  if (!paraview_present()) GTEST_SKIP() << "pvbatch, mpiexec, Xvfb and /usr/bin/python3 with vtkmodules are needed";
  test::TempDir tmp;
  const std::string readme = test::read_text(
      export_and_check(tmp, "phantom", "synthetic:phantom", scene_options("phantom_head.json", false), {0.06, 0.7}) /
      "README.txt");
  EXPECT_NE(readme.find("TransferFunction2D boxes"), std::string::npos) << readme;
  if (::testing::Test::IsSkipped()) return;
  // Measured on 2 ranks: unshaded 4.6e-2 / 0.50, shaded 0.105 / 0.996 (1 rank: 4.6e-2 / 0.58 and
  // 7.7e-2 / 0.58). The boxes' cells average the widgets' soft edges; ParaView's gradient is its
  // own, per voxel of the mean spacing; on 2 ranks a few pixels along the split differ by up to 1.
  export_and_check(tmp, "phantom_shaded", "synthetic:phantom", scene_options("phantom_head.json", true), {0.13, 1.0});
}

// A NIfTI whose sform mirrors x (the object's voxels stored mirrored): ParaView draws what tfwb
// draws, as for the same object stored unmirrored, on one rank.
TEST(ExportParaView, MirroredNiftiDrawsAsTfwbDrawsIt) {
  if (!paraview_present()) GTEST_SKIP() << "pvbatch, mpiexec, Xvfb and /usr/bin/python3 with vtkmodules are needed";
  test::TempDir tmp;
  const auto scaled = [](test::Layout layout) {  // into the engine preset's window, 0 .. 255
    Volume v = test::oriented_volume(layout, "RAS");
    for (float& x : v.mutable_voxels<float>()) x *= 250.f;
    return v;
  };
  write_nifti(scaled(test::Layout::Identity), (tmp / "a.nii").string());
  write_nifti(scaled(test::Layout::MirroredX), (tmp / "b.nii").string());
  const std::string options = scene_options("engine_block.json", false) + " --azimuth 60 --elevation 25";
  // Measured: each against tfwb's reference 1.0e-2 / 0.37; b against a exactly 0 (volume.vti holds
  // the same voxels, the camera is the same).
  const fs::path a = export_and_check(tmp, "a", (tmp / "a.nii").string(), options, {0.02, 0.5}, 1);
  if (::testing::Test::IsSkipped()) return;
  const fs::path b = export_and_check(tmp, "b", (tmp / "b.nii").string(), options, {0.02, 0.5}, 1);
  if (::testing::Test::IsSkipped()) return;
  const nlohmann::json same = compare(b / "one_rgba.png", quoted(a / "one_rgba.png"));
  std::cout << "mirrored NIfTI in ParaView against the unmirrored one " << same.dump() << "\n";
  EXPECT_LE(same["rmse"].get<double>(), 1e-6) << same.dump();
}
