// The widget inspector: the selected widget's optical properties (colour, a colour from the
// colour-map library, or the 1D colour channel; opacity, transport colour = 1 - indirect, shading
// weight), its shape parameters and z-order, and the list of all widgets to select from, under a
// combo applying a library map to the 1D colour channel.
#include <imgui.h>

#include <array>
#include <string>

#include "app/gui/fit_text.h"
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

// The shape's fields (ShapeTraits<T>::fields): a slider per number, a checkbox per flag, a
// combo per choice.
struct FieldEditor {
  Workbench& wb;
  bool changed = false;
  void number(const char*, const char* label, double& v, const FieldRange& r) {
    changed |= slider(wb, label, v, r.slider_lo, r.slider_hi);
  }
  void flag(const char*, const char* label, bool& v) { changed |= ImGui::Checkbox(label, &v); }
  template <class E, std::size_t N>
  void choice(const char*, const char* label, E& v, const std::array<const char*, N>& names) {
    int index = static_cast<int>(v);
    if (combo_fitted(label, &index, names)) v = static_cast<E>(index), changed = true;
  }
};

bool shape_parameters(Workbench& wb, WidgetShape& shape) {
  FieldEditor editor{wb};
  visit_fields(shape, editor);
  return editor.changed;
}

void inspect(Workbench& wb, const Widget& selected) {
  Widget w = selected;
  const auto z = wb.doc().z_index(w.id);
  ImGui::TextWrapped("%s widget, id %u, z %zu of %zu", shape_name(w.shape), w.id, z ? *z + 1 : 0, wb.doc().widgets.size());
  if (!w.name.empty()) ImGui::TextWrapped("%s", w.name.c_str());
  if (ImGui::SmallButton("raise")) apply_edit(wb, raise(wb.doc(), w.id));
  same_line_if_fits(button_width("lower"));
  if (ImGui::SmallButton("lower")) apply_edit(wb, lower(wb.doc(), w.id));
  same_line_if_fits(button_width("delete"));
  if (ImGui::SmallButton("delete")) {
    delete_selection(wb);
    return;
  }
  bool changed = false;
  ImGui::PushItemWidth(-130.f);
  // The colours' R, G, B fields where the panel has room for them, else the swatch alone.
  const ImGuiColorEditFlags colour_flags = ImGui::CalcItemWidth() >= 150.f ? 0 : ImGuiColorEditFlags_NoInputs;
  float color[3] = {float(w.style.color[0]), float(w.style.color[1]), float(w.style.color[2])};
  if (ImGui::ColorEdit3("colour", color, colour_flags)) w.style.color = {color[0], color[1], color[2]}, changed = true;
  track_item_gesture(wb);
  if (checkbox_fitted("colour from the 1D colour channel", "use_color_map", &w.style.use_color_map)) changed = true;
  if (color_map_combo(wb, "colour map##widget", /*widgets=*/true)) return;  // applied: the next frame shows it
  changed |= slider(wb, "opacity", w.style.opacity, 0, 1);
  // Transport colour: the light that passes the material, 1 - indirect attenuation.
  float transport[3] = {float(1.0 - w.style.indirect[0]), float(1.0 - w.style.indirect[1]), float(1.0 - w.style.indirect[2])};
  if (ImGui::ColorEdit3("transport colour", transport, colour_flags))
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
    color_map_combo(wb, "colour channel", /*widgets=*/false);
    text_wrapped_disabled("Select a widget in an editor, or here:");
    for (auto it = wb.doc().widgets.rbegin(); it != wb.doc().widgets.rend(); ++it) {
      const std::string label = std::string(shape_name(it->shape)) + " widget " + std::to_string(it->id);
      if (ImGui::Selectable(label.c_str(), false)) apply_edit(wb, Select{{it->id}});
    }
    if (wb.doc().widgets.empty()) ImGui::TextWrapped("(no widgets yet: create one with the editors' tools, or probe the view and classify here)");
  }
  check_panel_fits(wb, "Widget panel");
  ImGui::End();
}

}  // namespace tfwb::app::gui
