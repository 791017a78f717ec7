// `tfwb preintegrate`: the table read back from its PFMs (parsed here, independently of the
// project's reader) equals build_preintegration_table of the same TF and slab length; diagonal
// entries are the closed form of a constant TF; bad options fail with their name and write nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "classify/preintegration/preintegration_2d.h"
#include "classify/preintegration/preintegration_table.h"
#include "support/test_support.h"
#include "widgets/paraview_preset.h"
#include "widgets/preset_json.h"
#include "widgets/rasterize.h"

namespace tfwb {
namespace {

test::CommandResult run_tfwb(const std::string& args) { return test::run_command(test::tfwb_exe() + " " + args + " 2>&1"); }

std::filesystem::path shipped(const char* name) { return std::filesystem::path(TFWB_SOURCE_DIR) / "presets" / name; }

// A PFM as its header says and its floats in file order (little-endian files only, as tfwb writes).
struct Pfm {
  std::string magic;
  int width = 0, height = 0;
  std::vector<float> values;
};
Pfm read_pfm_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  Pfm p;
  double scale = 0.0;
  in >> p.magic >> p.width >> p.height >> scale;
  in.get();  // the one whitespace byte before the samples
  EXPECT_LT(scale, 0.0) << "little-endian";
  p.values.resize(static_cast<std::size_t>(p.width) * p.height * (p.magic == "PF" ? 3 : 1));
  in.read(reinterpret_cast<char*>(p.values.data()), static_cast<std::streamsize>(p.values.size() * sizeof(float)));
  EXPECT_TRUE(in.good()) << path;
  EXPECT_EQ(in.peek(), std::char_traits<char>::eof()) << "nothing after the samples";
  return p;
}

// The table the two PFMs hold, as classify's rgba (front index fastest).
std::vector<float> table_from_pfms(const std::filesystem::path& colour, const std::filesystem::path& alpha, std::size_t n) {
  const Pfm c = read_pfm_file(colour), a = read_pfm_file(alpha);
  EXPECT_EQ(c.magic, "PF");
  EXPECT_EQ(a.magic, "Pf");
  EXPECT_EQ(c.width, static_cast<int>(n));
  EXPECT_EQ(c.height, static_cast<int>(n));
  EXPECT_EQ(a.width, static_cast<int>(n));
  EXPECT_EQ(a.height, static_cast<int>(n));
  std::vector<float> rgba(4 * n * n);
  if (c.values.size() != 3 * n * n || a.values.size() != n * n) return rgba;
  for (std::size_t k = 0; k < n * n; ++k) {
    for (int ch = 0; ch < 3; ++ch) rgba[4 * k + ch] = c.values[3 * k + ch];
    rgba[4 * k + 3] = a.values[k];
  }
  return rgba;
}

bool empty_folder(const test::TempDir& dir) { return std::filesystem::is_empty(dir.path()); }

TEST(CliPreintegrate, TablesOfAPresetEqualBuildPreintegrationTable) {
  test::TempDir dir;
  const Preset preset = load_preset(shipped("engine_block.json"));
  ASSERT_FALSE(needs_2d_table(preset.document));
  for (const auto& [name, method] : {std::pair{"exact", PreintegrationMethod::Exact},
                                     std::pair{"approx", PreintegrationMethod::Approximate},
                                     std::pair{"reference", PreintegrationMethod::Reference}}) {
    const std::size_t n = method == PreintegrationMethod::Reference ? 24 : 96;
    const auto out = dir / (std::string(name) + ".pfm");
    const auto r = run_tfwb("preintegrate " + shipped("engine_block.json").string() + " --step 0.7 --l0 0.5 --size " +
                            std::to_string(n) + " --method " + name + " -o " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const TfTable1D tf = rasterize_1d(preset.document, n, 0.5);
    const PreintegrationTable expected = build_preintegration_table(tf, 0.7, method);
    const std::vector<float> got = table_from_pfms(out, dir / (std::string(name) + "_alpha.pfm"), n);
    ASSERT_EQ(got.size(), expected.rgba.size());
    std::size_t differing = 0;
    for (std::size_t k = 0; k < got.size(); ++k) differing += got[k] != expected.rgba[k];
    EXPECT_EQ(differing, 0u) << name << ": entries equal bit for bit";
  }
}

TEST(CliPreintegrate, DiagonalIsTheClosedFormOfAConstantValue) {
  test::TempDir dir;
  const double step = 2.5, l0 = 0.8;
  const auto r = run_tfwb("preintegrate " + shipped("engine_block.json").string() + " --step 2.5 --l0 0.8 --size 64 -o " +
                          (dir / "t.pfm").string() + " --csv " + (dir / "t.csv").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const TfTable1D tf = rasterize_1d(load_preset(shipped("engine_block.json")).document, 64, l0);
  const std::vector<float> got = table_from_pfms(dir / "t.pfm", dir / "t_alpha.pfm", 64);
  ASSERT_EQ(got.size(), 4u * 64 * 64);
  int opaque = 0;
  for (std::size_t i = 0; i < 64; ++i) {
    const TfSample& e = tf.entries[i];
    const double tau = -std::log(1.0 - std::min(static_cast<double>(e.alpha), 1.0 - 1e-6)) / l0;
    const double alpha = 1.0 - std::exp(-tau * step);
    const float* v = &got[4 * (i + 64 * i)];
    EXPECT_NEAR(v[3], alpha, 1e-7) << "node " << i;
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(v[c], e.color[c] * alpha, 1e-7) << "node " << i << " channel " << c;
    opaque += alpha > 0.5;
  }
  EXPECT_GT(opaque, 0) << "the preset has opaque nodes";

  // The CSV: a header and N^2 rows, front index fastest, the PFMs' values.
  std::istringstream csv(test::read_text(dir / "t.csv"));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "i_front,i_back,s_front,s_back,r,g,b,a");
  std::size_t rows = 0;
  while (std::getline(csv, line)) {
    std::istringstream cells(line);
    std::vector<double> v;
    for (std::string cell; std::getline(cells, cell, ',');) v.push_back(std::stod(cell));
    ASSERT_EQ(v.size(), 8u) << line;
    EXPECT_EQ(v[0], static_cast<double>(rows % 64));
    EXPECT_EQ(v[1], static_cast<double>(rows / 64));
    EXPECT_NEAR(v[2], v[0] / 63.0, 1e-9);
    EXPECT_NEAR(v[3], v[1] / 63.0, 1e-9);
    for (int c = 0; c < 4; ++c) EXPECT_EQ(static_cast<float>(v[4 + c]), got[4 * rows + c]) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 64u * 64u);
}

TEST(CliPreintegrate, TwoDimensionalTfNeedsAGradientSlice) {
  test::TempDir dir;
  const auto preset = shipped("phantom_head.json");
  const auto refused = run_tfwb("preintegrate " + preset.string() + " --step 1 -o " + (dir / "t.pfm").string());
  EXPECT_NE(refused.exit_code, 0);
  EXPECT_NE(refused.output.find(preset.string() + ": is a 2D TF"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("--gradient"), std::string::npos) << refused.output;
  EXPECT_TRUE(empty_folder(dir));

  const auto r = run_tfwb("preintegrate " + preset.string() + " --step 1 --size 32 --gradient 0.25 -o " + (dir / "t.pfm").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const TfDocument doc = load_preset(preset).document;
  ASSERT_TRUE(needs_2d_table(doc));
  const TfTable2D tf = rasterize_2d(doc, 32, doc.resolution.gradient_bins, 1.0);
  const PreintegrationTable expected = build_preintegration_table(gradient_slice(tf, 0.25), 1.0);
  EXPECT_EQ(table_from_pfms(dir / "t.pfm", dir / "t_alpha.pfm", 32), expected.rgba);
}

TEST(CliPreintegrate, ParaViewPresetIsReadAsTheRendererReadsIt) {
  test::TempDir dir;
  const auto pv = dir / "pv.json";
  test::write_text(pv, R"([{"Name": "Warm", "ColorSpace": "RGB", "RGBPoints": [0, 0, 0, 1, 100, 1, 0.5, 0],
      "Points": [0, 0, 0.5, 0, 40, 0.1, 0.5, 0, 100, 0.9, 0.5, 0]}])");
  const auto r = run_tfwb("preintegrate " + pv.string() + " --step 0.5 --size 48 -o " + (dir / "t.pfm").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const TfTable1D tf = rasterize_1d(load_paraview_preset(pv).preset.document, 48, 1.0);
  EXPECT_EQ(table_from_pfms(dir / "t.pfm", dir / "t_alpha.pfm", 48), build_preintegration_table(tf, 0.5).rgba);
}

TEST(CliPreintegrate, NamedTfs) {
  test::TempDir dir;
  const auto r = run_tfwb("preintegrate ml-peaks --step 1 --size 40 -o " + (dir / "t.pfm").string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("40 x 40 exact table, slab 1 mm, l0 1 mm"), std::string::npos) << r.output;
  const auto d = run_tfwb("preintegrate default --step 1 --size 16 --gradient 1 -o " + (dir / "d.pfm").string());
  ASSERT_EQ(d.exit_code, 0) << d.output;
  const auto one = run_tfwb("preintegrate ramp --step 1 --gradient 0.5 -o " + (dir / "r.pfm").string());
  EXPECT_NE(one.exit_code, 0);
  EXPECT_NE(one.output.find("--gradient: --gradient picks a slice of a 2D TF; ramp is a 1D TF"), std::string::npos) << one.output;
}

// Each bad option: a non-zero exit, the option and what it expects in the message, no file.
TEST(CliPreintegrate, BadOptionsFailNamingThemAndWriteNothing) {
  test::TempDir dir;
  const std::string out = " -o " + (dir / "t.pfm").string() + " --csv " + (dir / "t.csv").string();
  const struct {
    std::string args, message;
  } cases[] = {
      {"ramp --step 0" + out, "--step: --step expects the slab length in mm, positive and finite, got 0"},
      {"ramp --step -2" + out, "--step: --step expects the slab length in mm, positive and finite, got -2"},
      {"ramp --step nan" + out, "--step: --step expects the slab length in mm, positive and finite, got nan"},
      {"ramp --step 2e6" + out, "--step: --step is 2e+06 mm; at most 1e6 times l0 (1 mm)"},
      {"ramp --step 1 --size 1" + out, "--size: --size expects 2 to 4096 nodes, got 1"},
      {"ramp --step 1 --size 5000" + out, "--size: --size expects 2 to 4096 nodes, got 5000"},
      {"ramp --step 1 --method exactly" + out, "--method: --method expects exact, approx or reference, got 'exactly'"},
      {"ramp --step 1 --l0 -1" + out, "--l0: --l0 expects a reference length in mm, positive and finite, got -1"},
      {"default --step 1 --gradient 1.5" + out, "--gradient: --gradient expects a normalized gradient magnitude in [0, 1]"},
      {"ramp --step 1 -o " + (dir / "t.png").string(), "t.png: -o: -o must name a .pfm file"},
      {"ramp --step 1 -o " + (dir / "missing" / "t.pfm").string(), "-o: cannot write"},
      {"ramp --step 1 -o " + (dir / "t.pfm").string() + " --csv " + (dir / "missing" / "t.csv").string(), "--csv: cannot write"},
      {"no_such_preset.json --step 1" + out, "no_such_preset.json"},
  };
  for (const auto& c : cases) {
    const auto r = run_tfwb("preintegrate " + c.args);
    EXPECT_NE(r.exit_code, 0) << c.args;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.args << "\n" << r.output;
    EXPECT_TRUE(empty_folder(dir)) << c.args;
  }
}

}  // namespace
}  // namespace tfwb
