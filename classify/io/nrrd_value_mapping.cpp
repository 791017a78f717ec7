#include "classify/io/nrrd_value_mapping.h"

#include <charconv>
#include <cmath>

#include "classify/error.h"

namespace tfwb {
namespace {

double mapping_value(const NrrdHeader& header, std::string_view key, double fallback, const std::string& path) {
  const auto it = header.key_values.find(std::string(key));
  if (it == header.key_values.end()) return fallback;
  const std::string& text = it->second;
  std::size_t begin = text.find_first_not_of(" \t");
  std::size_t end = text.find_last_not_of(" \t");
  double value = 0.0;
  const char* first = begin == std::string::npos ? text.data() + text.size() : text.data() + begin;
  const char* last = end == std::string::npos ? first : text.data() + end + 1;
  if (first < last && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  if (ec != std::errc() || ptr != last || first == last || !std::isfinite(value))
    throw Error(path, line_position(header.key_lines.at(it->first)),
                std::string(key) + ": \"" + text + "\" is not a finite number");
  return value;
}

}  // namespace

ValueMapping nrrd_value_mapping(const NrrdHeader& header, const std::string& path) {
  ValueMapping mapping;
  mapping.scale = mapping_value(header, kNrrdValueScaleKey, 1.0, path);
  mapping.offset = mapping_value(header, kNrrdValueOffsetKey, 0.0, path);
  if (mapping.scale == 0.0)
    throw Error(path, line_position(header.key_lines.at(std::string(kNrrdValueScaleKey))),
                std::string(kNrrdValueScaleKey) + ": a scale of zero would map every voxel to the same value");
  return mapping;
}

}  // namespace tfwb
