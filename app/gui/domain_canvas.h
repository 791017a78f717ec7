#pragma once
// A TF editor's drawing area: the map between a domain point (x = s, y = g or opacity, both
// over [0, 1], y up) and window pixels (y down) through the editor's zoomed view, its zoom and
// pan by the mouse, and the drawing helpers both editors share.
#include <imgui.h>

#include <cstdint>
#include <vector>

#include "app/gui/workbench.h"
#include "classify/analysis/probe.h"
#include "widgets/domain_view.h"
#include "widgets/widget.h"

namespace tfwb::app::gui {

struct DomainCanvas {
  PixelRect rect;
  DomainView view;  // the part of the domain shown (zoom and pan; widgets/domain_view.h)

  CanvasMap map() const { return {{rect.x0, rect.y0, rect.x1, rect.y1}, view}; }
  ImVec2 to_screen(Vec2 p) const {
    const auto q = map().to_pixel(p);
    return {static_cast<float>(q[0]), static_cast<float>(q[1])};
  }
  Vec2 to_domain(ImVec2 q) const { return map().to_domain(q.x, q.y); }
  // A pick radius of `pixels` in domain units along each axis.
  Vec2 pick_radius(float pixels) const {
    const Vec2 d = map().per_pixel();
    return {pixels * d.x, pixels * d.y};
  }
  // The view's part of a texture that covers the whole domain (g or opacity up): its uv corners.
  ImVec2 uv_top_left() const { return {static_cast<float>(view.s.lo), static_cast<float>(1.0 - view.y.hi)}; }
  ImVec2 uv_bottom_right() const { return {static_cast<float>(view.s.hi), static_cast<float>(1.0 - view.y.lo)}; }
};

// Zoom and pan of an editor's view by the mouse over its canvas item (the last ImGui item): the
// wheel zooms about the pointer (both axes if `both_axes`, else s only; Ctrl: s only, Shift: y
// only), a middle drag, or a right drag begun where `right_drag_pans`, pans, and a middle double
// click shows the whole domain again (canvas_navigation.cpp).
void navigate_canvas(DomainView& view, CanvasPan& pan, const DomainCanvas& canvas, bool both_axes, bool right_drag_pans);

inline constexpr float kPickRadiusPx = 7.f;
inline constexpr float kHandleHalfPx = 3.5f;

// Draws a handle square (filled when `selected`).
void draw_handle(ImDrawList* draw, ImVec2 at, bool selected);
// Draws the polyline of domain points (closed: back to the first).
void draw_domain_polyline(ImDrawList* draw, const DomainCanvas& canvas, const std::vector<Vec2>& points, ImU32 colour,
                          float thickness, bool closed);
// The probe's samples as a trail of points at (s, y_of(sample index)), front to back from light to
// dark, with the first feature ringed and labelled.
template <class YOf>
void draw_probe_trail(ImDrawList* draw, const DomainCanvas& canvas, const ProbeResult& probe, YOf y_of) {
  const std::size_t n = probe.samples.size();
  if (n == 0) return;
  ImVec2 previous{};
  for (std::size_t i = 0; i < n; ++i) {
    const ImVec2 p = canvas.to_screen({probe.samples[i].s, y_of(i)});
    const float t = n > 1 ? static_cast<float>(i) / static_cast<float>(n - 1) : 0.f;
    const ImU32 c = IM_COL32(255, static_cast<int>(220 - 170 * t), static_cast<int>(40 + 40 * t), 230);
    if (i > 0) draw->AddLine(previous, p, IM_COL32(255, 140, 0, 110), 1.f);
    draw->AddCircleFilled(p, 2.2f, c, 8);
    previous = p;
  }
  if (probe.first_feature) {
    const std::size_t i = *probe.first_feature;
    const ImVec2 p = canvas.to_screen({probe.samples[i].s, y_of(i)});
    draw->AddCircle(p, 8.f, IM_COL32(0, 0, 0, 255), 20, 3.f);
    draw->AddCircle(p, 8.f, IM_COL32(255, 220, 0, 255), 20, 1.5f);
    // Right of the ring, or left of it where the canvas ends first.
    const char* label = "first feature";
    const float width = ImGui::CalcTextSize(label).x;
    const float x = p.x + 10.f + width <= draw->GetClipRectMax().x ? p.x + 10.f : p.x - 10.f - width;
    draw->AddText(ImVec2(x, p.y - 7.f), IM_COL32(200, 60, 0, 255), label);
  }
}

// An RGBA8 picture of a CV_8UC1 grey image (the histogram images), opaque.
std::vector<std::uint8_t> grey_to_rgba(const unsigned char* grey, int width, int height);

}  // namespace tfwb::app::gui
