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

enum class EditorDomain { ValueOpacity, ValueGradient };
EditorDomain domain_of(const WidgetShape& shape);

// HandleKind and Handle: widgets/shapes/shape_types.h (each shape says which handles it has).
const char* handle_name(HandleKind kind);

// The 2D opacity slider: at centre + (kOpacityHandleOffset, (opacity - 1/2) * kOpacityHandleSpan).
inline constexpr double kOpacityHandleOffset = 0.04;
inline constexpr double kOpacityHandleSpan = 0.2;

// Every handle of the widget except `body`, in picking priority order.
std::vector<Handle> handles(const Widget& widget);
// Where a handle is (for `body`: the widget's centre). Throws std::invalid_argument for a handle
// the widget's kind does not have.
Vec2 handle_position(const Widget& widget, HandleKind kind);
// Whether the point lies on the widget's body (2D shapes: ShapeTraits<T>::contains, e.g. the
// 2D Gaussian's 1/e ellipse; 1D widgets: under their curve).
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
  HandleKind handle = HandleKind::Body;
  bool operator==(const Hit&) const = default;
};
std::optional<Hit> hit_test(const TfDocument& doc, EditorDomain domain, Vec2 p, Vec2 radius);

// The nearest control point of a channel within `radius` of p, in the 1D editor: scalar channels
// at (s, value), colour channels on a strip (only s counts).
std::optional<std::size_t> hit_control_point(const TfChannels1D& channels, Channel channel, Vec2 p, Vec2 radius);

// What the editors draw of a widget, as polylines in its editor's domain coordinates: a 2D
// shape's own outline (ShapeTraits<T>::outline), a 1D widget's curve opacity * f(s).
std::vector<ShapeOutline> widget_outline(const Widget& widget, int segments = 64);

}  // namespace tfwb
