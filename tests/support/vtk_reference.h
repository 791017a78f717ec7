#pragma once
// VTK as the independent reader of the legacy VTK and SLC tests: runs tests/support/vtk_reference.py
// with /usr/bin/python3 and VTK's Python modules, reads back what VTK read (values, dims, spacing,
// origin) and compares a tfwb volume with it voxel for voxel and the geometry exactly.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "classify/volume.h"
#include "support/test_support.h"

namespace tfwb::test {

inline std::string vtk_reference_script() { return std::string(TFWB_SOURCE_DIR) + "/tests/support/vtk_reference.py"; }

// Whether /usr/bin/python3 imports the VTK modules the script needs (asked once).
inline bool vtk_python_available() {
  static const bool available =
      run_command("/usr/bin/python3 -c 'import vtkmodules.vtkIOLegacy, vtkmodules.vtkIOImage, numpy'").exit_code == 0;
  return available;
}

// What VTK read from a file.
struct VtkReading {
  Dims dims{0, 0, 0};
  Vec3d spacing{0, 0, 0}, origin{0, 0, 0};
  std::string dtype;  // numpy's name: "uint8", "float32"
  std::size_t components = 0;
  std::vector<char> values;  // little-endian, x fastest
};

// A reading that the script wrote as `prefix`.bin and `prefix`.txt.
inline VtkReading vtk_reading(const std::string& prefix) {
  VtkReading reading;
  std::istringstream text(read_text(prefix + ".txt"));
  std::string key;
  while (text >> key) {
    if (key == "dims") text >> reading.dims[0] >> reading.dims[1] >> reading.dims[2];
    if (key == "spacing") text >> reading.spacing[0] >> reading.spacing[1] >> reading.spacing[2];
    if (key == "origin") text >> reading.origin[0] >> reading.origin[1] >> reading.origin[2];
    if (key == "dtype") text >> reading.dtype;
    if (key == "components") text >> reading.components;
  }
  const std::string values = read_text(prefix + ".bin");
  reading.values.assign(values.begin(), values.end());
  return reading;
}

// Reads `path` with VTK (kind "legacy" or "slc"), the array named `array` or the active scalars;
// the files go into `folder`. Fails the test (and returns an empty reading) when the script fails.
inline VtkReading vtk_read(const std::string& kind, const std::filesystem::path& path, const std::filesystem::path& folder,
                           const std::string& array = "") {
  const std::string out = (folder / ("vtk_reading_" + path.stem().string() + (array.empty() ? "" : "_" + array))).string();
  const auto r = run_command("/usr/bin/python3 " + vtk_reference_script() + " dump " + kind + " '" + path.string() +
                             "' '" + out + "'" + (array.empty() ? "" : " '" + array + "'"));
  if (r.exit_code != 0) {
    ADD_FAILURE() << "VTK could not read " << path << ": " << r.output;
    return {};
  }
  return vtk_reading(out);
}

inline const char* numpy_name(ScalarType type) {
  switch (type) {
    case ScalarType::U8: return "uint8";
    case ScalarType::I8: return "int8";
    case ScalarType::U16: return "uint16";
    case ScalarType::I16: return "int16";
    case ScalarType::U32: return "uint32";
    case ScalarType::I32: return "int32";
    case ScalarType::F32: return "float32";
    case ScalarType::F64: break;
  }
  return "float64";
}

// tfwb's volume holds what VTK read: same dims, spacing and origin exactly, same type, every
// voxel's bytes equal (the tests run on little-endian machines, as the .bin files are).
inline void expect_same_as_vtk(const Volume& v, const VtkReading& vtk, const std::string& what) {
  EXPECT_EQ(v.dims(), vtk.dims) << what;
  EXPECT_EQ(v.spacing_mm(), vtk.spacing) << what;
  EXPECT_EQ(v.origin_mm(), vtk.origin) << what;
  EXPECT_EQ(numpy_name(v.type()), vtk.dtype) << what;
  EXPECT_EQ(vtk.components, 1u) << what;
  ASSERT_EQ(v.byte_size(), vtk.values.size()) << what;
  const std::size_t size = scalar_size(v.type());
  std::size_t differing = 0, first = 0;
  for (std::size_t i = 0; i < v.voxel_count(); ++i)
    if (std::memcmp(v.bytes().data() + i * size, vtk.values.data() + i * size, size) != 0 && differing++ == 0) first = i;
  EXPECT_EQ(differing, 0u) << what << ": first differing voxel " << first << ", tfwb " << v.value(first);
}

}  // namespace tfwb::test

#define TFWB_REQUIRE_VTK_PYTHON()                                                                    \
  do {                                                                                               \
    if (!::tfwb::test::vtk_python_available())                                                       \
      GTEST_SKIP() << "/usr/bin/python3 cannot import vtkmodules and numpy: VTK is the independent " \
                      "reader of this test";                                                         \
  } while (0)
