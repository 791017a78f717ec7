// The boundaries panel: the emphasis of Kindlmann and Durkin's boundary TF (width, height,
// offset) and Apply, which puts the boundary opacity into the 2D editor's paint layer (or the 1D
// opacity channel) as one undoable edit. Everything is computed in classify and widgets
// (widgets/boundary_edit.h); this only holds the sliders' values and shows sigma and the
// boundary values found.
#include <imgui.h>

#include <cstdio>
#include <string>

#include "app/gui/fit_text.h"
#include "app/gui/panels.h"
#include "app/gui/workbench_actions.h"
#include "classify/error.h"
#include "widgets/boundary_edit.h"

namespace tfwb::app::gui {
namespace {

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", v);
  return text;
}

DerivativeAnalysis& derivatives(Workbench& wb) {
  if (!wb.boundaries.derivatives) wb.boundaries.derivatives = std::make_unique<DerivativeAnalysis>(*wb.analysis);
  return *wb.boundaries.derivatives;
}

}  // namespace

bool apply_boundaries(Workbench& wb) {
  BoundaryPanelState& b = wb.boundaries;
  try {
    const BoundaryProfile profile = boundary_profile_for(wb.doc(), derivatives(wb));
    const BoundaryEmphasis emphasis{b.width_mm > 0.0 ? b.width_mm : kDefaultWidthSigmas * profile.sigma_mm, b.height,
                                    b.offset_mm};
    const BoundaryEdit edit =
        make_boundary_edit(wb.doc(), derivatives(wb), emphasis, b.one_d ? BoundaryForm::OneD : BoundaryForm::TwoD);
    b.profile = edit.profile;
    if (!apply_edit(wb, edit.edit)) return false;
    set_status(wb, std::string("boundary TF applied to the ") + (b.one_d ? "1D opacity channel" : "2D paint layer") +
                       " (sigma " + number(profile.sigma_mm) + " mm)");
    return true;
  } catch (const Error& e) {
    set_status(wb, e.what(), true);
  } catch (const std::invalid_argument& e) {
    set_status(wb, std::string("boundaries: ") + e.what(), true);
  }
  return false;
}

void draw_boundary_panel(Workbench& wb) {
  BoundaryPanelState& b = wb.boundaries;
  ImGui::TextWrapped("Opacity where the data has boundaries (Kindlmann and Durkin 1998): each voxel's distance p from "
                     "the boundary it lies on, from the first and second derivatives along the gradient, emphasized by "
                     "a tent.");
  ImGui::PushItemWidth(frame_width_for("height", 170.f));
  float width = static_cast<float>(b.width_mm), height = static_cast<float>(b.height),
        offset = static_cast<float>(b.offset_mm);
  if (ImGui::SliderFloat("width", &width, 0.f, 20.f, b.width_mm > 0.0 ? "%.2f mm" : "2 sigma")) b.width_mm = width;
  record_item(wb, "boundary_width", ImGui::CalcItemWidth());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Base of the tent in mm; 0: twice the estimated sigma");
  if (ImGui::SliderFloat("height", &height, 0.01f, 1.f, "%.2f")) b.height = height;
  record_item(wb, "boundary_height", ImGui::CalcItemWidth());
  if (ImGui::SliderFloat("offset", &offset, -10.f, 10.f, "%.2f mm")) b.offset_mm = offset;
  record_item(wb, "boundary_offset", ImGui::CalcItemWidth());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("> 0: toward the higher values (inside a bright object), < 0: the lower");
  ImGui::PopItemWidth();
  checkbox_fitted("1D (the opacity channel)", "boundary_1d", &b.one_d);
  record_item(wb, "boundary_1d");
  if (ImGui::Button("Apply")) apply_boundaries(wb);
  record_item(wb, "boundary_apply");
  if (b.profile) {
    std::string values;
    for (double v : b.profile->boundary_values) values += (values.empty() ? "" : ", ") + number(v);
    ImGui::TextWrapped("sigma %.3g mm; boundary values: %s", b.profile->sigma_mm, values.empty() ? "none" : values.c_str());
  }
}

}  // namespace tfwb::app::gui
