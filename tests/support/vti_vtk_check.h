#pragma once
// VTK's own reading of a .vti file (tests/support/vti_vtk.py run by /usr/bin/python3 with
// vtkmodules), and the check that a tfwb Volume holds the same values and geometry.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "classify/volume.h"
#include "support/test_support.h"

namespace tfwb::test {

// What vti_vtk.py dumps: dims, VTK's type name, the first point and the step along each axis
// in world coordinates, and the values, x fastest.
struct VtkDump {
  Dims dims{};
  std::string type;
  Vec3d first{};
  std::array<Vec3d, 3> steps{};
  std::vector<double> values;
};

inline std::string vti_vtk_script() { return std::string(TFWB_SOURCE_DIR) + "/tests/support/vti_vtk.py"; }

// Runs vti_vtk.py with `args`; the exit code is 77 when vtkmodules cannot be imported.
inline CommandResult run_vti_vtk(const std::string& args) {
  return run_command("/usr/bin/python3 " + vti_vtk_script() + " " + args);
}

#define TFWB_SKIP_WITHOUT_VTK(result)                                                                                  \
  do {                                                                                                                 \
    if ((result).exit_code == 77 || (result).exit_code == 127)                                                         \
      GTEST_SKIP() << "/usr/bin/python3 cannot import vtkmodules, VTK's reader to check against: " << (result).output; \
    ASSERT_EQ((result).exit_code, 0) << (result).output;                                                               \
  } while (0)

inline std::optional<VtkDump> read_vtk_dump(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  VtkDump d;
  std::string line, key;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    words >> key;
    if (key == "values") break;
    if (key == "dims") words >> d.dims[0] >> d.dims[1] >> d.dims[2];
    if (key == "type") std::getline(words >> std::ws, d.type);
    if (key == "first") words >> d.first[0] >> d.first[1] >> d.first[2];
    if (key.rfind("step", 0) == 0) {
      Vec3d& s = d.steps[static_cast<std::size_t>(key[4] - '0')];
      words >> s[0] >> s[1] >> s[2];
    }
  }
  while (std::getline(in, line)) d.values.push_back(std::stod(line));
  return d;
}

// VTK's GetDataTypeAsString for each tfwb type.
inline std::string vtk_type_string(ScalarType type) {
  static const std::map<ScalarType, std::string> names{
      {ScalarType::U8, "unsigned char"}, {ScalarType::I8, "signed char"},   {ScalarType::U16, "unsigned short"},
      {ScalarType::I16, "short"},        {ScalarType::U32, "unsigned int"}, {ScalarType::I32, "int"},
      {ScalarType::F32, "float"},        {ScalarType::F64, "double"}};
  return names.at(type);
}

inline void expect_near3(const Vec3d& a, const Vec3d& b, const std::string& what) {
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(a[k], b[k], 1e-12 * (1 + std::abs(b[k]))) << what << " [" << k << "]";
}

// Equal voxel for voxel (data values), the same type, dims, first point and axis steps.
inline void expect_matches_dump(const Volume& v, const VtkDump& d, const std::string& label, bool same_type = true) {
  SCOPED_TRACE(label);
  ASSERT_EQ(v.dims(), d.dims);
  if (same_type) {
    EXPECT_EQ(vtk_type_string(v.type()), d.type);
  }
  ASSERT_EQ(v.voxel_count(), d.values.size());
  std::size_t differing = 0;
  for (std::size_t i = 0; i < d.values.size(); ++i)
    if (!(v.value(i) == d.values[i] || (std::isnan(v.value(i)) && std::isnan(d.values[i])))) {
      if (++differing < 5) ADD_FAILURE() << "voxel " << i << ": tfwb " << v.value(i) << ", VTK " << d.values[i];
    }
  EXPECT_EQ(differing, 0u);
  expect_near3(v.origin_mm(), d.first, "first point");
  for (std::size_t a = 0; a < 3; ++a) {
    const Vec3d step{v.metadata().axes[a][0] * v.spacing_mm()[a], v.metadata().axes[a][1] * v.spacing_mm()[a],
                     v.metadata().axes[a][2] * v.spacing_mm()[a]};
    expect_near3(step, d.steps[a], "step along axis " + std::to_string(a));
  }
}

}  // namespace tfwb::test
