#pragma once
// For the DICOM tests: pydicom (Debian's python3-pydicom, run by /usr/bin/python3) as the
// independent reader, and tests/support/dicom_fixtures.py, which makes variants of real series.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "support/test_support.h"

namespace tfwb::test {

// True when /usr/bin/python3 imports pydicom and numpy.
inline bool pydicom_available() {
  static const bool available =
      run_command("/usr/bin/python3 -c 'import pydicom, numpy' >/dev/null 2>&1").exit_code == 0;
  return available;
}

inline std::string dicom_fixtures_script() {
  return std::string(TFWB_SOURCE_DIR) + "/tests/support/dicom_fixtures.py";
}

// `dicom_fixtures.py make KIND SRC OUT`; fails the test when the script fails.
inline std::filesystem::path make_dicom_variant(const std::string& kind, const std::filesystem::path& source,
                                                const std::filesystem::path& out) {
  const CommandResult r = run_command("/usr/bin/python3 '" + dicom_fixtures_script() + "' make " + kind + " '" +
                                      source.string() + "' '" + out.string() + "' 2>&1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return out;
}

// pydicom's reading of the series in `folder`: data values (after rescale) and geometry.
struct PydicomVolume {
  std::vector<double> values;
  nlohmann::json geometry;  // dims, spacing, origin, axes, order
};

inline PydicomVolume pydicom_volume(const std::filesystem::path& folder, const std::filesystem::path& scratch) {
  const std::string out = (scratch / "pydicom").string();
  const CommandResult r =
      run_command("/usr/bin/python3 '" + dicom_fixtures_script() + "' dump '" + folder.string() + "' '" + out + "' 2>&1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  PydicomVolume v;
  const std::string raw = read_text(out + ".raw");
  v.values.resize(raw.size() / sizeof(double));
  std::memcpy(v.values.data(), raw.data(), v.values.size() * sizeof(double));
  v.geometry = nlohmann::json::parse(read_text(out + ".json"));
  return v;
}

}  // namespace tfwb::test

#define TFWB_REQUIRE_PYDICOM()                                                                 \
  do {                                                                                         \
    if (!::tfwb::test::pydicom_available())                                                    \
      GTEST_SKIP() << "/usr/bin/python3 with pydicom and numpy is needed (Debian python3-pydicom)"; \
  } while (0)
