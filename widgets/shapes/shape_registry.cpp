#include "widgets/shapes/shape_registry.h"

#include <array>
#include <utility>

#include "classify/io/text_parse.h"

namespace tfwb {
namespace {

template <class T>
constexpr ShapeInfo info_of() {
  using Tr = ShapeTraits<T>;
  WidgetShape (*from_drag)(Vec2, Vec2) = nullptr;
  if constexpr (Tr::dimensions == 2) from_drag = [](Vec2 a, Vec2 b) { return WidgetShape{Tr::from_drag(a, b)}; };
  return {Tr::name, Tr::label, Tr::dimensions, [] { return WidgetShape{T{}}; }, from_drag};
}

template <std::size_t... I>
constexpr auto make_table(std::index_sequence<I...>) {
  return std::array<ShapeInfo, sizeof...(I)>{info_of<std::variant_alternative_t<I, WidgetShape>>()...};
}

constexpr auto kShapes = make_table(std::make_index_sequence<std::variant_size_v<WidgetShape>>{});

}  // namespace

std::span<const ShapeInfo> registered_shapes() { return kShapes; }

const ShapeInfo* find_shape(std::string_view name) {
  for (const ShapeInfo& s : kShapes)
    if (name == s.name) return &s;
  return nullptr;
}

std::optional<WidgetShape> default_shape(std::string_view name) {
  if (const ShapeInfo* s = find_shape(name)) return s->make_default();
  return std::nullopt;
}

std::string shape_names(int dimensions, const char* last_separator) {
  std::vector<std::string_view> names;
  for (const ShapeInfo& s : kShapes)
    if (dimensions == 0 || s.dimensions == dimensions) names.push_back(s.name);
  return join_list(names, ", ", last_separator);
}

}  // namespace tfwb
