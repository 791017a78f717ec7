#pragma once
// Direct manipulation (seed 17.3: "classified regions are modified by manipulating control
// points"): the handles of each widget, where they are, what dragging them does, and picking
// by position. All in TF-domain coordinates, independent of any GUI toolkit.
//
// Two editor domains: 1D widgets live in the 1D editor (x = s, y = opacity, the curve view of
// Fig. 15.3), 2D widgets in the 2D editor (x = s, y = g). Handle positions may lie slightly
// outside [0, 1]^2 (the opacity handle of a widget near an edge); parameters never do.
#include <optional>
#include <vector>

#include "widgets/tf_document.h"

namespace tfwb {

enum class EditorDomain { value_opacity, value_gradient };
EditorDomain domain_of(const WidgetShape& shape);

enum class HandleKind {
  body,       // anywhere on the widget: drag moves it
  center,     // Gaussian centre (1D: also its peak opacity)
  width,      // 1D Gaussian: radius, at (center + radius, opacity / e)
  radius_s,   // 2D Gaussian semi-axes, at centre + radius along the rotated axes
  radius_g,
  rotation,   // 2D Gaussian: on the 1/e ellipse at 45 degrees between the axes
  opacity,    // peak opacity: 1D box top centre; 2D widgets a vertical slider beside the centre
  apex,       // triangle apex (apex_s, 0)
  top_left,   // triangle top corners: top width and g_hi
  top_right,
  cutoff,     // triangle cut-off line centre (apex_s, g_lo)
  edge_s_lo,  // box / ramp edge midpoints (1D box: its edges at half height)
  edge_s_hi,
  edge_g_lo,
  edge_g_hi,
  corner_lo_lo,  // box / ramp corners (s_lo, g_lo), (s_hi, g_lo), (s_lo, g_hi), (s_hi, g_hi)
  corner_hi_lo,
  corner_lo_hi,
  corner_hi_hi,
  ramp_start,  // 1D ramp: (start, 0) and (end, opacity)
  ramp_end,
};
const char* handle_name(HandleKind kind);

// The 2D opacity slider: at centre + (kOpacityHandleOffset, (opacity - 1/2) * kOpacityHandleSpan).
inline constexpr double kOpacityHandleOffset = 0.04;
inline constexpr double kOpacityHandleSpan = 0.2;

struct Handle {
  HandleKind kind;
  Vec2 position;
};

// Every handle of the widget except `body`, in picking priority order.
std::vector<Handle> handles(const Widget& widget);
// Where a handle is (for `body`: the widget's centre). Throws std::invalid_argument for a handle
// the widget's kind does not have.
Vec2 handle_position(const Widget& widget, HandleKind kind);
// Whether the point lies on the widget's body (2D Gaussian: inside its 1/e ellipse; triangle,
// box, ramp: inside the region; 1D widgets: under their curve).
bool body_contains(const Widget& widget, Vec2 p);

// The widget after dragging a handle from `from` to `to`: the handle follows the pointer
// (keeping the grab offset), and the parameters it stands for follow the handle, clamped so
// that the shape stays valid (edges cannot cross, radii stay >= kMinWidgetExtent).
Widget dragged(const Widget& widget, HandleKind kind, Vec2 from, Vec2 to);

// Picking with a pick radius per axis (TF units: GUIs convert their pixel radius per axis):
// a point within the ellipse of `radius` around a handle hits it. Handles win over bodies; among
// widgets of the domain, the topmost (last in doc.widgets) wins; within a widget the nearest handle.
struct Hit {
  WidgetId widget = 0;
  HandleKind handle = HandleKind::body;
  bool operator==(const Hit&) const = default;
};
std::optional<Hit> hit_test(const TfDocument& doc, EditorDomain domain, Vec2 p, Vec2 radius);

// The nearest control point of a channel within `radius` of p, in the 1D editor: scalar channels
// at (s, value), colour channels on a strip (only s counts).
std::optional<std::size_t> hit_control_point(const TfChannels1D& channels, Channel channel, Vec2 p, Vec2 radius);

}  // namespace tfwb
