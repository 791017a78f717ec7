// `tfwb export paraview` without ParaView: what render.py says (the volume it reads, the TF as
// 256 points over the preset's window in data units, the camera of tfwb render, shading, 2D
// boxes), where it reads the original file and where it writes a .vti, and every refusal
// naming the option or folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "classify/io/nrrd_writer.h"
#include "classify/volume.h"
#include "support/refusal.h"
#include "support/test_support.h"

using namespace tfwb;
using namespace tfwb::test;
namespace fs = std::filesystem;

namespace {

const std::string kPresets = std::string(TFWB_SOURCE_DIR) + "/presets/";

CommandResult export_pv(const std::string& arguments) {
  return run_command(tfwb_exe() + " export paraview " + arguments + " 2>&1");
}

std::string q(const fs::path& path) {
  std::string quoted(1, '\'');
  quoted += path.string();
  quoted += '\'';
  return quoted;
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(CliExport, OneDimensionalPresetOnASyntheticVolumeWritesAVtiAndTheTfInDataUnits) {
  TempDir dir;
  const auto r = export_pv("synthetic:phantom:32 --preset '" + kPresets + "phantom_head_1d.json' --shade --size 64x48 -o '" +
                           (dir / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir / "out" / "volume.vti"));
  const std::string py = read_text(dir / "out" / "render.py");
  EXPECT_NE(py.find("DATA_FILE = 'volume.vti'"), std::string::npos);
  EXPECT_NE(py.find("SIZE = [64, 48]"), std::string::npos);
  EXPECT_NE(py.find("SHADE = True"), std::string::npos);
  EXPECT_NE(py.find("BOXES_2D = []"), std::string::npos);
  EXPECT_NE(py.find("PROJECTION = 'orthographic'"), std::string::npos);
  // 256 table entries from the window's low end to its high end.
  const auto rgb = py.substr(py.find("RGB_POINTS = ["), py.find("OPACITY_POINTS") - py.find("RGB_POINTS = ["));
  EXPECT_EQ(count(rgb, "\n    "), 256u);
  EXPECT_NE(rgb.find("\n    -1000, "), std::string::npos) << rgb.substr(0, 200);
  EXPECT_NE(rgb.find("\n    1000, "), std::string::npos);
  const std::string readme = read_text(dir / "out" / "README.txt");
  EXPECT_NE(readme.find("mpiexec -n N pvbatch render.py"), std::string::npos);
  EXPECT_NE(readme.find("surface-scalar blend"), std::string::npos);
  EXPECT_NE(readme.find("half-angle shadows and translucency"), std::string::npos);
}

TEST(CliExport, AnNrrdIsReadAsItIsAndATwoDimensionalPresetBecomesBoxes) {
  TempDir dir;
  Volume v({16, 16, 16}, ScalarType::I16, {1.0, 1.0, 1.0});
  auto voxels = v.mutable_voxels<std::int16_t>();
  for (std::size_t i = 0; i < voxels.size(); ++i) voxels[i] = static_cast<std::int16_t>(int(i % 2000) - 1000);
  write_nrrd(v, (dir / "v.nrrd").string());
  const auto r = export_pv(q(dir / "v.nrrd") + " --preset '" + kPresets + "phantom_head.json' -o '" +
                           (dir / "out").string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_FALSE(fs::exists(dir / "out" / "volume.vti"));
  const std::string py = read_text(dir / "out" / "render.py");
  std::string data_line = "DATA_FILE = '";
  data_line += fs::absolute(dir / "v.nrrd").string();
  EXPECT_NE(py.find(data_line + "'"), std::string::npos);
  EXPECT_NE(py.find("TransferFunction2D"), std::string::npos);
  const auto boxes = py.substr(py.find("BOXES_2D = ["));
  EXPECT_GT(count(boxes.substr(0, boxes.find("]")), "\n    "), 10u);
  EXPECT_NE(r.output.find("TransferFunction2D boxes"), std::string::npos) << r.output;
}

TEST(CliExport, RefusesAFileAsTheFolderAndBadOptions) {
  TempDir dir;
  write_text(dir / "file", "x");
  const std::string base = tfwb_exe() + " export paraview synthetic:phantom:16 --preset '" + kPresets + "phantom_head_1d.json' ";
  expect_refused(base + "-o '" + (dir / "file").string() + "' 2>&1", (dir / "file").string() + ": exists and is not a folder");
  expect_refused(base + "--background 1,2 -o '" + (dir / "a").string() + "' 2>&1", "--background expects r,g,b", dir / "a");
  expect_refused(base + "--view +w -o '" + (dir / "b").string() + "' 2>&1", "--view expects +x", dir / "b");
  expect_refused(base + "--zoom 0 -o '" + (dir / "c").string() + "' 2>&1", "--zoom must be positive", dir / "c");
  expect_refused(base + "--eye-distance 5 -o '" + (dir / "d").string() + "' 2>&1", "--eye-distance needs --perspective", dir / "d");
  expect_refused(base + "--perspective 200 -o '" + (dir / "e").string() + "' 2>&1", "--perspective expects", dir / "e");
  // The camera options are tfwb render's (app/camera_args.h): non-finite values name their option.
  expect_refused(base + "--azimuth nan -o '" + (dir / "g").string() + "' 2>&1", "--azimuth must be a finite angle", dir / "g");
  expect_refused(base + "--elevation inf -o '" + (dir / "h").string() + "' 2>&1", "--elevation must be a finite angle", dir / "h");
  expect_refused(base + "--zoom inf -o '" + (dir / "i").string() + "' 2>&1", "--zoom must be positive and finite", dir / "i");
  expect_refused(tfwb_exe() + " export paraview synthetic:phantom:16 --preset '" + (dir / "none.json").string() + "' -o '" +
                     (dir / "f").string() + "' 2>&1",
                 (dir / "none.json").string(), dir / "f");
}
