// The TF editors' axes (editor_axes.h): ticks and labels on pale backings, inside the canvas.
#include "app/gui/editor_axes.h"

#include <string>
#include <vector>

#include "widgets/axis_ticks.h"

namespace tfwb::app::gui {
namespace {

constexpr float kTickPx = 4.f;
constexpr float kPadPx = 2.f;  // around a label's text, inside its backing
const ImU32 kTickColour = IM_COL32(40, 40, 40, 255);
const ImU32 kLabelColour = IM_COL32(30, 30, 30, 255);
const ImU32 kBackingColour = IM_COL32(255, 255, 255, 190);

void draw_label(Workbench& wb, ImDrawList* draw, const char* axis_name, double value, const std::string& text, ImVec2 lo) {
  const ImVec2 size = ImGui::CalcTextSize(text.c_str());
  const ImVec2 hi(lo.x + size.x + 2.f * kPadPx, lo.y + size.y + 2.f * kPadPx);
  draw->AddRectFilled(lo, hi, kBackingColour);
  draw->AddText(ImVec2(lo.x + kPadPx, lo.y + kPadPx), kLabelColour, text.c_str());
  wb.axis_labels[axis_name].push_back({value, text, {lo.x, lo.y, hi.x, hi.y}});
}

// A vertical axis's layout: labels between the bottom band and the top band.
AxisLayout vertical_layout(const PixelRect& r) {
  AxisLayout a;
  a.length_px = r.height();
  a.label_lo_px = axis_band_px() + 1.f;
  a.label_hi_px = r.height() - axis_band_px() - 1.f;
  a.gap_px = 4.0;
  a.target_spacing_px = 40.0;
  return a;
}

double label_height(const std::string&) { return ImGui::GetTextLineHeight() + 2.f * kPadPx; }
double label_width(const std::string& s) { return ImGui::CalcTextSize(s.c_str()).x + 2.f * kPadPx; }

// Ticks on the left or right edge, pointing inward, each label beside its tick.
void draw_vertical_ticks(Workbench& wb, ImDrawList* draw, const PixelRect& r, const std::vector<AxisTick>& ticks, bool left,
                         const char* axis_name) {
  const float x_edge = left ? r.x0 : r.x1, inward = left ? 1.f : -1.f;
  for (const AxisTick& t : ticks) {
    const float y = r.y1 - static_cast<float>(t.position);
    draw->AddLine(ImVec2(x_edge, y), ImVec2(x_edge + inward * kTickPx, y), kTickColour, 1.f);
    const float width = static_cast<float>(label_width(t.label));
    const float x = left ? x_edge + kTickPx + 1.f : x_edge - kTickPx - 1.f - width;
    draw_label(wb, draw, axis_name, t.value, t.label, ImVec2(x, r.y1 - static_cast<float>(t.label_hi)));
  }
}

}  // namespace

float axis_band_px() { return ImGui::GetTextLineHeight() + 2.f * kPadPx + kTickPx + 1.f; }

void draw_value_axis(Workbench& wb, ImDrawList* draw, const DomainCanvas& canvas, const char* axis_name) {
  const PixelRect& r = canvas.rect;
  wb.axis_labels[axis_name].clear();
  const ValueWindow window = wb.value_window();
  const double lo = window.lo + canvas.view.s.lo * (window.hi - window.lo);
  const double hi = window.lo + canvas.view.s.hi * (window.hi - window.lo);
  AxisLayout a;
  a.length_px = r.width();
  a.gap_px = 10.0;
  a.target_spacing_px = 90.0;
  draw->PushClipRect(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), true);
  for (const AxisTick& t : linear_ticks(lo, hi, a, label_width)) {
    const float x = r.x0 + static_cast<float>(t.position);
    draw->AddLine(ImVec2(x, r.y1), ImVec2(x, r.y1 - kTickPx), kTickColour, 1.f);
    draw_label(wb, draw, axis_name, t.value, t.label,
               ImVec2(r.x0 + static_cast<float>(t.label_lo), r.y1 - kTickPx - 1.f - static_cast<float>(label_height(t.label))));
  }
  draw->PopClipRect();
}

void draw_gradient_axis(Workbench& wb, ImDrawList* draw, const DomainCanvas& canvas) {
  const PixelRect& r = canvas.rect;
  const char* axis_name = "editor_2d.gradient";
  wb.axis_labels[axis_name].clear();
  // g times g_max, or a y volume's data values over its range (docs/multivariate.md).
  const std::optional<ValueWindow> y = wb.y_range();
  const double lo = y ? y->lo : 0.0, per_unit = y ? y->hi - y->lo : wb.g_max();
  draw->PushClipRect(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), true);
  draw_vertical_ticks(wb, draw, r,
                      linear_ticks(lo + canvas.view.y.lo * per_unit, lo + canvas.view.y.hi * per_unit, vertical_layout(r),
                                   label_height),
                      /*left=*/true, axis_name);
  const std::string title = y ? wb.y_name : "|grad f| per mm";
  draw->AddText(ImVec2(r.x0 + 4.f, r.y0 + 2.f), IM_COL32(60, 60, 60, 255), title.c_str());
  const char* value_title = "value";
  draw->AddText(ImVec2(r.x1 - 4.f - ImGui::CalcTextSize(value_title).x, r.y0 + 2.f), IM_COL32(60, 60, 60, 255), value_title);
  draw->PopClipRect();
}

void draw_count_axis(Workbench& wb, ImDrawList* draw, const DomainCanvas& canvas, double max_count) {
  const PixelRect& r = canvas.rect;
  const char* axis_name = "editor_1d.count";
  wb.axis_labels[axis_name].clear();
  draw->PushClipRect(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1), true);
  draw_vertical_ticks(wb, draw, r, count_decade_ticks(max_count, vertical_layout(r), label_height), /*left=*/false, axis_name);
  draw->PopClipRect();
}

}  // namespace tfwb::app::gui
