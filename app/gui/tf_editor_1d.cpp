// The 1D TF editor (seed Fig. 15.3, 17.4a): the 1D histogram (linear counts dark over log counts
// light), the opacity the 1D table holds, the control points of one channel (click to add, drag
// to move, right click or Delete to remove) and the 1D widgets with their handles. The colour and
// transport colour (1 - indirect) channels show as strips below; a right click on them offers the
// colour-map library for the colour channel. With "spectrum" ticked, the
// contour spectrum's three curves (isosurface area, enclosed volume, mean gradient magnitude per
// bin, each over its own maximum) lie on the histogram, under the TF's curves. Value ticks in
// data units along the bottom, count decades (log) along the right; the wheel zooms s about the
// pointer, a middle or right drag pans it (domain_canvas.h).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "app/gui/domain_canvas.h"
#include "app/gui/editor_axes.h"
#include "app/gui/fit_text.h"
#include "app/gui/fit_text.h"
#include "app/gui/panels.h"
#include "app/gui/workbench_actions.h"
#include "classify/analysis/contour_spectrum.h"
#include "classify/analysis/histogram_image.h"
#include "render/gl/gl_context.h"

namespace tfwb::app::gui {
namespace {

constexpr float kStripPx = 12.f;

ImU32 colour_u32(const Rgb& c, float alpha = 1.f) {
  return ImGui::GetColorU32(ImVec4(float(c[0]), float(c[1]), float(c[2]), alpha));
}

void update_histogram_texture(Workbench& wb) {
  EditorTextures& t = wb.textures;
  if (t.histogram_1d) return;
  t.histogram_1d = std::make_unique<ImageTexture>(*wb.window);
  t.window_1d = wb.value_window();
  const Histogram1D& h = wb.analysis->histogram_1d({.bins = kDefaultHistogramBins, .window = t.window_1d});
  t.histogram_1d_max_count = h.max_count();
  const cv::Mat image = histogram_1d_image(h, Histogram1DView::LinearAndLog);
  t.histogram_1d->upload(image.cols, image.rows, grey_to_rgba(image.ptr<unsigned char>(), image.cols, image.rows));
  t.spectrum_1d.reset();  // the spectrum follows the histogram's window
}

// The spectrum's curves over the 1D histogram's bins and window, made once per window (the
// analysis computes the spectrum once, from the magnitudes it holds or computing them).
void update_spectrum_curves(Workbench& wb) {
  EditorTextures& t = wb.textures;
  if (!wb.show_contour_spectrum || t.spectrum_1d) return;
  const ContourSpectrum& s = wb.analysis->contour_spectrum({.bins = kDefaultHistogramBins, .window = t.window_1d});
  t.spectrum_1d = SpectrumCurves{normalized_curve(s.area_mm2), normalized_curve(s.enclosed_volume_mm3),
                                 normalized_curve(s.mean_gradient)};
}

struct SpectrumCurveStyle {
  const char* label;
  ImU32 colour;
  std::vector<float> SpectrumCurves::*values;
};
const SpectrumCurveStyle kSpectrumCurves[] = {
    {"isosurface area", IM_COL32(215, 30, 30, 255), &SpectrumCurves::area},
    {"volume f >= v", IM_COL32(0, 150, 160, 255), &SpectrumCurves::enclosed_volume},
    {"mean |grad f|", IM_COL32(150, 95, 20, 255), &SpectrumCurves::mean_gradient},
};

// The three curves at the bins' centres (broken where a value is NaN).
void draw_spectrum(ImDrawList* draw, const DomainCanvas& canvas, const SpectrumCurves& curves) {
  for (const SpectrumCurveStyle& style : kSpectrumCurves) {
    const std::vector<float>& values = curves.*style.values;
    const double n = static_cast<double>(values.size());
    std::vector<Vec2> run;
    for (std::size_t i = 0; i <= values.size(); ++i) {
      if (i < values.size() && !std::isnan(values[i])) {
        run.push_back({(static_cast<double>(i) + 0.5) / n, values[i]});
        continue;
      }
      if (run.size() > 1) draw_domain_polyline(draw, canvas, run, style.colour, 1.5f, false);
      run.clear();
    }
  }
}

constexpr const char* kSpectrumNote = "(each over its maximum)";

// The spectrum's legend: a line and a label per curve, and (with `note`) what they are over.
float spectrum_legend_width(bool note) {
  float width = note ? ImGui::CalcTextSize(kSpectrumNote).x : -10.f;
  for (const SpectrumCurveStyle& style : kSpectrumCurves) width += 22.f + ImGui::CalcTextSize(style.label).x + 10.f;
  return width;
}

void draw_spectrum_legend(ImDrawList* draw, float x, float y, bool note) {
  draw->AddRectFilled(ImVec2(x - 4.f, y - 1.f), ImVec2(x + spectrum_legend_width(note) + 4.f, y + 15.f), IM_COL32(255, 255, 255, 200));
  for (const SpectrumCurveStyle& style : kSpectrumCurves) {
    draw->AddLine(ImVec2(x, y + 7.f), ImVec2(x + 18.f, y + 7.f), style.colour, 2.f);
    draw->AddText(ImVec2(x + 22.f, y), style.colour, style.label);
    x += 22.f + ImGui::CalcTextSize(style.label).x + 10.f;
  }
  if (note) draw->AddText(ImVec2(x, y), IM_COL32(90, 90, 90, 255), kSpectrumNote);
}

// The labels along the canvas's top: the opacity's on the left, then the spectrum's legend (without
// its note where the canvas is narrow) and the probe's, each at the right of the first row that has
// room for it.
void draw_top_labels(Workbench& wb, ImDrawList* draw, const DomainCanvas& canvas) {
  const PixelRect& r = canvas.rect;
  const float row_h = ImGui::GetTextLineHeight() + 3.f;
  std::vector<float> row_used{draw_text_fitted(wb, draw, ImVec2(r.x0 + 4.f, r.y0 + 2.f), IM_COL32(60, 60, 60, 255),
                                               "opacity (counts: log, right)", r.x1 - 4.f, r, "1D editor's opacity label")
                                  .x1};
  // The row whose free part, right of what it holds, takes `width`; a new row when none does.
  const auto place = [&](float width) {
    std::size_t row = 0;
    while (row < row_used.size() && r.x1 - 8.f - width < row_used[row] + 8.f) ++row;
    if (row == row_used.size()) row_used.push_back(r.x0);
    row_used[row] = r.x1 - 8.f;
    return ImVec2(std::max(r.x1 - 8.f - width, r.x0 + 4.f), r.y0 + 2.f + static_cast<float>(row) * row_h);
  };
  if (wb.show_contour_spectrum && wb.textures.spectrum_1d) {
    const bool note = spectrum_legend_width(true) <= r.width() - 16.f;
    const float width = spectrum_legend_width(note);
    const ImVec2 at = place(width);
    draw_spectrum_legend(draw, at.x, at.y, note);
    if (at.x + width > r.x1 + 0.5f) record_clipped(wb, "1D editor's spectrum legend does not fit");
  }
  if (wb.probe && !wb.probe->result.samples.empty()) {
    const char* label = "probe: ray depth downward";
    const ImVec2 at = place(ImGui::CalcTextSize(label).x);
    draw_text_fitted(wb, draw, at, IM_COL32(200, 90, 0, 255), label, r.x1 - 4.f, r, "1D editor's probe label");
  }
}

// Where the channel's points are drawn and picked: scalar channels at (s, value), colour channels
// on their strip.
double point_y(Channel channel, const ControlPoint& p) { return is_scalar(channel) ? p.value[0] : 0.0; }

// The channels, the 1D shapes' buttons, the spectrum's box and the selected point's value, each on
// the line before when it fits there, else on the next (the buttons with their label).
void toolbar(Workbench& wb) {
  const std::pair<Channel, const char*> channels[] = {{Channel::Opacity, "opacity"},
                                                      {Channel::Color, "colour"},
                                                      {Channel::Indirect, "transport"},
                                                      {Channel::Shading, "shading"}};
  ImGui::TextUnformatted("points:");
  for (const auto& [channel, label] : channels) {
    same_line_if_fits(check_width(label));
    if (ImGui::RadioButton(label, wb.channel == channel)) {
      wb.channel = channel;
      wb.selected_point.reset();
    }
  }
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  float buttons_w = ImGui::CalcTextSize("1D widget:").x;
  for (const ShapeInfo& shape : registered_shapes())
    if (shape.dimensions == 1) buttons_w += spacing + button_width(shape.label);
  same_line_if_fits(buttons_w, 2.f * spacing);
  ImGui::TextUnformatted("1D widget:");
  for (const ShapeInfo& shape : registered_shapes()) {
    if (shape.dimensions != 1) continue;
    ImGui::SameLine();
    if (ImGui::SmallButton((std::string(shape.label) + "##1d").c_str())) create_widget(wb, shape.name, {0.5, 0.5});
  }
  same_line_if_fits(check_width("spectrum"));
  ImGui::Checkbox("spectrum", &wb.show_contour_spectrum);
  record_item(wb, "contour_spectrum");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The contour spectrum under the histogram: per value, the isosurface's area, the volume\n"
                      "where f >= v and the mean gradient magnitude, each over its own maximum");
  // The selected point's value.
  const auto& points = wb.doc().channels.points(wb.channel);
  if (wb.selected_point && *wb.selected_point < points.size()) {
    ControlPoint p = points[*wb.selected_point];
    same_line_if_fits(is_scalar(wb.channel) ? 80.f : ImGui::GetFrameHeight());
    bool changed = false;
    if (is_scalar(wb.channel)) {
      float v = static_cast<float>(p.value[0]);
      ImGui::SetNextItemWidth(80.f);
      if (ImGui::DragFloat("##pointvalue", &v, 0.005f, 0.f, 1.f, "%.3f")) p.value = {v, v, v}, changed = true;
    } else {
      // The indirect channel is shown (and edited) as its transport colour 1 - indirect.
      const bool transport = wb.channel == Channel::Indirect;
      float c[3];
      for (int i = 0; i < 3; ++i) c[i] = static_cast<float>(transport ? 1.0 - p.value[i] : p.value[i]);
      if (ImGui::ColorEdit3("##pointcolour", c, ImGuiColorEditFlags_NoInputs)) {
        for (int i = 0; i < 3; ++i) p.value[i] = transport ? 1.0 - c[i] : c[i];
        changed = true;
      }
    }
    if (changed) apply_edit(wb, MoveControlPoint{wb.channel, *wb.selected_point, p});
    track_item_gesture(wb);
  }
}

void remove_point(Workbench& wb, std::size_t index) {
  if (apply_edit(wb, RemoveControlPoint{wb.channel, index})) wb.selected_point.reset();
}

void handle_canvas_input(Workbench& wb, const DomainCanvas& canvas) {
  const ImGuiIO& io = ImGui::GetIO();
  EditorDrag& drag = wb.drag_1d;
  const Vec2 p = canvas.to_domain(io.MousePos);
  const Vec2 clamped{std::clamp(p.x, 0.0, 1.0), std::clamp(p.y, 0.0, 1.0)};
  const Vec2 radius = canvas.pick_radius(kPickRadiusPx);
  const auto& points = wb.doc().channels.points(wb.channel);
  if (ImGui::IsItemActivated() && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    drag = EditorDrag{};
    drag.from = p;
    wb.editor.begin_gesture();
    if (const auto hit = hit_test(wb.doc(), EditorDomain::ValueOpacity, p, radius)) {
      drag.kind = EditorDrag::Kind::Widget;
      drag.widget = hit->widget;
      drag.handle = hit->handle;
      drag.original = *wb.doc().find(hit->widget);
      wb.selected_point.reset();
      if (!(wb.doc().selection.size() == 1 && wb.doc().selection.front() == hit->widget)) apply_edit(wb, Select{{hit->widget}});
    } else {
      std::optional<std::size_t> index = hit_control_point(wb.doc().channels, wb.channel, p, radius);
      if (!index) {
        ControlPoint point{clamped.x, {clamped.y, clamped.y, clamped.y}};
        if (!is_scalar(wb.channel)) point.value = evaluate(points, wb.channel, clamped.x);
        if (points.empty()) {  // the first point comes with the end points (first_points)
          const std::vector<ControlPoint> first = first_points(wb.channel, point);
          if (apply_edit(wb, SetChannel{wb.channel, first})) index = point.s > 0.0 && first.size() > 1 ? 1 : 0;
        } else {
          const std::size_t at = sorted_insert_index(points, point.s);
          if (apply_edit(wb, AddControlPoint{wb.channel, point, at})) index = at;
        }
      }
      if (index) {
        drag.kind = EditorDrag::Kind::Point;
        drag.point = *index;
        wb.selected_point = index;
        if (!wb.doc().selection.empty()) apply_edit(wb, Select{});
      }
    }
  }
  if (ImGui::IsItemActive() && drag.kind != EditorDrag::Kind::None) {
    const ImVec2 total = ImGui::GetMouseDragDelta(ImGuiMouseButton_Left, 0.f);
    if (std::abs(total.x) + std::abs(total.y) >= 3.f) drag.moved = true;
    if (drag.moved) wb.view.interacting = true;
    if (drag.moved && (io.MouseDelta.x != 0.f || io.MouseDelta.y != 0.f)) {
      if (drag.kind == EditorDrag::Kind::Widget) {
        apply_edit(wb, SetWidget{dragged(drag.original, drag.handle, drag.from, p)});
      } else if (drag.kind == EditorDrag::Kind::Point && drag.point < points.size()) {
        ControlPoint point = points[drag.point];
        point.s = clamped.x;
        if (is_scalar(wb.channel)) point.value = {clamped.y, clamped.y, clamped.y};
        apply_edit(wb, MoveControlPoint{wb.channel, drag.point, point});
      }
    }
  }
  if (ImGui::IsItemDeactivated() && drag.kind != EditorDrag::Kind::None) {
    wb.editor.end_gesture();
    drag = EditorDrag{};
  }
  if (ImGui::IsItemHovered() && ImGui::IsMouseClicked(ImGuiMouseButton_Right))
    if (const auto index = hit_control_point(wb.doc().channels, wb.channel, p, radius)) remove_point(wb, *index);
}

void draw_canvas(Workbench& wb, const DomainCanvas& canvas, const PixelRect& strips) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const PixelRect& r = canvas.rect;
  draw->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(wb.textures.histogram_1d->name())),
                 ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), canvas.uv_top_left(), canvas.uv_bottom_right());
  draw->AddRect(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), IM_COL32(90, 90, 90, 255));
  // Nothing outside the canvas and its strips.
  draw->PushClipRect(ImVec2(r.x0, r.y0), ImVec2(r.x1, strips.y1), true);
  if (wb.show_contour_spectrum && wb.textures.spectrum_1d) {
    draw->PushClipRect(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), true);
    draw_spectrum(draw, canvas, *wb.textures.spectrum_1d);
    draw->PopClipRect();
  }

  // The 1D table: colour and transport strips, the opacity (and shading) curves.
  const TfTable1D& tf = wb.editor.table_1d(wb.scene->l0_mm());
  const std::size_t n = tf.entries.size();
  const float strip_h = strips.height() / 2.f;
  std::vector<Vec2> alpha, shading;
  for (std::size_t i = 0; i < n; ++i) {
    const double s = static_cast<double>(i) / static_cast<double>(n - 1);
    const TfSample& e = tf.entries[i];
    const float x0 = canvas.to_screen({static_cast<double>(i) / n, 0.0}).x;
    const float x1 = canvas.to_screen({static_cast<double>(i + 1) / n, 0.0}).x;
    if (x1 >= r.x0 && x0 <= r.x1) {
      draw->AddRectFilled(ImVec2(x0, strips.y0), ImVec2(x1 + 0.5f, strips.y0 + strip_h),
                          colour_u32({e.color[0], e.color[1], e.color[2]}));
      draw->AddRectFilled(ImVec2(x0, strips.y0 + strip_h), ImVec2(x1 + 0.5f, strips.y1),
                          colour_u32({1.0 - e.indirect[0], 1.0 - e.indirect[1], 1.0 - e.indirect[2]}));
    }
    alpha.push_back({s, e.alpha});
    shading.push_back({s, e.shading});
  }
  if (wb.channel == Channel::Shading) draw_domain_polyline(draw, canvas, shading, IM_COL32(20, 150, 40, 255), 1.5f, false);
  // Curves, widgets (their outlines and handles) and the probe: nothing outside the canvas.
  draw->PushClipRect(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), true);
  draw_domain_polyline(draw, canvas, alpha, IM_COL32(20, 60, 220, 255), 2.f, false);

  // 1D widgets.
  for (const Widget& w : wb.doc().widgets) {
    if (!is_1d(w.shape)) continue;
    const bool selected = wb.doc().is_selected(w.id);
    for (const ShapeOutline& o : widget_outline(w))
      draw_domain_polyline(draw, canvas, o.points, selected ? IM_COL32(255, 140, 0, 255) : IM_COL32(120, 0, 160, 255),
                           selected ? 2.5f : 1.5f, o.closed);
    for (const Handle& h : handles(w)) draw_handle(draw, canvas.to_screen(h.position), selected);
  }

  // The active channel's points: scalar ones in the canvas, colour ones on their strip.
  if (!is_scalar(wb.channel)) draw->PopClipRect();
  const auto& points = wb.doc().channels.points(wb.channel);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const ControlPoint& p = points[i];
    const bool selected = wb.selected_point == i;
    if (is_scalar(wb.channel)) {
      const ImVec2 at = canvas.to_screen({p.s, point_y(wb.channel, p)});
      draw->AddCircleFilled(at, selected ? 5.5f : 4.f, selected ? IM_COL32(255, 170, 0, 255) : IM_COL32(255, 255, 255, 255));
      draw->AddCircle(at, selected ? 5.5f : 4.f, IM_COL32(0, 0, 0, 255));
    } else {
      const float x = canvas.to_screen({p.s, 0.0}).x;
      const float y = wb.channel == Channel::Color ? strips.y0 + 0.5f * strip_h : strips.y0 + 1.5f * strip_h;
      const Rgb shown = wb.channel == Channel::Indirect ? Rgb{1.0 - p.value[0], 1.0 - p.value[1], 1.0 - p.value[2]} : p.value;
      const ImVec2 lo(x - 4.f, y - 6.f), hi(x + 4.f, y + 6.f);
      draw->AddRectFilled(lo, hi, colour_u32(shown));
      draw->AddRect(lo, hi, selected ? IM_COL32(255, 170, 0, 255) : IM_COL32(0, 0, 0, 255), 0.f, 0, selected ? 2.5f : 1.f);
      draw->AddLine(ImVec2(x, r.y0), ImVec2(x, r.y1), IM_COL32(0, 0, 0, 50));
    }
  }

  // The probe's samples over s, front of the ray at the top.
  if (!is_scalar(wb.channel)) draw->PushClipRect(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), true);
  if (wb.probe && !wb.probe->result.samples.empty()) {
    const double count = static_cast<double>(wb.probe->result.samples.size());
    draw_probe_trail(draw, canvas, wb.probe->result, [&](std::size_t i) { return 1.0 - (static_cast<double>(i) + 0.5) / count; });
  }
  draw->PopClipRect();
  draw->PopClipRect();
  draw_value_axis(wb, draw, canvas, "editor_1d.value");
  draw_count_axis(wb, draw, canvas, wb.textures.histogram_1d_max_count);
  draw_top_labels(wb, draw, canvas);
}

}  // namespace

void draw_editor_1d(Workbench& wb, const PixelRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.x0, rect.y0));
  ImGui::SetNextWindowSize(ImVec2(rect.width(), rect.height()));
  ImGui::Begin("1D transfer function (value)", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoBringToFrontOnFocus);
  toolbar(wb);
  update_histogram_texture(wb);
  update_spectrum_curves(wb);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const ImVec2 size(std::max(avail.x, 16.f), std::max(avail.y, 2.f * kStripPx + 16.f));
  ImGui::InvisibleButton("##canvas1d", size);
  const PixelRect canvas_rect{origin.x, origin.y, origin.x + size.x, origin.y + size.y - 2.f * kStripPx - 2.f};
  {
    // A right drag pans where a right click removes nothing (no control point under it).
    const DomainCanvas before{canvas_rect, wb.view_1d};
    const bool on_point = hit_control_point(wb.doc().channels, wb.channel, before.to_domain(ImGui::GetIO().MousePos),
                                            before.pick_radius(kPickRadiusPx))
                              .has_value();
    navigate_canvas(wb.view_1d, wb.pan_1d, before, /*both_axes=*/false, /*right_drag_pans=*/!on_point);
  }
  const DomainCanvas canvas{canvas_rect, wb.view_1d};
  const PixelRect strips{origin.x, origin.y + size.y - 2.f * kStripPx, origin.x + size.x, origin.y + size.y};
  wb.editor_1d_rect = canvas.rect;
  handle_canvas_input(wb, canvas);
  // A right click on the colour strips offers the colour-map library for the colour channel.
  if (ImGui::IsItemHovered() && ImGui::IsMouseClicked(ImGuiMouseButton_Right) && ImGui::GetMousePos().y >= strips.y0)
    ImGui::OpenPopup("colour_maps_1d");
  wb.item_rects["colour_strips_1d"] = strips;  // for scripts (move_to)
  if (ImGui::BeginPopup("colour_maps_1d")) {
    ImGui::TextDisabled("colour channel from a map");
    color_map_menu_items(wb);
    ImGui::EndPopup();
  }
  draw_canvas(wb, canvas, strips);
  check_panel_fits(wb, "1D editor");
  ImGui::End();
}

}  // namespace tfwb::app::gui
