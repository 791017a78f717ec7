#pragma once
// Helpers shared by the NRRD tests: files written by hand, volumes with telling values, and
// capturing tfwb::Error to check what it names.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "classify/error.h"
#include "classify/volume.h"
#include "support/test_support.h"

namespace tfwb::test {

inline void write_bytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

template <class T>
std::string bytes_of(const std::vector<T>& values) {
  return std::string(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
}

// The same values with each element's bytes reversed (the other byte order).
template <class T>
std::string swapped_bytes_of(const std::vector<T>& values) {
  std::string bytes = bytes_of(values);
  for (std::size_t i = 0; i < bytes.size(); i += sizeof(T)) std::reverse(bytes.begin() + i, bytes.begin() + i + sizeof(T));
  return bytes;
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Runs f and returns the Error it throws; records a failure when it throws nothing.
template <class F>
Error capture_error(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "expected a tfwb::Error";
  return Error("", "", "");
}

// Values that exercise every bit of a voxel type: its extremes, zero, and a spread in between
// (for floats also -0, the smallest denormal, infinities and a quiet NaN).
template <class T>
std::vector<T> telling_values(std::size_t count) {
  std::vector<T> values(count);
  for (std::size_t i = 0; i < count; ++i) {
    if constexpr (std::is_floating_point_v<T>)
      values[i] = static_cast<T>((static_cast<double>(i) - static_cast<double>(count) / 2.0) * 0.37 + 1.0 / 3.0);
    else
      values[i] = static_cast<T>(static_cast<std::uint64_t>(i) * 2654435761u);
  }
  const T specials[] = {std::numeric_limits<T>::lowest(), std::numeric_limits<T>::max(), T(0)};
  for (std::size_t i = 0; i < 3 && i < count; ++i) values[i] = specials[i];
  if constexpr (std::is_floating_point_v<T>) {
    const T more[] = {T(-0.0), std::numeric_limits<T>::denorm_min(), std::numeric_limits<T>::infinity(),
                      -std::numeric_limits<T>::infinity(), std::numeric_limits<T>::quiet_NaN(),
                      std::numeric_limits<T>::epsilon()};
    for (std::size_t i = 0; i < 6 && i + 3 < count; ++i) values[i + 3] = more[i];
  }
  return values;
}

template <class T>
Volume volume_of(const Dims& dims, const std::vector<T>& values, Vec3d spacing = {1, 1, 1}, Vec3d origin = {0, 0, 0}) {
  Volume v(dims, scalar_type_of<T>(), spacing, origin, "test");
  std::memcpy(v.mutable_bytes().data(), values.data(), values.size() * sizeof(T));
  return v;
}

inline bool same_bytes(const Volume& a, const Volume& b) {
  return a.byte_size() == b.byte_size() && std::memcmp(a.bytes().data(), b.bytes().data(), a.byte_size()) == 0;
}

}  // namespace tfwb::test
