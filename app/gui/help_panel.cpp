// Keyboard shortcuts and mouse use: handled here and listed in the help panel from one table.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <span>
#include <string>
#include <utility>

#include "app/gui/fit_text.h"
#include "app/gui/fit_text.h"
#include "app/gui/panels.h"
#include "app/gui/workbench_actions.h"

namespace tfwb::app::gui {
namespace {

struct Shortcut {
  const char* keys;
  const char* what;
};

constexpr Shortcut kKeys[] = {
    {"Ctrl+Z", "undo"},
    {"Ctrl+Shift+Z, Ctrl+Y", "redo"},
    {"Delete, Backspace", "delete the selected widget (or 1D control point)"},
    {"Ctrl+O", "open a preset"},
    {"Ctrl+Shift+O", "open another volume (or drop a file or folder on the window)"},
    {"Ctrl+S", "save the preset (Ctrl+Shift+S: save as)"},
    {"Ctrl+I", "import a ParaView preset"},
    {"R", "reset the view"},
    {"Home", "show the whole TF domain in both editors (undo their zoom and pan)"},
    {"C", "classify here: a widget on the probed feature (moves the selected 2D widget)"},
    {"P (hold)", "probe the ray under the pointer in the render view"},
    // (here: the number keys of the 2D tools, tool_keys_row)
    {"Escape", "back to the select tool"},
    {"F1", "this help"},
    {"Ctrl+Q", "quit"},
};

constexpr std::size_t kToolKeysRow = 10;  // where the number keys' row goes in kKeys

constexpr Shortcut kMouse[] = {
    {"render view: left drag", "orbit"},
    {"render view: middle or Shift+left drag", "pan"},
    {"render view: wheel", "zoom"},
    {"render view: click", "probe the ray through that pixel"},
    {"2D editor, select tool: drag", "move a widget (body) or reshape it (handles)"},
    {"2D editor, shape tool: click or drag", "create that shape (dragging sizes it)"},
    {"2D editor, brush: drag", "paint into the TF domain (erase: tick erase)"},
    {"1D editor: click / drag", "add / move a control point of the chosen channel, or drag a 1D widget"},
    {"1D editor: right click", "remove a control point"},
    {"editors: right click a widget", "raise, lower, move onto the probed feature, delete"},
    {"editors: wheel", "zoom about the pointer (2D: Ctrl+wheel s only, Shift+wheel g only; 1D: s)"},
    {"editors: middle drag, right drag off widgets", "pan the zoomed view"},
    {"editors: middle double click", "show the whole domain again"},
};

bool pressed(int key) { return ImGui::IsKeyPressed(key, false); }

// "1 2 3 ..." and "2D tools: select, Gaussian, ...": the number keys, from the tools.
Shortcut tool_keys_row() {
  static const std::pair<std::string, std::string> row = [] {
    std::string keys, what = "2D tools:";
    for (const auto& [digit, tool] : tool_keys()) {
      // Piece by piece: GCC 12 warns falsely (-Wrestrict) on a literal + a temporary string.
      if (!keys.empty()) keys += ' ';
      keys += std::to_string(digit);
      what += what.back() == ':' ? " " : ", ";
      what += tool_label(tool);
    }
    return std::pair{keys, what};
  }();
  return {row.first.c_str(), row.second.c_str()};
}

}  // namespace

void draw_help(Workbench& wb) {
  if (!wb.show_help) return;
  // As high as its rows, at most the window's height less a margin (it scrolls then); the keys'
  // column as wide as its longest entry, what they do wrapped in the rest.
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const float width = std::min(680.f, display.x - 32.f);
  ImGui::SetNextWindowPos(ImVec2(display.x * 0.5f, display.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0.f), ImVec2(width, display.y - 32.f));
  if (ImGui::Begin("Help: keys and mouse", &wb.show_help, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_AlwaysAutoResize)) {
    if (ImGui::BeginTable("keys", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_SizingStretchProp)) {
      const Shortcut tools[] = {tool_keys_row()};
      const std::span<const Shortcut> keys(kKeys);
      const std::span<const Shortcut> tables[] = {keys.first(kToolKeysRow), std::span<const Shortcut>(tools),
                                                  keys.subspan(kToolKeysRow), std::span<const Shortcut>(kMouse)};
      float keys_w = 0.f;
      for (const auto& table : tables)
        for (const Shortcut& s : table) keys_w = std::max(keys_w, ImGui::CalcTextSize(s.keys).x);
      ImGui::TableSetupColumn("keys", ImGuiTableColumnFlags_WidthFixed, std::min(keys_w, 0.45f * width));
      ImGui::TableSetupColumn("what", ImGuiTableColumnFlags_WidthStretch);
      for (const auto& table : tables)
        for (const Shortcut& s : table) {
          ImGui::TableNextRow();
          ImGui::TableSetColumnIndex(0);
          ImGui::TextWrapped("%s", s.keys);
          ImGui::TableSetColumnIndex(1);
          ImGui::TextWrapped("%s", s.what);
        }
      ImGui::EndTable();
    }
    text_wrapped_disabled("Scripts (tfwb gui --script FILE) and every panel: docs/gui.md");
    check_panel_fits(wb, "help window");
  }
  ImGui::End();
}

void handle_shortcuts(Workbench& wb) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || wb.dialog.kind != PresetDialogState::Kind::None || wb.open_volume.dialog_open) return;
  if (ImGui::IsAnyMouseDown()) return;  // not in the middle of a drag
  const bool ctrl = io.KeyCtrl, shift = io.KeyShift;
  if (ctrl) {
    if (pressed(GLFW_KEY_Z) && shift) redo(wb);
    else if (pressed(GLFW_KEY_Z)) undo(wb);
    else if (pressed(GLFW_KEY_Y)) redo(wb);
    else if (pressed(GLFW_KEY_O) && shift) open_volume_dialog(wb);
    else if (pressed(GLFW_KEY_O)) open_preset_dialog(wb, PresetDialogState::Kind::Open);
    else if (pressed(GLFW_KEY_S) && (shift || wb.preset_path.empty())) open_preset_dialog(wb, PresetDialogState::Kind::Save);
    else if (pressed(GLFW_KEY_S)) {
      try {
        save_preset_file(wb, wb.preset_path);
      } catch (const std::exception& e) {
        set_status(wb, e.what(), true);
      }
    } else if (pressed(GLFW_KEY_I)) open_preset_dialog(wb, PresetDialogState::Kind::ImportParaview);
    else if (pressed(GLFW_KEY_Q)) wb.quit = true;
    return;
  }
  if (pressed(GLFW_KEY_DELETE) || pressed(GLFW_KEY_BACKSPACE)) {
    if (!wb.doc().selection.empty()) delete_selection(wb);
    else if (wb.selected_point && apply_edit(wb, RemoveControlPoint{wb.channel, *wb.selected_point})) wb.selected_point.reset();
  }
  if (pressed(GLFW_KEY_R)) reset_view(wb);
  if (pressed(GLFW_KEY_HOME)) wb.view_2d = wb.view_1d = DomainView{};
  if (pressed(GLFW_KEY_C)) classify_here(wb);
  if (pressed(GLFW_KEY_F1)) wb.show_help = !wb.show_help;
  if (pressed(GLFW_KEY_ESCAPE)) wb.tool = select_tool();
  for (const auto& [digit, tool] : tool_keys())
    if (pressed(GLFW_KEY_0 + digit)) wb.tool = tool;
}

}  // namespace tfwb::app::gui
