#include "widgets/handles.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>


namespace tfwb {
namespace {

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

[[noreturn]] void no_such_handle(const Widget& w, HandleKind k) {
  throw std::invalid_argument(std::string(shape_name(w.shape)) + " widget has no '" + handle_name(k) + "' handle");
}

// The point a widget's body handle is at; a 2D widget's opacity slider hangs off it.
Vec2 body_point(const Widget& w) {
  return visit_shape(w.shape, [&]<class Tr>(Tr, const auto& x) { return Tr::body(x, w.style.opacity); });
}

Vec2 opacity_slider(const Widget& w) {
  const Vec2 c = body_point(w);
  return {c.x + kOpacityHandleOffset, c.y + (w.style.opacity - 0.5) * kOpacityHandleSpan};
}

// A 1D widget's curve opacity * f(s) in the (s, opacity) editor.
ShapeOutline curve_1d(const Widget& w, int segments) {
  ShapeOutline o;
  for (int i = 0; i <= segments * 4; ++i) {
    const double s = static_cast<double>(i) / (segments * 4);
    o.points.push_back({s, w.style.opacity * shape_value(w.shape, s, 0.0)});
  }
  return o;
}

}  // namespace

EditorDomain domain_of(const WidgetShape& shape) {
  return is_1d(shape) ? EditorDomain::ValueOpacity : EditorDomain::ValueGradient;
}

const char* handle_name(HandleKind k) {
  switch (k) {
    case HandleKind::Body: return "body";
    case HandleKind::Center: return "center";
    case HandleKind::Width: return "width";
    case HandleKind::RadiusS: return "radius_s";
    case HandleKind::RadiusG: return "radius_g";
    case HandleKind::Rotation: return "rotation";
    case HandleKind::Opacity: return "opacity";
    case HandleKind::Apex: return "apex";
    case HandleKind::TopLeft: return "top_left";
    case HandleKind::TopRight: return "top_right";
    case HandleKind::Cutoff: return "cutoff";
    case HandleKind::EdgeSLo: return "edge_s_lo";
    case HandleKind::EdgeSHi: return "edge_s_hi";
    case HandleKind::EdgeGLo: return "edge_g_lo";
    case HandleKind::EdgeGHi: return "edge_g_hi";
    case HandleKind::CornerLoLo: return "corner_lo_lo";
    case HandleKind::CornerHiLo: return "corner_hi_lo";
    case HandleKind::CornerLoHi: return "corner_lo_hi";
    case HandleKind::CornerHiHi: return "corner_hi_hi";
    case HandleKind::RampStart: return "ramp_start";
    case HandleKind::RampEnd: return "ramp_end";
  }
  return "?";
}

std::vector<Handle> handles(const Widget& w) {
  return visit_shape(w.shape, [&]<class Tr>(Tr, const auto& x) {
    std::vector<Handle> h = Tr::handles(x, w.style.opacity);
    if constexpr (Tr::dimensions == 2) h.push_back({HandleKind::Opacity, opacity_slider(w)});
    return h;
  });
}

Vec2 handle_position(const Widget& w, HandleKind kind) {
  if (kind == HandleKind::Body) return body_point(w);
  for (const Handle& h : handles(w))
    if (h.kind == kind) return h.position;
  no_such_handle(w, kind);
}

bool body_contains(const Widget& w, Vec2 p) {
  return visit_shape(w.shape, [&]<class Tr>(Tr, const auto& x) {
    if constexpr (Tr::dimensions == 2) {
      return Tr::contains(x, p);
    } else {  // under the curve
      const double f = Tr::value(x, p.x, 0.0);
      return f > 0.0 && p.y >= 0.0 && p.y <= w.style.opacity * f;
    }
  });
}

Widget dragged(const Widget& widget, HandleKind kind, Vec2 from, Vec2 to) {
  const Vec2 d{to.x - from.x, to.y - from.y};
  const Vec2 old = handle_position(widget, kind);  // also rejects a handle the kind lacks
  const Vec2 p{old.x + d.x, old.y + d.y};
  Widget w = widget;
  double& op = w.style.opacity;
  const bool ok = visit_shape(w.shape, [&]<class Tr>(Tr, auto& x) {
    if constexpr (Tr::dimensions == 2) {
      if (kind == HandleKind::Opacity) {  // the slider beside the body
        op = clamp01((p.y - Tr::body(x, op).y) / kOpacityHandleSpan + 0.5);
        return true;
      }
    }
    return Tr::drag(x, kind, d, p, op);
  });
  if (!ok) no_such_handle(widget, kind);
  return sanitized(w);
}

std::vector<ShapeOutline> widget_outline(const Widget& widget, int segments) {
  return visit_shape(widget.shape, [&]<class Tr>(Tr, const auto& x) {
    if constexpr (Tr::dimensions == 2) return Tr::outline(x, segments);
    else return std::vector<ShapeOutline>{curve_1d(widget, segments)};
  });
}

std::optional<Hit> hit_test(const TfDocument& doc, EditorDomain domain, Vec2 p, Vec2 radius) {
  if (!(radius.x > 0.0 && radius.y > 0.0)) throw std::invalid_argument("pick radius must be positive");
  // Handles first, topmost widget first.
  for (auto it = doc.widgets.rbegin(); it != doc.widgets.rend(); ++it) {
    if (domain_of(it->shape) != domain) continue;
    std::optional<Hit> best;
    double best_d = std::numeric_limits<double>::infinity();
    for (const Handle& h : handles(*it)) {
      const double dx = (p.x - h.position.x) / radius.x, dy = (p.y - h.position.y) / radius.y;
      const double dist = dx * dx + dy * dy;
      if (dist <= 1.0 && dist < best_d) best = Hit{it->id, h.kind}, best_d = dist;
    }
    if (best) return best;
  }
  for (auto it = doc.widgets.rbegin(); it != doc.widgets.rend(); ++it)
    if (domain_of(it->shape) == domain && body_contains(*it, p)) return Hit{it->id, HandleKind::Body};
  return std::nullopt;
}

std::optional<std::size_t> hit_control_point(const TfChannels1D& channels, Channel channel, Vec2 p, Vec2 radius) {
  if (!(radius.x > 0.0 && radius.y > 0.0)) throw std::invalid_argument("pick radius must be positive");
  const auto& pts = channels.points(channel);
  std::optional<std::size_t> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double dx = (p.x - pts[i].s) / radius.x;
    const double dy = is_scalar(channel) ? (p.y - pts[i].value[0]) / radius.y : 0.0;
    const double dist = dx * dx + dy * dy;
    if (dist <= 1.0 && dist < best_d) best = i, best_d = dist;
  }
  return best;
}

}  // namespace tfwb
