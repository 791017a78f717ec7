// The preset dialogs: open, save as, and import a ParaView preset. A path field with the shipped
// presets (presets/) and the recent files to pick from; errors are shown in the dialog and
// nothing changes.
#include <imgui.h>

#include <algorithm>
#include <cstring>

#include "app/gui/fit_text.h"
#include "app/gui/panels.h"
#include "app/gui/workbench_actions.h"
#include "classify/error.h"

namespace tfwb::app::gui {
namespace {

const char* title(PresetDialogState::Kind kind) {
  switch (kind) {
    case PresetDialogState::Kind::Open: return "Open preset";
    case PresetDialogState::Kind::Save: return "Save preset as";
    case PresetDialogState::Kind::ImportParaview: return "Import ParaView preset";
    case PresetDialogState::Kind::ExportParaview: return "Export for ParaView (a folder)";
    case PresetDialogState::Kind::None: break;
  }
  return "Preset";
}

void set_path(PresetDialogState& d, const std::string& path) {
  std::strncpy(d.path, path.c_str(), sizeof d.path - 1);
  d.path[sizeof d.path - 1] = '\0';
}

bool run(Workbench& wb) {
  PresetDialogState& d = wb.dialog;
  try {
    switch (d.kind) {
      case PresetDialogState::Kind::Open: load_preset_file(wb, d.path); break;
      case PresetDialogState::Kind::Save: save_preset_file(wb, d.path); break;
      case PresetDialogState::Kind::ImportParaview: import_paraview_file(wb, d.path); break;
      case PresetDialogState::Kind::ExportParaview: export_paraview_folder(wb, d.path); break;
      case PresetDialogState::Kind::None: break;
    }
    return true;
  } catch (const Error& e) {
    d.error = e.what();
  } catch (const std::exception& e) {
    d.error = e.what();
  }
  return false;
}

}  // namespace

void open_preset_dialog(Workbench& wb, PresetDialogState::Kind kind) {
  wb.dialog.kind = kind;
  wb.dialog.just_opened = true;
  wb.dialog.error.clear();
  if (kind == PresetDialogState::Kind::Save && !wb.preset_path.empty()) set_path(wb.dialog, wb.preset_path);
  else if (kind == PresetDialogState::Kind::Save) set_path(wb.dialog, wb.preset_name + ".json");
  else if (kind == PresetDialogState::Kind::ExportParaview) set_path(wb.dialog, wb.preset_name + "_paraview");
}

bool begin_dialog(const char* name, bool& just_opened) {
  if (just_opened) {
    ImGui::OpenPopup(name);
    just_opened = false;
  }
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.4f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(std::min(640.f, display.x - 32.f), 0.f));
  return ImGui::BeginPopupModal(name, nullptr, ImGuiWindowFlags_AlwaysAutoResize);
}

void draw_preset_dialog(Workbench& wb) {
  PresetDialogState& d = wb.dialog;
  if (d.kind == PresetDialogState::Kind::None) return;
  const char* name = title(d.kind);
  if (!begin_dialog(name, d.just_opened)) {
    d.kind = PresetDialogState::Kind::None;
    return;
  }
  ImGui::SetNextItemWidth(-1.f);
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  const bool enter = ImGui::InputText("##path", d.path, sizeof d.path, ImGuiInputTextFlags_EnterReturnsTrue);
  if (d.kind == PresetDialogState::Kind::Open || d.kind == PresetDialogState::Kind::Save) {
    ImGui::TextDisabled("shipped presets:");
    for (const std::string& p : shipped_presets())
      if (selectable_fitted(p, "shipped", p == d.path)) set_path(d, p);
  }
  if (!wb.recent_presets.empty() && d.kind != PresetDialogState::Kind::ExportParaview) {
    ImGui::TextDisabled("recent:");
    for (const std::string& p : wb.recent_presets)
      if (selectable_fitted(p, "recent", p == d.path)) set_path(d, p);
  }
  if (!d.error.empty()) text_wrapped_coloured(ImVec4(1.f, 0.4f, 0.4f, 1.f), d.error);
  const char* verb = d.kind == PresetDialogState::Kind::Save             ? "Save"
                     : d.kind == PresetDialogState::Kind::Open           ? "Open"
                     : d.kind == PresetDialogState::Kind::ExportParaview ? "Export"
                                                                         : "Import";
  if ((ImGui::Button(verb) || enter) && std::strlen(d.path) > 0 && run(wb)) {
    d.kind = PresetDialogState::Kind::None;
    ImGui::CloseCurrentPopup();
  }
  ImGui::SameLine();
  if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) {
    d.kind = PresetDialogState::Kind::None;
    ImGui::CloseCurrentPopup();
  }
  check_panel_fits(wb, "preset dialog");
  ImGui::EndPopup();
}

}  // namespace tfwb::app::gui
