#pragma once
// Editing actions as plain data, applied to a TfDocument by one function. The GUI turns input
// into these; tests, scripts and undo drive the very same code.
#include <cstddef>
#include <limits>
#include <optional>
#include <variant>
#include <vector>

#include "widgets/handles.h"
#include "widgets/tf_document.h"

namespace tfwb {

inline constexpr std::size_t kTop = std::numeric_limits<std::size_t>::max();  // "append" / "on top"

// ---- widgets ----
struct AddWidget {  // id 0: the document's next_widget_id(); z_index kTop: on top
  Widget widget;
  std::size_t z_index = kTop;
  bool operator==(const AddWidget&) const = default;
};
struct RemoveWidget {
  WidgetId id = 0;
  bool operator==(const RemoveWidget&) const = default;
};
struct SetWidget {  // replaces shape and style of the widget with widget.id (the kind may change)
  Widget widget;
  bool operator==(const SetWidget&) const = default;
};
struct Drag {  // drags a handle (handles.h: dragged()); becomes a SetWidget when applied
  WidgetId id = 0;
  HandleKind handle = HandleKind::Body;
  Vec2 from, to;
  bool operator==(const Drag&) const = default;
};
// Moves the widget to position z_index (clamped) in back-to-front order. Widgets combine order
// independently (rasterize.h), so z-order changes no table entry: it only decides picking.
struct SetZOrder {
  WidgetId id = 0;
  std::size_t z_index = kTop;
  bool operator==(const SetZOrder&) const = default;
};
struct Select {  // replaces the selection
  std::vector<WidgetId> ids;
  bool operator==(const Select&) const = default;
};

// ---- 1D control points ----
struct AddControlPoint {  // index kTop: the sorted position after points at the same s
  Channel channel = Channel::Opacity;
  ControlPoint point;
  std::size_t index = kTop;
  bool operator==(const AddControlPoint&) const = default;
};
struct MoveControlPoint {  // new position and value; s is clamped between the neighbours
  Channel channel = Channel::Opacity;
  std::size_t index = 0;
  ControlPoint point;
  bool operator==(const MoveControlPoint&) const = default;
};
struct RemoveControlPoint {
  Channel channel = Channel::Opacity;
  std::size_t index = 0;
  bool operator==(const RemoveControlPoint&) const = default;
};
struct SetChannel {  // replaces a channel's points (sorted by s, stable, when applied)
  Channel channel = Channel::Opacity;
  std::vector<ControlPoint> points;
  bool operator==(const SetChannel&) const = default;
};

// ---- paint ----
struct PaintStroke {  // allocates the layer at the 2D table resolution on first use
  Brush brush;
  std::vector<Vec2> points;  // x = s, y = g
  bool operator==(const PaintStroke&) const = default;
};
struct SetPaintRegion {  // writes cells back (what undo and redo of a stroke use)
  PaintRegion region;
  bool operator==(const SetPaintRegion&) const = default;
};
struct SetPaintLayer {  // replaces the whole layer (an empty one clears it)
  PaintLayer layer;
  bool operator==(const SetPaintLayer&) const = default;
};

// ---- document settings ----
struct SetWindow {
  std::optional<ValueWindow> window;
  bool operator==(const SetWindow& o) const {
    return window.has_value() == o.window.has_value() &&
           (!window || (window->lo == o.window->lo && window->hi == o.window->hi));
  }
};
struct SetResolution {
  TableResolution resolution;
  bool operator==(const SetResolution&) const = default;
};
struct SetYAxis {  // what the 2D TF's second axis is (a volume opened on another grid: g again)
  TfYAxis axis;
  bool operator==(const SetYAxis&) const = default;
};
struct SetFauxShading {
  bool enabled = false;
  bool operator==(const SetFauxShading&) const = default;
};
struct SetRenderSettings {
  RenderSettings settings;
  bool operator==(const SetRenderSettings&) const = default;
};
struct ReplaceDocument {  // loads a whole document (a preset); selection is cleared
  TfDocument document;
  bool operator==(const ReplaceDocument&) const = default;
};

using EditAction =
    std::variant<AddWidget, RemoveWidget, SetWidget, Drag, SetZOrder, Select, AddControlPoint, MoveControlPoint,
                 RemoveControlPoint, SetChannel, PaintStroke, SetPaintRegion, SetPaintLayer, SetWindow, SetResolution,
                 SetFauxShading, SetRenderSettings, ReplaceDocument, SetYAxis>;

// What applying an action did: `applied` is the action as resolved against the document (ids
// assigned, values clamped, a Drag turned into the SetWidget it caused, a stroke into the cells
// it wrote), so re-applying it to the same prior state gives bit-identical results; `inverse`
// undoes it when applied in order.
struct AppliedEdit {
  EditAction applied;
  std::vector<EditAction> inverse;
};

// Applies one action. Parameters out of range are clamped (see sanitized()); an action that
// cannot apply (unknown widget id, index out of range, non-finite number, invalid window)
// throws std::invalid_argument and leaves the document unchanged. Every action but Select
// bumps doc.revision.
AppliedEdit apply(TfDocument& doc, const EditAction& action);

// Convenience builders for the GUI.
SetZOrder raise(const TfDocument& doc, WidgetId id);  // one step towards the top
SetZOrder lower(const TfDocument& doc, WidgetId id);  // one step towards the back

}  // namespace tfwb
