// What tfwb writes, read by readers nobody here wrote: teem's unu reads the NRRD files (this
// Debian build of teem reads no NIfTI), VTK's vtkNIFTIImageReader the NIfTI files. Values, sizes,
// spacing and the oriented frame agree. Each test skips when its reader is not installed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <map>
#include <sstream>

#include "classify/io/nifti_orientation.h"
#include "classify/io/nifti_writer.h"
#include "classify/io/nrrd_writer.h"
#include "support/orientation_support.h"
#include "support/test_nrrd_support.h"
#include "support/test_support.h"

using namespace tfwb;
using namespace tfwb::test;
namespace fs = std::filesystem;

namespace {

const char* const kPython = "/usr/bin/python3";

std::string sh(const fs::path& path) { return "'" + path.string() + "'"; }

bool have_vtk() { return run_command(std::string(kPython) + " -c 'import vtkmodules.vtkIOImage' 2>&1").exit_code == 0; }

// "name: v v v" lines into numbers per name (non-numbers are kept out).
std::map<std::string, std::vector<double>> dump_fields(const std::string& text) {
  std::map<std::string, std::vector<double>> fields;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const std::size_t colon = line.find(": ");
    if (colon == std::string::npos) continue;
    std::istringstream values(line.substr(colon + 2));
    std::vector<double>& out = fields[line.substr(0, colon)];
    for (std::string word; values >> word;) {
      char* end = nullptr;
      const double value = std::strtod(word.c_str(), &end);  // denormals too, which stod refuses
      if (end == word.c_str() + word.size()) out.push_back(value);
    }
  }
  return fields;
}

std::map<std::string, std::vector<double>> vtk_read(const fs::path& file) {
  const CommandResult r = run_command(std::string(kPython) + " " + TFWB_SOURCE_DIR +
                                      "/tests/support/vtk_nifti_dump.py " + sh(file) + " 2>&1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dump_fields(r.output);
}

Volume oriented(const AxisSet& axes, const Vec3d& origin) {
  std::vector<std::int16_t> values(4 * 3 * 2);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = static_cast<std::int16_t>(i * 1000 - 9000);
  Volume v = volume_of<std::int16_t>({4, 3, 2}, values, {0.5, 1.0, 2.0}, origin);
  v.mutable_metadata().space = "LPS";
  v.mutable_metadata().axes = axes;
  return v;
}

}  // namespace

TEST(WritersIndependent, VtkReadsTheNiftiVoxelsAndFrame) {
  if (!have_vtk()) GTEST_SKIP() << kPython << " cannot import vtkmodules (apt install python3-vtk9)";
  TempDir dir;
  const Vec3d origin{10.5, -20.25, 30.0};
  for (const NamedAxes& set : oriented_axis_sets()) {
    Volume v = oriented(set.axes, origin);
    v.set_value_mapping(0.5, -3.0);
    const fs::path file = dir / "v.nii.gz";
    write_nifti(v, file.string());
    auto f = vtk_read(file);
    EXPECT_EQ(f["dims"], (std::vector<double>{4, 3, 2})) << set.name;
    EXPECT_EQ(f["spacing"], (std::vector<double>{0.5, 1.0, 2.0})) << set.name;
    EXPECT_EQ(f["codes"], (std::vector<double>{1, 1})) << set.name;
    EXPECT_EQ(f["slope"], (std::vector<double>{0.5, -3.0})) << set.name;
    EXPECT_EQ(f["units"], (std::vector<double>{2, 352})) << set.name;  // mm; "magic: n+1" is no number
    // The sform's rows: the RAS axes times the spacing, then the RAS origin.
    const Vec3d ras_origin = nifti_ras_of(origin, "LPS");
    ASSERT_EQ(f["srow"].size(), 12u) << set.name;
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = 0; c < 3; ++c)
        EXPECT_NEAR(f["srow"][4 * r + c], nifti_ras_of(set.axes[c], "LPS")[r] * v.spacing_mm()[c], 1e-6)
            << set.name << " srow " << r << c;
      EXPECT_NEAR(f["srow"][4 * r + 3], ras_origin[r], 1e-5) << set.name;
    }
    const bool left_handed = set.name.find("left-handed") != std::string::npos;
    EXPECT_EQ(f["qfac"], (std::vector<double>{left_handed ? -1.0 : 1.0})) << set.name;
    ASSERT_EQ(f["values"].size(), 24u) << set.name;
    if (left_handed) continue;  // VTK turns a left-handed volume around; the header was checked
    // VTK's qform matrix, built from the quaternion by VTK: the RAS axes and origin.
    ASSERT_EQ(f["qform"].size(), 12u) << set.name;
    for (std::size_t r = 0; r < 3; ++r) {
      for (std::size_t c = 0; c < 3; ++c)
        EXPECT_NEAR(f["qform"][4 * r + c], nifti_ras_of(set.axes[c], "LPS")[r], 1e-6) << set.name << " qform " << r << c;
      EXPECT_NEAR(f["qform"][4 * r + 3], ras_origin[r], 1e-5) << set.name;
    }
    for (std::size_t i = 0; i < 24; ++i)
      EXPECT_EQ(f["values"][i], v.voxels<std::int16_t>()[i]) << set.name << " voxel " << i;
  }
}

TEST(WritersIndependent, VtkReadsEveryVoxelTypeFromNifti) {
  if (!have_vtk()) GTEST_SKIP() << kPython << " cannot import vtkmodules (apt install python3-vtk9)";
  TempDir dir;
  for (ScalarType type : {ScalarType::U8, ScalarType::I8, ScalarType::U16, ScalarType::I16, ScalarType::U32,
                          ScalarType::I32, ScalarType::F32, ScalarType::F64}) {
    visit_scalar(type, [&](auto tag) {
      using T = decltype(tag);
      std::vector<T> values = telling_values<T>(24);
      if constexpr (std::is_floating_point_v<T>)
        for (T& x : values)
          if (!std::isfinite(x)) x = T(0.5);  // Python's repr of nan and inf is no number for stod
      const fs::path file = dir / "t.nii";
      write_nifti(volume_of<T>({4, 3, 2}, values), file.string());
      auto f = vtk_read(file);
      ASSERT_EQ(f["values"].size(), 24u) << scalar_name(type);
      for (std::size_t i = 0; i < 24; ++i)
        EXPECT_EQ(f["values"][i], static_cast<double>(values[i])) << scalar_name(type) << " voxel " << i;
    });
  }
}

TEST(WritersIndependent, TeemReadsTheOrientedNrrdFrameAndValues) {
  if (teem_unu().empty()) GTEST_SKIP() << "teem-unu not installed (apt install teem-apps)";
  TempDir dir;
  const Vec3d origin{10.5, -20.25, 30.0};
  for (const NamedAxes& set : oriented_axis_sets()) {
    for (const char* space : {"LPS", "RAS"}) {
      Volume v = oriented(set.axes, origin);
      v.mutable_metadata().space = space;
      const fs::path file = dir / "o.nrrd";
      write_nrrd(v, file.string());
      const CommandResult head = run_command(teem_unu() + " head " + sh(file) + " 2>&1");
      ASSERT_EQ(head.exit_code, 0) << head.output;
      const std::string what = set.name + " in " + space;
      EXPECT_NE(head.output.find(std::string("space: ") +
                                 (std::string(space) == "RAS" ? "right-anterior-superior" : "left-posterior-superior")),
                std::string::npos)
          << what << head.output;
      // teem's ascii print of the file it read: the directions and every value.
      const CommandResult ascii = run_command(teem_unu() + " save -f nrrd -e ascii -i " + sh(file) + " -o - 2>&1");
      ASSERT_EQ(ascii.exit_code, 0) << ascii.output;
      const std::string text = ascii.output;
      const std::size_t at = text.find("space directions: ");
      ASSERT_NE(at, std::string::npos) << text;
      std::string directions = text.substr(at + 18, text.find('\n', at) - at - 18);
      for (char& ch : directions)
        if (ch == '(' || ch == ')' || ch == ',') ch = ' ';
      std::istringstream in(directions);
      for (std::size_t a = 0; a < 3; ++a)
        for (std::size_t c = 0; c < 3; ++c) {
          double d = 0.0;
          in >> d;
          EXPECT_NEAR(d, set.axes[a][c] * v.spacing_mm()[a], 1e-15) << what << " axis " << a;
        }
      std::istringstream data(text.substr(text.find("\n\n") + 2));
      for (std::size_t i = 0; i < 24; ++i) {
        long long value = 0;
        data >> value;
        EXPECT_EQ(value, v.voxels<std::int16_t>()[i]) << what << " voxel " << i;
      }
    }
  }
}
