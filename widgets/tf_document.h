#pragma once
// The transfer-function document a person edits: everything a TF is made of, as plain data.
//
// THE DOCUMENT (what a preset saves and loads) is exactly these fields:
//   window       optional value window in data units (absent: the volume's min..max)
//   channels     the 1D TF: control points of colour, opacity, indirect, shading
//   widgets      1D and 2D classification widgets, back to front (z-order)
//   paint        the paint layer over (s, g) (may be empty)
//   resolution   table sizes the TF is rasterized at
//   faux_shading colour ramps to black with each contributor's opacity (seed Fig. 15.5)
//   render       render settings the TF is designed for
//   y_axis       what the 2D TF's second axis is: the gradient magnitude g (default), or a
//                second volume's value over a range (multivariate TFs, docs/multivariate.md)
// NOT part of the document (editor state, never saved, reset on load):
//   selection    ids of the selected widgets
//   revision     change counter for lazy table rebuilds; excluded from operator==
//
// Edit it through apply() (edit_action.h) so that changes are undoable and bump the revision;
// a loader may fill the fields directly and should then check it with document_problem().
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "classify/volume.h"
#include "widgets/control_points.h"
#include "widgets/paint_layer.h"
#include "widgets/render_settings.h"
#include "widgets/widget.h"

namespace tfwb {

inline constexpr std::size_t kMinTableSize = 2;
inline constexpr std::size_t kMaxTableSize = 4096;

struct TableResolution {
  std::size_t entries_1d = 256;     // TfTable1D size
  std::size_t value_bins = 256;     // TfTable2D along s
  std::size_t gradient_bins = 128;  // TfTable2D along g
  bool operator==(const TableResolution&) const = default;
};

// The 2D TF's second axis: g (an empty `volume`), or the values of the volume whose file name is
// `volume` over `range` (its data units, lo < hi) mapped onto [0, 1] as g's [0, g_max] is.
struct TfYAxis {
  std::string volume;
  ValueWindow range{};
  bool is_gradient() const { return volume.empty(); }
  bool operator==(const TfYAxis& o) const {
    return volume == o.volume && (is_gradient() || (range.lo == o.range.lo && range.hi == o.range.hi));
  }
};

struct TfDocument {
  // ---- the document ----
  std::optional<ValueWindow> window;
  TfChannels1D channels;
  std::vector<Widget> widgets;  // back to front; ids unique and non-zero
  PaintLayer paint;
  TableResolution resolution;
  bool faux_shading = false;
  RenderSettings render;
  TfYAxis y_axis;
  // ---- editor state ----
  std::vector<WidgetId> selection;
  std::uint64_t revision = 0;

  // Widget by id (nullptr if none) and its position in `widgets`.
  const Widget* find(WidgetId id) const;
  Widget* find(WidgetId id);
  std::optional<std::size_t> z_index(WidgetId id) const;
  // The id AddWidget gives the next new widget: one more than the largest in use (no hidden
  // counter, so undoing an addition restores the document exactly).
  WidgetId next_widget_id() const;
  bool is_selected(WidgetId id) const;

  // Everything but `revision`.
  bool operator==(const TfDocument& other) const;
};

// "" when the document is consistent (every widget and channel valid, ids unique and non-zero,
// selection refers to existing widgets, resolutions in [2, 4096], window finite with hi > lo,
// paint layer size matching its cells), else a sentence saying what is wrong.
std::string document_problem(const TfDocument& doc);

// The start-up TF of seed Fig. 17.7: colour from a perceptual map over s (the colour channel),
// opacity rising with g (a gradient ramp whose colour comes from that map). Rasterized, it equals
// make_default_tf_2d() of classify/tf/tf_builders.h (within float rounding).
TfDocument default_document();

}  // namespace tfwb
