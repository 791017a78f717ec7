#include "widgets/widget.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tfwb {
namespace {

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

template <class Visit>
void for_each_style_parameter(const WidgetStyle& st, Visit&& visit) {
  static const char* color_names[3] = {"color[0]", "color[1]", "color[2]"};
  static const char* indirect_names[3] = {"indirect[0]", "indirect[1]", "indirect[2]"};
  for (int c = 0; c < 3; ++c) visit(color_names[c], st.color[c]);
  visit("opacity", st.opacity);
  for (int c = 0; c < 3; ++c) visit(indirect_names[c], st.indirect[c]);
  visit("shading", st.shading);
}

// Passes each numeric field of a shape on as visit(key, value, range) (flags and choices are
// always valid).
template <class Visit>
struct NumberFields {
  Visit& visit;
  template <class D>
  void number(const char* key, const char*, D& v, const FieldRange& r) {
    visit(key, v, r);
  }
  template <class B>
  void flag(const char*, const char*, B&) {}
  template <class E, std::size_t N>
  void choice(const char*, const char*, E&, const std::array<const char*, N>&) {}
};

template <class Shape, class Visit>
void for_each_number(Shape& shape, Visit&& visit) {
  NumberFields<Visit> numbers{visit};
  visit_fields(shape, numbers);
}

}  // namespace

const char* shape_name(const WidgetShape& shape) {
  return visit_shape(shape, []<class Tr>(Tr, const auto&) { return Tr::name; });
}

const char* shape_label(const WidgetShape& shape) {
  return visit_shape(shape, []<class Tr>(Tr, const auto&) { return Tr::label; });
}

bool is_1d(const WidgetShape& shape) {
  return visit_shape(shape, []<class Tr>(Tr, const auto&) { return Tr::dimensions == 1; });
}

double shape_value(const WidgetShape& shape, double s, double g) {
  return visit_shape(shape, [&]<class Tr>(Tr, const auto& x) { return Tr::value(x, s, g); });
}

DomainRect support(const WidgetShape& shape) {
  DomainRect r = visit_shape(shape, []<class Tr>(Tr, const auto& x) { return Tr::support(x); });
  r.s_lo = clamp01(r.s_lo), r.s_hi = clamp01(r.s_hi), r.g_lo = clamp01(r.g_lo), r.g_hi = clamp01(r.g_hi);
  return r;
}

std::string widget_problem(const Widget& widget) {
  std::string problem;
  const std::string kind = shape_name(widget.shape);
  auto check = [&](const char* name, double v, double lo, double hi) {
    if (!problem.empty()) return;
    if (!std::isfinite(v))
      problem = kind + " widget parameter '" + name + "' is not a finite number";
    else if (v < lo || v > hi)
      problem = kind + " widget parameter '" + name + "' = " + std::to_string(v) + " is outside [" + std::to_string(lo) +
                ", " + std::to_string(hi) + "]";
  };
  for_each_number(widget.shape, [&](const char* name, double v, const FieldRange& r) { check(name, v, r.lo, r.hi); });
  for_each_style_parameter(widget.style, [&](const char* name, double v) { check(name, v, 0.0, 1.0); });
  if (!problem.empty()) return problem;
  const std::string shape_problem = visit_shape(widget.shape, []<class Tr>(Tr, const auto& x) { return Tr::problem(x); });
  return shape_problem.empty() ? shape_problem : kind + " widget: " + shape_problem;
}

Widget sanitized(const Widget& widget) {
  for_each_number(widget.shape, [&](const char* name, double v, const FieldRange&) {
    if (!std::isfinite(v))
      throw std::invalid_argument(std::string(shape_name(widget.shape)) + " widget parameter '" + name +
                                  "' is not a finite number");
  });
  for_each_style_parameter(widget.style, [&](const char* name, double v) {
    if (!std::isfinite(v))
      throw std::invalid_argument(std::string("widget style parameter '") + name + "' is not a finite number");
  });
  Widget w = widget;
  for_each_number(w.shape, [](const char*, double& v, const FieldRange& r) { v = std::clamp(v, r.lo, r.hi); });
  visit_shape(w.shape, []<class Tr>(Tr, auto& x) { Tr::finish_sanitize(x); });
  for (int c = 0; c < 3; ++c) w.style.color[c] = clamp01(w.style.color[c]), w.style.indirect[c] = clamp01(w.style.indirect[c]);
  w.style.opacity = clamp01(w.style.opacity);
  w.style.shading = clamp01(w.style.shading);
  return w;
}

}  // namespace tfwb
