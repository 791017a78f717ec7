// The widget inspector: the selected widget's optical properties (colour or the colour map,
// opacity, transport colour = 1 - indirect, shading weight), its shape parameters and z-order,
// and the list of all widgets to select from.
#include <imgui.h>

#include <string>

#include "app/gui/panels.h"
#include "app/gui/workbench_actions.h"

namespace tfwb::app::gui {
namespace {

// A slider over a double parameter; true when it changed.
bool slider(Workbench& wb, const char* label, double& value, double lo, double hi) {
  float v = static_cast<float>(value);
  const bool changed = ImGui::SliderFloat(label, &v, static_cast<float>(lo), static_cast<float>(hi), "%.3f");
  track_item_gesture(wb);
  if (changed) value = v;
  return changed;
}

bool shape_parameters(Workbench& wb, WidgetShape& shape) {
  return std::visit(
      Overloaded{
          [&](Gaussian1D& x) -> bool { return slider(wb, "centre", x.center, 0, 1) | slider(wb, "radius", x.radius, 0.001, 1); },
          [&](Box1D& x) -> bool {
            return slider(wb, "lo", x.lo, 0, 1) | slider(wb, "hi", x.hi, 0, 1) | slider(wb, "softness", x.softness, 0, 1);
          },
          [&](Ramp1D& x) -> bool { return slider(wb, "start", x.start, 0, 1) | slider(wb, "end", x.end, 0, 1); },
          [&](Gaussian2D& x) -> bool {
            return slider(wb, "centre s", x.center_s, 0, 1) | slider(wb, "centre g", x.center_g, 0, 1) |
                   slider(wb, "radius s", x.radius_s, 0.001, 1) | slider(wb, "radius g", x.radius_g, 0.001, 1) |
                   slider(wb, "rotation (rad)", x.rotation_rad, -3.1416, 3.1416);
          },
          [&](Triangle2D& x) -> bool {
            return slider(wb, "apex s", x.apex_s, 0, 1) | slider(wb, "top width", x.top_width, 0.001, 1) |
                   slider(wb, "g cut-off", x.g_lo, 0, 1) | slider(wb, "g top", x.g_hi, 0.001, 1) |
                   slider(wb, "softness", x.softness, 0, 1);
          },
          [&](Ramp2D& x) -> bool {
            bool c = slider(wb, "s lo", x.s_lo, 0, 1) | slider(wb, "s hi", x.s_hi, 0, 1) | slider(wb, "g lo", x.g_lo, 0, 1) |
                     slider(wb, "g hi", x.g_hi, 0, 1);
            int axis = x.axis == RampAxis::value ? 0 : 1;
            if (ImGui::Combo("rises along", &axis, "value\0gradient\0")) x.axis = axis == 0 ? RampAxis::value : RampAxis::gradient, c = true;
            if (ImGui::Checkbox("descending", &x.descending)) c = true;
            return c;
          },
          [&](Box2D& x) -> bool {
            return slider(wb, "s lo", x.s_lo, 0, 1) | slider(wb, "s hi", x.s_hi, 0, 1) | slider(wb, "g lo", x.g_lo, 0, 1) |
                   slider(wb, "g hi", x.g_hi, 0, 1) | slider(wb, "softness", x.softness, 0, 1);
          },
      },
      shape);
}

void inspect(Workbench& wb, const Widget& selected) {
  Widget w = selected;
  const auto z = wb.doc().z_index(w.id);
  ImGui::Text("%s widget, id %u, z %zu of %zu", shape_name(w.shape), w.id, z ? *z + 1 : 0, wb.doc().widgets.size());
  if (ImGui::SmallButton("raise")) apply_edit(wb, raise(wb.doc(), w.id));
  ImGui::SameLine();
  if (ImGui::SmallButton("lower")) apply_edit(wb, lower(wb.doc(), w.id));
  ImGui::SameLine();
  if (ImGui::SmallButton("delete")) {
    delete_selection(wb);
    return;
  }
  bool changed = false;
  ImGui::PushItemWidth(-130.f);
  float color[3] = {float(w.style.color[0]), float(w.style.color[1]), float(w.style.color[2])};
  if (ImGui::ColorEdit3("colour", color)) w.style.color = {color[0], color[1], color[2]}, changed = true;
  track_item_gesture(wb);
  if (ImGui::Checkbox("colour from the 1D colour channel", &w.style.use_color_map)) changed = true;
  changed |= slider(wb, "opacity", w.style.opacity, 0, 1);
  // Transport colour: the light that passes the material, 1 - indirect attenuation.
  float transport[3] = {float(1.0 - w.style.indirect[0]), float(1.0 - w.style.indirect[1]), float(1.0 - w.style.indirect[2])};
  if (ImGui::ColorEdit3("transport colour", transport))
    w.style.indirect = {1.0 - transport[0], 1.0 - transport[1], 1.0 - transport[2]}, changed = true;
  track_item_gesture(wb);
  changed |= slider(wb, "shading weight", w.style.shading, 0, 1);
  ImGui::Separator();
  changed |= shape_parameters(wb, w.shape);
  ImGui::PopItemWidth();
  if (changed) apply_edit(wb, SetWidget{w});
}

}  // namespace

void track_item_gesture(Workbench& wb) {
  if (ImGui::IsItemActivated()) wb.editor.begin_gesture();
  if (ImGui::IsItemDeactivated()) wb.editor.end_gesture();
}

void draw_inspector(Workbench& wb, const PixelRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.x0, rect.y0));
  ImGui::SetNextWindowSize(ImVec2(rect.width(), rect.height()));
  ImGui::Begin("Widget", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
  if (const Widget* w = selected_widget(wb)) {
    inspect(wb, *w);
  } else {
    ImGui::TextDisabled("Select a widget in an editor, or here:");
    for (auto it = wb.doc().widgets.rbegin(); it != wb.doc().widgets.rend(); ++it) {
      const std::string label = std::string(shape_name(it->shape)) + " widget " + std::to_string(it->id);
      if (ImGui::Selectable(label.c_str(), false)) apply_edit(wb, Select{{it->id}});
    }
    if (wb.doc().widgets.empty()) ImGui::TextWrapped("(no widgets yet: create one with the editors' tools, or probe the view and classify here)");
  }
  ImGui::End();
}

}  // namespace tfwb::app::gui
