// Zoom and pan of a TF editor's view by the mouse (domain_canvas.h): they change which part of
// the domain the canvas shows, never the domain or the TF.
#include <imgui.h>

#include <cmath>

#include "app/gui/domain_canvas.h"

namespace tfwb::app::gui {
namespace {

constexpr double kWheelZoomPerStep = 1.25;

}  // namespace

void navigate_canvas(DomainView& view, CanvasPan& pan, const DomainCanvas& canvas, bool both_axes, bool right_drag_pans) {
  const ImGuiIO& io = ImGui::GetIO();
  const bool hovered = ImGui::IsItemHovered();
  if (hovered && io.MouseWheel != 0.f) {
    const Vec2 at = canvas.to_domain(io.MousePos);
    const double factor = std::pow(kWheelZoomPerStep, static_cast<double>(io.MouseWheel));
    if (!both_axes || !io.KeyShift) view.s = zoomed(view.s, at.x, factor);
    if (both_axes && !io.KeyCtrl) view.y = zoomed(view.y, at.y, factor);
  }
  if (hovered && ImGui::IsMouseDoubleClicked(ImGuiMouseButton_Middle)) {
    view = DomainView{};
    pan.button = -1;
    return;
  }
  if (pan.button < 0 && hovered) {
    if (ImGui::IsMouseClicked(ImGuiMouseButton_Middle)) pan.button = ImGuiMouseButton_Middle;
    else if (right_drag_pans && ImGui::IsMouseClicked(ImGuiMouseButton_Right)) pan.button = ImGuiMouseButton_Right;
  }
  if (pan.button < 0) return;
  if (!ImGui::IsMouseDown(pan.button)) {
    pan.button = -1;
    return;
  }
  // The domain follows the pointer: dragging right shows smaller s, dragging down larger y.
  const Vec2 per_pixel = canvas.map().per_pixel();
  view.s = panned(view.s, -static_cast<double>(io.MouseDelta.x) * per_pixel.x);
  if (both_axes) view.y = panned(view.y, static_cast<double>(io.MouseDelta.y) * per_pixel.y);
}

}  // namespace tfwb::app::gui
