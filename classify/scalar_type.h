#pragma once
// The voxel types a Volume keeps in their native form.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace tfwb {

enum class ScalarType : std::uint8_t { U8, I8, U16, I16, U32, I32, F32, F64 };

std::size_t scalar_size(ScalarType type);
bool is_floating(ScalarType type);
// Short names used on the command line and in messages: u8 i8 u16 i16 u32 i32 f32 f64.
std::string_view scalar_name(ScalarType type);
std::optional<ScalarType> parse_scalar_name(std::string_view name);

// Calls f(T{}) with the C++ type of `type`, e.g. visit_scalar(t, [&](auto tag) { using T = decltype(tag); });
template <class F>
decltype(auto) visit_scalar(ScalarType type, F&& f) {
  switch (type) {
    case ScalarType::U8: return f(std::uint8_t{});
    case ScalarType::I8: return f(std::int8_t{});
    case ScalarType::U16: return f(std::uint16_t{});
    case ScalarType::I16: return f(std::int16_t{});
    case ScalarType::U32: return f(std::uint32_t{});
    case ScalarType::I32: return f(std::int32_t{});
    case ScalarType::F32: return f(float{});
    case ScalarType::F64: break;
  }
  return f(double{});
}

template <class T> constexpr ScalarType scalar_type_of();
template <> constexpr ScalarType scalar_type_of<std::uint8_t>() { return ScalarType::U8; }
template <> constexpr ScalarType scalar_type_of<std::int8_t>() { return ScalarType::I8; }
template <> constexpr ScalarType scalar_type_of<std::uint16_t>() { return ScalarType::U16; }
template <> constexpr ScalarType scalar_type_of<std::int16_t>() { return ScalarType::I16; }
template <> constexpr ScalarType scalar_type_of<std::uint32_t>() { return ScalarType::U32; }
template <> constexpr ScalarType scalar_type_of<std::int32_t>() { return ScalarType::I32; }
template <> constexpr ScalarType scalar_type_of<float>() { return ScalarType::F32; }
template <> constexpr ScalarType scalar_type_of<double>() { return ScalarType::F64; }

}  // namespace tfwb
