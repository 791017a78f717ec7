#include "widgets/edit_action.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "widgets/widget_math.h"

namespace tfwb {
namespace {


[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument(what); }

std::size_t index_of(const TfDocument& doc, WidgetId id, const char* action) {
  const auto z = doc.z_index(id);
  if (!z) fail(std::string(action) + ": no widget with id " + std::to_string(id));
  return *z;
}

void check_point_index(const std::vector<ControlPoint>& pts, std::size_t index, Channel c, const char* action) {
  if (index >= pts.size())
    fail(std::string(action) + ": " + channel_name(c) + " has no control point " + std::to_string(index));
}

void check_window(const std::optional<ValueWindow>& w) {
  if (w && !(std::isfinite(w->lo) && std::isfinite(w->hi) && w->hi > w->lo))
    fail("SetWindow: the value window must be finite with hi > lo");
}

void check_resolution(const TableResolution& r) {
  for (std::size_t n : {r.entries_1d, r.value_bins, r.gradient_bins})
    if (n < kMinTableSize || n > kMaxTableSize)
      fail("SetResolution: table size " + std::to_string(n) + " is outside [2, 4096]");
}

void check_paint_layer(const PaintLayer& l) {
  if (l.cells.size() != l.width * l.height || (!l.cells.empty() && (l.width < 2 || l.height < 2)))
    fail("SetPaintLayer: the layer's size does not match its cells");
}

std::vector<WidgetId> without_duplicates(const std::vector<WidgetId>& ids) {
  std::vector<WidgetId> out;
  for (WidgetId id : ids)
    if (std::find(out.begin(), out.end(), id) == out.end()) out.push_back(id);
  return out;
}

// Each action: validate everything first, then change the document; returns the resolved action
// and its inverse.
struct Applier {
  TfDocument& doc;

  AppliedEdit operator()(const AddWidget& a) {
    Widget w = sanitized(a.widget);
    if (w.id == 0) w.id = doc.next_widget_id();
    if (doc.find(w.id)) fail("AddWidget: id " + std::to_string(w.id) + " is already in use");
    const std::size_t z = std::min(a.z_index, doc.widgets.size());
    doc.widgets.insert(doc.widgets.begin() + static_cast<std::ptrdiff_t>(z), w);
    return {AddWidget{w, z}, {RemoveWidget{w.id}}};
  }

  AppliedEdit operator()(const RemoveWidget& a) {
    const std::size_t z = index_of(doc, a.id, "RemoveWidget");
    const Widget old = doc.widgets[z];
    const std::vector<WidgetId> old_selection = doc.selection;
    doc.widgets.erase(doc.widgets.begin() + static_cast<std::ptrdiff_t>(z));
    std::erase(doc.selection, a.id);
    AppliedEdit e{a, {AddWidget{old, z}}};
    if (doc.selection != old_selection) e.inverse.push_back(Select{old_selection});
    return e;
  }

  AppliedEdit operator()(const SetWidget& a) {
    const std::size_t z = index_of(doc, a.widget.id, "SetWidget");
    const Widget w = sanitized(a.widget);
    const Widget old = doc.widgets[z];
    doc.widgets[z] = w;
    return {SetWidget{w}, {SetWidget{old}}};
  }

  AppliedEdit operator()(const Drag& a) {
    const std::size_t z = index_of(doc, a.id, "Drag");
    if (!std::isfinite(a.from.x) || !std::isfinite(a.from.y) || !std::isfinite(a.to.x) || !std::isfinite(a.to.y))
      fail("Drag: pointer positions must be finite");
    const Widget old = doc.widgets[z];
    const Widget w = dragged(old, a.handle, a.from, a.to);
    doc.widgets[z] = w;
    return {SetWidget{w}, {SetWidget{old}}};
  }

  AppliedEdit operator()(const SetZOrder& a) {
    const std::size_t from = index_of(doc, a.id, "SetZOrder");
    const std::size_t to = std::min(a.z_index, doc.widgets.size() - 1);
    const Widget w = doc.widgets[from];
    doc.widgets.erase(doc.widgets.begin() + static_cast<std::ptrdiff_t>(from));
    doc.widgets.insert(doc.widgets.begin() + static_cast<std::ptrdiff_t>(to), w);
    return {SetZOrder{a.id, to}, {SetZOrder{a.id, from}}};
  }

  AppliedEdit operator()(const Select& a) {
    const std::vector<WidgetId> ids = without_duplicates(a.ids);
    for (WidgetId id : ids) index_of(doc, id, "Select");
    const std::vector<WidgetId> old = doc.selection;
    doc.selection = ids;
    return {Select{ids}, {Select{old}}};
  }

  AppliedEdit operator()(const AddControlPoint& a) {
    auto& pts = doc.channels.points(a.channel);
    const ControlPoint p = sanitized(a.point, a.channel);
    std::size_t i = a.index;
    if (i == kTop) {
      i = sorted_insert_index(pts, p.s);
    } else if (i > pts.size() || (i > 0 && pts[i - 1].s > p.s) || (i < pts.size() && pts[i].s < p.s)) {
      fail("AddControlPoint: index " + std::to_string(i) + " would leave " + channel_name(a.channel) + " unsorted");
    }
    pts.insert(pts.begin() + static_cast<std::ptrdiff_t>(i), p);
    return {AddControlPoint{a.channel, p, i}, {RemoveControlPoint{a.channel, i}}};
  }

  AppliedEdit operator()(const MoveControlPoint& a) {
    auto& pts = doc.channels.points(a.channel);
    check_point_index(pts, a.index, a.channel, "MoveControlPoint");
    ControlPoint p = sanitized(a.point, a.channel);
    // Points keep their order: a point cannot be dragged past its neighbours.
    const double lo = a.index > 0 ? pts[a.index - 1].s : 0.0;
    const double hi = a.index + 1 < pts.size() ? pts[a.index + 1].s : 1.0;
    p.s = std::clamp(p.s, lo, hi);
    const ControlPoint old = pts[a.index];
    pts[a.index] = p;
    return {MoveControlPoint{a.channel, a.index, p}, {MoveControlPoint{a.channel, a.index, old}}};
  }

  AppliedEdit operator()(const RemoveControlPoint& a) {
    auto& pts = doc.channels.points(a.channel);
    check_point_index(pts, a.index, a.channel, "RemoveControlPoint");
    const ControlPoint old = pts[a.index];
    pts.erase(pts.begin() + static_cast<std::ptrdiff_t>(a.index));
    return {a, {AddControlPoint{a.channel, old, a.index}}};
  }

  AppliedEdit operator()(const SetChannel& a) {
    std::vector<ControlPoint> pts;
    pts.reserve(a.points.size());
    for (const ControlPoint& p : a.points) pts.push_back(sanitized(p, a.channel));
    std::stable_sort(pts.begin(), pts.end(), [](const ControlPoint& x, const ControlPoint& y) { return x.s < y.s; });
    auto& target = doc.channels.points(a.channel);
    std::vector<ControlPoint> old = std::move(target);
    target = pts;
    return {SetChannel{a.channel, std::move(pts)}, {SetChannel{a.channel, std::move(old)}}};
  }

  AppliedEdit operator()(const PaintStroke& a) {
    if (a.points.empty()) fail("PaintStroke: a stroke needs at least one point");
    for (const Vec2& p : a.points)
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) fail("PaintStroke: stroke points must be finite");
    const Brush brush = sanitized(a.brush);
    if (doc.paint.empty()) {
      PaintLayer old = doc.paint;
      PaintLayer layer;
      layer.width = doc.resolution.value_bins;
      layer.height = doc.resolution.gradient_bins;
      layer.cells.assign(layer.width * layer.height, PaintCell{});
      paint_stroke(layer, brush, a.points);
      doc.paint = layer;
      return {SetPaintLayer{std::move(layer)}, {SetPaintLayer{std::move(old)}}};
    }
    const PaintRegion bounds = stroke_bounds(doc.paint, brush, a.points);
    PaintRegion before = copy_region(doc.paint, bounds);
    paint_stroke(doc.paint, brush, a.points);
    return {SetPaintRegion{copy_region(doc.paint, bounds)}, {SetPaintRegion{std::move(before)}}};
  }

  AppliedEdit operator()(const SetPaintRegion& a) {
    const PaintRegion& r = a.region;
    if (r.x0 + r.width > doc.paint.width || r.y0 + r.height > doc.paint.height || r.cells.size() != r.width * r.height)
      fail("SetPaintRegion: the region does not fit the paint layer");
    PaintRegion before = copy_region(doc.paint, r);
    write_region(doc.paint, r);
    return {a, {SetPaintRegion{std::move(before)}}};
  }

  AppliedEdit operator()(const SetPaintLayer& a) {
    check_paint_layer(a.layer);
    PaintLayer old = std::move(doc.paint);
    doc.paint = a.layer;
    return {a, {SetPaintLayer{std::move(old)}}};
  }

  AppliedEdit operator()(const SetWindow& a) {
    check_window(a.window);
    const auto old = doc.window;
    doc.window = a.window;
    return {a, {SetWindow{old}}};
  }

  AppliedEdit operator()(const SetResolution& a) {
    check_resolution(a.resolution);
    const TableResolution old = doc.resolution;
    doc.resolution = a.resolution;
    return {a, {SetResolution{old}}};
  }

  AppliedEdit operator()(const SetYAxis& a) {
    TfYAxis old = doc.y_axis;
    doc.y_axis = a.axis;
    return {a, {SetYAxis{std::move(old)}}};
  }

  AppliedEdit operator()(const SetFauxShading& a) {
    const bool old = doc.faux_shading;
    doc.faux_shading = a.enabled;
    return {a, {SetFauxShading{old}}};
  }

  AppliedEdit operator()(const SetRenderSettings& a) {
    const RenderSettings s = sanitized(a.settings);
    const RenderSettings old = doc.render;
    doc.render = s;
    return {SetRenderSettings{s}, {SetRenderSettings{old}}};
  }

  AppliedEdit operator()(const ReplaceDocument& a) {
    if (const std::string p = document_problem(a.document); !p.empty()) fail("ReplaceDocument: " + p);
    TfDocument old = std::move(doc);
    const std::uint64_t revision = old.revision;
    doc = a.document;
    doc.revision = revision;
    old.revision = 0;
    return {a, {ReplaceDocument{std::move(old)}}};
  }
};

}  // namespace

AppliedEdit apply(TfDocument& doc, const EditAction& action) {
  AppliedEdit e = std::visit(Applier{doc}, action);
  if (!std::holds_alternative<Select>(action)) ++doc.revision;
  return e;
}

SetZOrder raise(const TfDocument& doc, WidgetId id) {
  const std::size_t z = index_of(doc, id, "raise");
  return {id, std::min(z + 1, doc.widgets.size() - 1)};
}

SetZOrder lower(const TfDocument& doc, WidgetId id) {
  const std::size_t z = index_of(doc, id, "lower");
  return {id, z > 0 ? z - 1 : 0};
}

}  // namespace tfwb
