// The suggest panel (its own tab): the materials and the boundaries between them found
// in the 2D histogram (widgets/material_suggest_tf.h) put into the 2D editor as the TF, one
// undoable edit, with the number of materials to keep. Everything is computed in classify and
// widgets; this holds the slider's value and lists what the last suggestion found.
#include <imgui.h>

#include <stdexcept>
#include <string>

#include "app/gui/fit_text.h"
#include "app/gui/panels.h"
#include "app/gui/workbench_actions.h"
#include "classify/error.h"

namespace tfwb::app::gui {

bool apply_suggestion(Workbench& wb, std::optional<int> max_materials) {
  SuggestPanelState& p = wb.suggest;
  const int k = max_materials.value_or(p.max_materials);
  if (k < 1 || k > 32) {
    set_status(wb, "suggest: the number of materials must be in [1, 32], got " + std::to_string(k), true);
    return false;
  }
  try {
    SuggestOptions options;
    options.max_materials = static_cast<std::size_t>(k);
    SuggestedTf tf = suggest_transfer_function(*wb.analysis, options, wb.doc().window);
    if (!apply_edit(wb, suggest_edit(wb.doc(), tf))) return false;
    set_status(wb, "suggested " + std::to_string(tf.suggestion.materials.size()) + " materials and " +
                       std::to_string(tf.suggestion.boundaries.size()) + " boundaries (2D editor)");
    p.last = std::move(tf);
    return true;
  } catch (const Error& e) {
    set_status(wb, e.what(), true);
  } catch (const std::invalid_argument& e) {
    set_status(wb, std::string("suggest: ") + e.what(), true);
  }
  return false;
}

void draw_suggest_panel(Workbench& wb) {
  SuggestPanelState& p = wb.suggest;
  ImGui::TextWrapped("Materials (peaks of the histogram at low gradient) and the boundaries between them (arches of "
                     "the 2D histogram) as Gaussians and inverted triangles; replaces the TF.");
  ImGui::PushItemWidth(frame_width_for("materials at most", 170.f));
  ImGui::SliderInt("materials at most", &p.max_materials, 1, 12);
  record_item(wb, "suggest_max_materials", ImGui::CalcItemWidth());
  ImGui::PopItemWidth();
  if (ImGui::Button("Suggest")) apply_suggestion(wb);
  record_item(wb, "suggest_apply");
  if (p.last)
    for (const std::string& name : p.last->names) {
      ImGui::Bullet();
      ImGui::TextWrapped("%s", name.c_str());
    }
}

}  // namespace tfwb::app::gui
