#pragma once
// The registry of widget shapes: WidgetShape, the variant of every registered shape, is the one
// list. Everything else (widget.h's value, support, validation; rasterize; handles; presets; the
// GUI's tools, inspector, outlines and scripts) reads it through ShapeTraits (shape_types.h).
// Adding a shape: its own widgets/shapes/<shape>.{h,cpp}, and its name in the list below (with
// its #include). A shape whose traits lack a piece fails the static_asserts below.
#include <concepts>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

#include "widgets/shapes/box_1d.h"
#include "widgets/shapes/box_2d.h"
#include "widgets/shapes/ellipse_2d.h"
#include "widgets/shapes/gaussian_1d.h"
#include "widgets/shapes/gaussian_2d.h"
#include "widgets/shapes/ramp_1d.h"
#include "widgets/shapes/ramp_2d.h"
#include "widgets/shapes/triangle_2d.h"

namespace tfwb {

// The registered shapes, in the order the GUI lists them.
using WidgetShape = std::variant<Gaussian1D, Box1D, Ramp1D, Gaussian2D, Triangle2D, Ramp2D, Box2D, Ellipse2D>;

namespace shape_registry_detail {
// Accepts every kind of field, to check that fields() compiles for a shape.
struct AnyFieldVisitor {
  void number(const char*, const char*, const double&, const FieldRange&) {}
  void flag(const char*, const char*, const bool&) {}
  template <class E, std::size_t N>
  void choice(const char*, const char*, const E&, const std::array<const char*, N>&) {}
};
struct AnyRowAdd {
  void operator()(std::size_t, double) const {}
};
}  // namespace shape_registry_detail

// What every shape's traits provide.
template <class T>
concept RegisteredShape = std::regular<T> && requires(const T& x, T& m, double v, double& op, Vec2 p, HandleKind k,
                                                      shape_registry_detail::AnyFieldVisitor& fv) {
  { ShapeTraits<T>::name } -> std::convertible_to<const char*>;
  { ShapeTraits<T>::label } -> std::convertible_to<const char*>;
  { ShapeTraits<T>::dimensions } -> std::convertible_to<int>;
  { ShapeTraits<T>::value(x, v, v) } -> std::same_as<double>;
  { ShapeTraits<T>::support(x) } -> std::same_as<DomainRect>;
  ShapeTraits<T>::fields(x, fv);
  { ShapeTraits<T>::problem(x) } -> std::same_as<std::string>;
  ShapeTraits<T>::finish_sanitize(m);
  { ShapeTraits<T>::handles(x, v) } -> std::same_as<std::vector<Handle>>;
  { ShapeTraits<T>::body(x, v) } -> std::same_as<Vec2>;
  { ShapeTraits<T>::drag(m, k, p, p, op) } -> std::same_as<bool>;
};
// ... and what a 2D shape's add.
template <class T>
concept RegisteredShape2D = RegisteredShape<T> && ShapeTraits<T>::dimensions == 2 &&
                            requires(const T& x, Vec2 p, int n, RowGrid& grid, shape_registry_detail::AnyRowAdd add) {
                              { ShapeTraits<T>::contains(x, p) } -> std::same_as<bool>;
                              { ShapeTraits<T>::outline(x, n) } -> std::same_as<std::vector<ShapeOutline>>;
                              { ShapeTraits<T>::from_drag(p, p) } -> std::same_as<T>;
                              ShapeTraits<T>::prepare_rows(x, grid);
                              ShapeTraits<T>::add_row(x, grid, 0.5, add);
                            };
template <class T>
concept CompleteShape =
    RegisteredShape<T> && (ShapeTraits<T>::dimensions == 1 || RegisteredShape2D<T>) &&
    (ShapeTraits<T>::dimensions == 1 || ShapeTraits<T>::dimensions == 2);

namespace shape_registry_detail {
template <class V>
struct Check;
template <class... T>
struct Check<std::variant<T...>> {
  static constexpr bool complete = (CompleteShape<T> && ...);
  static consteval bool unique_names() {
    const std::string_view names[] = {ShapeTraits<T>::name...};
    for (std::size_t i = 0; i < sizeof...(T); ++i)
      for (std::size_t j = i + 1; j < sizeof...(T); ++j)
        if (names[i] == names[j]) return false;
    return true;
  }
};
}  // namespace shape_registry_detail
static_assert(shape_registry_detail::Check<WidgetShape>::complete,
              "a registered shape's ShapeTraits lack a piece (see RegisteredShape / RegisteredShape2D)");
static_assert(shape_registry_detail::Check<WidgetShape>::unique_names(), "two registered shapes share a name");

// What the GUI and file formats list of each registered shape, in registry order.
struct ShapeInfo {
  const char* name;   // presets' "kind", scripts' and the 2D tools' name
  const char* label;  // what the GUI shows
  int dimensions;     // 1: the (s, opacity) editor; 2: the (s, g) editor
  WidgetShape (*make_default)();                 // T{}: the shape's one default
  WidgetShape (*from_drag)(Vec2 from, Vec2 to);  // 2D: the shape a create drag makes; 1D: nullptr
};
std::span<const ShapeInfo> registered_shapes();
// nullptr when no registered shape has that name.
const ShapeInfo* find_shape(std::string_view name);
std::optional<WidgetShape> default_shape(std::string_view name);
// The registered names, comma separated ("gaussian1d, box1d, ..."), for messages; `dimensions`
// 0: all, else only those.
std::string shape_names(int dimensions = 0, const char* last_separator = ", ");

// Calls f(ShapeTraits<T>{}, x) with the shape's alternative x (const or not, as the shape).
template <class Shape, class F>
decltype(auto) visit_shape(Shape&& shape, F&& f) {
  return std::visit([&]<class X>(X&& x) -> decltype(auto) { return f(ShapeTraits<std::remove_cvref_t<X>>{}, x); },
                    std::forward<Shape>(shape));
}

// Lists a shape's fields to v (shape_types.h).
template <class Shape, class V>
void visit_fields(Shape&& shape, V& v) {
  visit_shape(std::forward<Shape>(shape), [&]<class Tr>(Tr, auto& x) { Tr::fields(x, v); });
}

}  // namespace tfwb
