// The 2D TF editor (seed Fig. 17.4b, 17.6): the log-scaled joint histogram of value and gradient
// magnitude with value and gradient axes in data units, the TF over it as a colour overlay,
// every 2D widget as an outline with its handles, and the probe's trail, all through the
// editor's zoomed and panned view (wheel, middle or right drag; domain_canvas.h). Tools (tools.h): select (pick, move, resize and reshape by handles),
// create any registered 2D shape (click, or drag to size it), and a paint brush.
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "app/gui/domain_canvas.h"
#include "app/gui/editor_axes.h"
#include "app/gui/fit_text.h"
#include "app/gui/fit_text.h"
#include "app/gui/panels.h"
#include "app/gui/workbench_actions.h"
#include "classify/analysis/histogram_image.h"
#include "render/gl/gl_context.h"

namespace tfwb::app::gui {
namespace {

constexpr std::size_t kHistogramValueBins = 256;
constexpr std::size_t kHistogramGradientBins = 256;

ImTextureID texture_id(const ImageTexture& t) {
  return reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(t.name()));
}

void update_textures(Workbench& wb) {
  EditorTextures& t = wb.textures;
  const ValueWindow window = wb.value_window();
  if (!t.histogram_2d) t.histogram_2d = std::make_unique<ImageTexture>(*wb.window);
  if (!t.overlay_2d) t.overlay_2d = std::make_unique<ImageTexture>(*wb.window);
  // The histograms follow the window once a drag of it has ended (each window's histograms are
  // computed and cached by the analysis).
  const bool window_changed = !t.window || t.window->lo != window.lo || t.window->hi != window.hi;
  if (t.histogram_2d->name() == 0 || (window_changed && !ImGui::IsAnyItemActive())) {
    // With a y volume the joint histogram of (value, y) over the y axis' range (docs/multivariate.md).
    const Histogram2D& h =
        wb.y_range() ? wb.analysis->joint_histogram({.value_bins = kHistogramValueBins,
                                                     .gradient_bins = kHistogramGradientBins,
                                                     .window = window,
                                                     .y_range = wb.y_range()})
                     : wb.analysis->histogram_2d({.value_bins = kHistogramValueBins,
                                                  .gradient_bins = kHistogramGradientBins,
                                                  .window = window,
                                                  .gradient_max = wb.g_max()});
    const cv::Mat image = histogram_2d_image(h, CountScale::Log);
    t.histogram_2d->upload(image.cols, image.rows, grey_to_rgba(image.ptr<unsigned char>(), image.cols, image.rows));
    t.window = window;
    t.histogram_1d.reset();  // the 1D editor rebuilds its histogram for the new window
  }
  if (t.overlay_revision != wb.doc().revision) {
    const TfTable2D& tf = wb.editor.table_2d(wb.scene->l0_mm());
    const int ns = static_cast<int>(tf.value_bins), ng = static_cast<int>(tf.gradient_bins);
    std::vector<std::uint8_t> rgba(static_cast<std::size_t>(ns) * ng * 4);
    for (int j = 0; j < ng; ++j)
      for (int i = 0; i < ns; ++i) {
        const TfSample& e = tf.at(i, j);
        std::uint8_t* p = rgba.data() + 4 * (static_cast<std::size_t>(ng - 1 - j) * ns + i);  // g up
        for (int c = 0; c < 3; ++c) p[c] = static_cast<std::uint8_t>(std::lround(255.f * std::clamp(e.color[c], 0.f, 1.f)));
        p[3] = static_cast<std::uint8_t>(std::lround(255.f * std::sqrt(std::clamp(e.alpha, 0.f, 1.f))));
      }
    t.overlay_2d->upload(ns, ng, rgba);
    t.overlay_revision = wb.doc().revision;
  }
}

// The tools, the overlay's opacity and the brush's settings, each on the line before when it fits
// there, else on the next.
void toolbar(Workbench& wb) {
  bool first = true;
  for (const Tool& tool : tools_2d()) {
    if (!first) same_line_if_fits(check_width(tool_label(tool)));
    first = false;
    if (ImGui::RadioButton(tool_label(tool), wb.tool == tool)) wb.tool = tool;
  }
  constexpr float kSliderPx = 90.f;
  same_line_if_fits(labelled_width(kSliderPx, "overlay"));
  ImGui::SetNextItemWidth(kSliderPx);
  ImGui::SliderFloat("overlay", &wb.textures.overlay_strength, 0.f, 1.f, "%.2f");
  record_item(wb, "overlay_opacity", ImGui::CalcItemWidth());
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The TF overlay's opacity over the histogram (%.2f by default; each cell also by sqrt(its opacity))",
                      kDefaultOverlayStrength);
  if (wb.tool.kind == Tool::Kind::Brush) {
    float radius = static_cast<float>(wb.brush.radius), opacity = static_cast<float>(wb.brush.opacity);
    float color[3] = {float(wb.brush.color[0]), float(wb.brush.color[1]), float(wb.brush.color[2])};
    constexpr float kBrushSliderPx = 110.f;
    same_line_if_fits(labelled_width(kBrushSliderPx, "radius"));
    ImGui::SetNextItemWidth(kBrushSliderPx);
    if (ImGui::SliderFloat("radius", &radius, 0.005f, 0.2f, "%.3f")) wb.brush.radius = radius;
    same_line_if_fits(labelled_width(kBrushSliderPx, "opacity##brush"));
    ImGui::SetNextItemWidth(kBrushSliderPx);
    if (ImGui::SliderFloat("opacity##brush", &opacity, 0.f, 1.f, "%.2f")) wb.brush.opacity = opacity;
    same_line_if_fits(check_width("colour##brush"));
    if (ImGui::ColorEdit3("colour##brush", color, ImGuiColorEditFlags_NoInputs))
      wb.brush.color = {color[0], color[1], color[2]};
    same_line_if_fits(check_width("erase"));
    ImGui::Checkbox("erase", &wb.brush.erase);
    same_line_if_fits(button_width("clear paint"));
    if (ImGui::Button("clear paint") && !wb.doc().paint.empty()) apply_edit(wb, SetPaintLayer{PaintLayer{}});
  }
}

void handle_canvas_input(Workbench& wb, const DomainCanvas& canvas) {
  const ImGuiIO& io = ImGui::GetIO();
  EditorDrag& drag = wb.drag_2d;
  const Vec2 p = canvas.to_domain(io.MousePos);
  const Vec2 clamped{std::clamp(p.x, 0.0, 1.0), std::clamp(p.y, 0.0, 1.0)};
  const bool hovered = ImGui::IsItemHovered();

  if (ImGui::IsItemActivated() && ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
    drag = EditorDrag{};
    drag.from = clamped;
    wb.editor.begin_gesture();
    if (wb.tool.kind == Tool::Kind::Create) {
      drag.kind = EditorDrag::Kind::Create;
      drag.create_shape = wb.tool.shape;
      drag.widget = create_widget(wb, wb.tool.shape->name, clamped);
      if (const Widget* w = wb.doc().find(drag.widget)) drag.original = *w;
    } else if (wb.tool.kind == Tool::Kind::Brush) {
      drag.kind = EditorDrag::Kind::Paint;
      drag.stroke.push_back(clamped);
    } else if (const auto hit = hit_test(wb.doc(), EditorDomain::ValueGradient, p, canvas.pick_radius(kPickRadiusPx))) {
      drag.kind = EditorDrag::Kind::Widget;
      drag.widget = hit->widget;
      drag.handle = hit->handle;
      drag.original = *wb.doc().find(hit->widget);
      drag.from = p;
      if (!(wb.doc().selection.size() == 1 && wb.doc().selection.front() == hit->widget)) apply_edit(wb, Select{{hit->widget}});
    } else if (!wb.doc().selection.empty()) {
      apply_edit(wb, Select{});
    }
  }
  if (ImGui::IsItemActive() && drag.kind != EditorDrag::Kind::None) {
    const ImVec2 total = ImGui::GetMouseDragDelta(ImGuiMouseButton_Left, 0.f);
    if (std::abs(total.x) + std::abs(total.y) >= 3.f) drag.moved = true;
    if (drag.moved) wb.view.interacting = true;
    if (drag.moved && (io.MouseDelta.x != 0.f || io.MouseDelta.y != 0.f)) {
      switch (drag.kind) {
        case EditorDrag::Kind::Widget:
          apply_edit(wb, SetWidget{dragged(drag.original, drag.handle, drag.from, p)});
          break;
        case EditorDrag::Kind::Create: {
          Widget w = drag.original;
          w.shape = drag.create_shape->from_drag(drag.from, clamped);
          apply_edit(wb, SetWidget{w});
          break;
        }
        case EditorDrag::Kind::Paint:
          if (std::hypot(clamped.x - drag.stroke.back().x, clamped.y - drag.stroke.back().y) > 0.25 * wb.brush.radius)
            drag.stroke.push_back(clamped);
          break;
        default: break;
      }
    }
  }
  if (ImGui::IsItemDeactivated() && drag.kind != EditorDrag::Kind::None) {
    if (drag.kind == EditorDrag::Kind::Paint) {
      if (drag.stroke.back().x != clamped.x || drag.stroke.back().y != clamped.y) drag.stroke.push_back(clamped);
      apply_edit(wb, PaintStroke{wb.brush, drag.stroke});
    }
    if (drag.kind == EditorDrag::Kind::Create) wb.tool = select_tool();
    wb.editor.end_gesture();
    drag = EditorDrag{};
  }

  // Right click on a widget: its menu.
  if (hovered && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) {
    if (const auto hit = hit_test(wb.doc(), EditorDomain::ValueGradient, p, canvas.pick_radius(kPickRadiusPx))) {
      if (!(wb.doc().selection.size() == 1 && wb.doc().selection.front() == hit->widget)) apply_edit(wb, Select{{hit->widget}});
      ImGui::OpenPopup("widget menu 2d");
    }
  }
  if (ImGui::BeginPopup("widget menu 2d")) {
    if (const Widget* w = selected_widget(wb)) {
      ImGui::TextDisabled("%s widget %u", shape_name(w->shape), w->id);
      if (ImGui::MenuItem("Raise")) apply_edit(wb, raise(wb.doc(), w->id));
      else if (ImGui::MenuItem("Lower")) apply_edit(wb, lower(wb.doc(), w->id));
      else if (ImGui::MenuItem("Move onto the probed feature", nullptr, false, wb.probe.has_value())) classify_here(wb);
      else if (ImGui::MenuItem("Delete", "Del")) delete_selection(wb);
    }
    ImGui::EndPopup();
  }
}

void draw_canvas(Workbench& wb, const DomainCanvas& canvas) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const PixelRect& r = canvas.rect;
  const ImVec2 lo(r.x0, r.y0), hi(r.x1, r.y1);
  // The textures cover the whole domain; the view shows its part of them.
  draw->AddImage(texture_id(*wb.textures.histogram_2d), lo, hi, canvas.uv_top_left(), canvas.uv_bottom_right());
  const int strength = static_cast<int>(std::lround(255.f * std::clamp(wb.textures.overlay_strength, 0.f, 1.f)));
  draw->AddImage(texture_id(*wb.textures.overlay_2d), lo, hi, canvas.uv_top_left(), canvas.uv_bottom_right(),
                 IM_COL32(255, 255, 255, strength));

  draw->PushClipRect(lo, hi, true);  // nothing outside the canvas
  for (const Widget& w : wb.doc().widgets) {
    if (is_1d(w.shape)) continue;
    const bool selected = wb.doc().is_selected(w.id);
    for (const ShapeOutline& o : widget_outline(w)) {
      if (o.faint) {
        draw_domain_polyline(draw, canvas, o.points, IM_COL32(40, 40, 40, 160), 1.f, o.closed);
        continue;
      }
      draw_domain_polyline(draw, canvas, o.points, IM_COL32(0, 0, 0, 255), selected ? 4.f : 3.f, o.closed);
      draw_domain_polyline(draw, canvas, o.points, selected ? IM_COL32(255, 170, 0, 255) : IM_COL32(255, 255, 255, 255),
                           selected ? 2.f : 1.f, o.closed);
    }
    for (const Handle& h : handles(w)) draw_handle(draw, canvas.to_screen(h.position), selected);
  }
  if (wb.probe)
    draw_probe_trail(draw, canvas, wb.probe->result, [&](std::size_t i) { return static_cast<double>(wb.probe->result.samples[i].g); });
  const ImGuiIO& io = ImGui::GetIO();
  if (wb.tool.kind == Tool::Kind::Brush) {
    const Vec2 per_pixel = canvas.map().per_pixel();
    const float rx = static_cast<float>(wb.brush.radius / per_pixel.x), ry = static_cast<float>(wb.brush.radius / per_pixel.y);
    if (r.contains(io.MousePos.x, io.MousePos.y)) {
      // The brush is round in (s, g): an ellipse on the stretched canvas.
      std::vector<ImVec2> ring;
      for (int i = 0; i < 32; ++i) {
        const float t = 6.2831853f * i / 32.f;
        ring.emplace_back(io.MousePos.x + rx * std::cos(t), io.MousePos.y + ry * std::sin(t));
      }
      draw->AddPolyline(ring.data(), static_cast<int>(ring.size()), IM_COL32(255, 60, 160, 255), ImDrawFlags_Closed, 1.5f);
    }
    if (wb.drag_2d.kind == EditorDrag::Kind::Paint)
      draw_domain_polyline(draw, canvas, wb.drag_2d.stroke, IM_COL32(255, 60, 160, 150), std::max(2.f, 2.f * rx), false);
  }
  draw->AddRect(lo, hi, IM_COL32(90, 90, 90, 255));
  draw->PopClipRect();

  draw_value_axis(wb, draw, canvas, "editor_2d.value");
  draw_gradient_axis(wb, draw, canvas);
  if (r.contains(io.MousePos.x, io.MousePos.y)) {
    const Vec2 p = canvas.to_domain(io.MousePos);
    const ValueWindow window = wb.value_window();
    char text[192];
    if (const std::optional<ValueWindow> y = wb.y_range())
      std::snprintf(text, sizeof text, "s %.3f (value %.4g)  y %.3f (%s %.4g)", p.x, window.lo + p.x * (window.hi - window.lo),
                    p.y, wb.y_name.c_str(), y->lo + p.y * (y->hi - y->lo));
    else
      std::snprintf(text, sizeof text, "s %.3f (value %.4g)  g %.3f (%.4g per mm)", p.x,
                    window.lo + p.x * (window.hi - window.lo), p.y, p.y * wb.g_max());
    draw->PushClipRect(lo, hi, true);
    const float x = r.x0 + 12.f + ImGui::CalcTextSize(wb.y_range() ? wb.y_name.c_str() : "|grad f| per mm").x;
    draw->AddRectFilled(ImVec2(x - 2.f, r.y0 + 1.f), ImVec2(x + ImGui::CalcTextSize(text).x + 2.f, r.y0 + 3.f + ImGui::GetTextLineHeight()),
                        IM_COL32(255, 255, 255, 200));
    draw->AddText(ImVec2(x, r.y0 + 2.f), IM_COL32(30, 30, 30, 255), text);
    draw->PopClipRect();
  }
}

}  // namespace

void draw_editor_2d(Workbench& wb, const PixelRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.x0, rect.y0));
  ImGui::SetNextWindowSize(ImVec2(rect.width(), rect.height()));
  ImGui::Begin("2D transfer function (value x gradient magnitude)", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoBringToFrontOnFocus);
  toolbar(wb);
  update_textures(wb);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const ImVec2 size(std::max(avail.x, 16.f), std::max(avail.y, 16.f));
  ImGui::InvisibleButton("##canvas2d", size);
  const PixelRect canvas_rect{origin.x, origin.y, origin.x + size.x, origin.y + size.y};
  {
    // A right drag pans where a right click has nothing to open (no widget under it).
    const DomainCanvas before{canvas_rect, wb.view_2d};
    const bool on_widget = hit_test(wb.doc(), EditorDomain::ValueGradient, before.to_domain(ImGui::GetIO().MousePos),
                                    before.pick_radius(kPickRadiusPx))
                               .has_value();
    navigate_canvas(wb.view_2d, wb.pan_2d, before, /*both_axes=*/true, /*right_drag_pans=*/!on_widget);
  }
  const DomainCanvas canvas{canvas_rect, wb.view_2d};
  wb.editor_2d_rect = canvas.rect;
  handle_canvas_input(wb, canvas);
  draw_canvas(wb, canvas);
  check_panel_fits(wb, "2D editor");
  ImGui::End();
}

}  // namespace tfwb::app::gui
