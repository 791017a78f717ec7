// Colour maps from the library (widgets/color_map_library.h) applied to the document: the 1D
// colour channel over the value window, or the selected widgets' colour at their centre; each one
// undoable edit. The combo both the Widget inspector and the 1D editor show.
#include <imgui.h>

#include "app/gui/fit_text.h"
#include "app/gui/panels.h"
#include "app/gui/workbench_actions.h"
#include "classify/error.h"
#include "widgets/color_map_library.h"

namespace tfwb::app::gui {
namespace {

bool known_map(Workbench& wb, const std::string& name) {
  try {
    color_map_points(name);
    return true;
  } catch (const Error& e) {
    set_status(wb, e.message(), true);
    return false;
  }
}

}  // namespace

bool apply_color_map(Workbench& wb, const std::string& name) {
  if (!known_map(wb, name)) return false;
  if (!apply_edit(wb, SetChannel{Channel::Color, color_map_points(name)})) return false;
  set_status(wb, "colour channel: " + name);
  return true;
}

bool apply_widget_color_map(Workbench& wb, const std::string& name) {
  if (!known_map(wb, name)) return false;
  if (wb.doc().selection.empty()) {
    set_status(wb, "colour map on widgets: select a widget first", true);
    return false;
  }
  std::vector<Widget> changed;
  for (const WidgetId id : wb.doc().selection) {
    Widget w = *wb.doc().find(id);
    const DomainRect r = support(w.shape);
    w.style.color = color_map_color(name, 0.5 * (r.s_lo + r.s_hi));
    w.style.use_color_map = false;
    changed.push_back(w);
  }
  wb.editor.begin_gesture();
  bool ok = true;
  for (const Widget& w : changed) ok = apply_edit(wb, SetWidget{w}) && ok;
  wb.editor.end_gesture();
  if (ok) set_status(wb, "widget colour from " + name);
  return ok;
}

void color_map_menu_items(Workbench& wb) {
  const auto& names = color_map_names();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (ImGui::MenuItem(names[i].c_str())) apply_color_map(wb, names[i]);
    record_item(wb, ("colour_map_item_" + std::to_string(i)).c_str());  // for scripts (move_to)
  }
}

bool color_map_combo(Workbench& wb, const char* label, bool widgets) {
  bool applied = false;
  ImGui::SetNextItemWidth(frame_width_for(label, 170.f));
  if (ImGui::BeginCombo(label, combo_preview(widgets ? "colour from a map" : "apply a colour map").c_str())) {
    for (const std::string& name : color_map_names())
      if (ImGui::Selectable(name.c_str(), false)) {
        applied = widgets ? apply_widget_color_map(wb, name) : apply_color_map(wb, name);
      }
    ImGui::EndCombo();
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(widgets ? "The widget's colour: the map's colour at the widget's centre"
                              : "The 1D colour channel: the map over the value window");
  return applied;
}

}  // namespace tfwb::app::gui
