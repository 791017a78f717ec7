#pragma once
// Values written as bytes in a chosen byte order, for the loader tests' hand-made files.
#include <algorithm>
#include <cstddef>
#include <cstring>
#include <vector>

#include "classify/io/byte_io.h"

namespace tfwb::test {

inline Endian big_endian_if(bool big) { return big ? Endian::Big : Endian::Little; }

// `value`'s bytes in `order`, at `offset` of `out` (which holds them already).
template <class T>
void put_in_order(std::vector<std::byte>& out, std::size_t offset, T value, Endian order) {
  std::byte raw[sizeof(T)];
  std::memcpy(raw, &value, sizeof(T));
  if (order != host_endian()) std::reverse(raw, raw + sizeof(T));
  std::memcpy(out.data() + offset, raw, sizeof(T));
}

// `values` one after the other, each in `order`.
template <class T>
std::vector<std::byte> bytes_in_order(const std::vector<T>& values, Endian order) {
  std::vector<std::byte> out(values.size() * sizeof(T));
  for (std::size_t i = 0; i < values.size(); ++i) put_in_order(out, i * sizeof(T), values[i], order);
  return out;
}

}  // namespace tfwb::test
