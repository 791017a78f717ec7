#pragma once
// The fuzz targets' way into the readers that take a path: each input is written to one file
// (with the ending that picks the reader) in a folder of this process, read, and left for the
// next input to replace. Errors (tfwb::Error) are the expected answer to bad input; anything
// else escapes and is reported by libFuzzer as a crash.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>

namespace tfwb::fuzz {

inline std::filesystem::path input_folder() {
  static const std::filesystem::path folder = [] {
    const std::filesystem::path p =
        std::filesystem::temp_directory_path() / ("tfwb-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(p);
    return p;
  }();
  return folder;
}

// Writes the input as input_folder()/name and returns its path.
inline std::string write_input(const std::uint8_t* data, std::size_t size, const std::string& name) {
  const std::string path = (input_folder() / name).string();
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return path;
  if (size > 0) std::fwrite(data, 1, size, f);
  std::fclose(f);
  return path;
}

}  // namespace tfwb::fuzz
