#pragma once
// A GoogleTest fixture with a fresh temporary folder and a way to write files into it, for the
// loader tests that build their inputs by hand.
#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <vector>

#include "classify/io/byte_io.h"
#include "support/test_support.h"

namespace tfwb::test {

class TempFolderTest : public ::testing::Test {
 protected:
  // Writes `bytes` as `name` in the folder; returns the file's path.
  std::string write(const std::string& name, const std::vector<std::byte>& bytes) {
    const std::string path = (dir / name).string();
    write_file_atomic(path, bytes);
    return path;
  }
  TempDir dir;
};

}  // namespace tfwb::test
