#include "classify/scalar_type.h"

#include <array>

namespace tfwb {
namespace {
constexpr std::array<std::string_view, 8> kNames = {"u8", "i8", "u16", "i16", "u32", "i32", "f32", "f64"};
constexpr std::array<std::size_t, 8> kSizes = {1, 1, 2, 2, 4, 4, 4, 8};
}  // namespace

std::size_t scalar_size(ScalarType type) { return kSizes[static_cast<std::size_t>(type)]; }
bool is_floating(ScalarType type) { return type == ScalarType::F32 || type == ScalarType::F64; }
std::string_view scalar_name(ScalarType type) { return kNames[static_cast<std::size_t>(type)]; }

std::optional<ScalarType> parse_scalar_name(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (kNames[i] == name) return static_cast<ScalarType>(i);
  return std::nullopt;
}

}  // namespace tfwb
