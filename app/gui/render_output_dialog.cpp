// The dialogs of File > Save render view image... and File > Turntable...: a path, the size
// (default: the view's), and for a turntable the frame count; while a turntable is written, its
// progress bar and a Cancel button (a cancelled or failed turntable leaves none of its files).
#include <imgui.h>

#include <algorithm>
#include <cstring>

#include "app/gui/fit_text.h"
#include "app/gui/panels.h"
#include "app/gui/workbench_actions.h"
#include "classify/error.h"

namespace tfwb::app::gui {
namespace {

const char* title(RenderOutputState::Kind kind) {
  return kind == RenderOutputState::Kind::Turntable ? "Turntable" : "Save render view image";
}

bool run(Workbench& wb) {
  RenderOutputState& d = wb.render_output;
  try {
    if (d.kind == RenderOutputState::Kind::Turntable) {
      start_turntable(wb, d.path, d.frames, d.width, d.height);
      d.started = true;
      return false;  // the dialog stays open with the progress bar
    }
    start_render_image(wb, d.path, d.width, d.height);
    d.started = true;
    return false;  // the dialog stays open until the image is written
  } catch (const Error& e) {
    d.error = e.what();
  }
  return false;
}

void draw_fields(RenderOutputState& d) {
  ImGui::SetNextItemWidth(-1.f);
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  ImGui::InputText("##path", d.path, sizeof d.path);
  text_wrapped_disabled(d.kind == RenderOutputState::Kind::Turntable
                            ? "frames_%03d.png (one PNG a frame) or a .avi, .mp4 or .mkv video"
                            : "a .png file");
  ImGui::SetNextItemWidth(120.f);
  ImGui::InputInt("width", &d.width);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(120.f);
  ImGui::InputInt("height", &d.height);
  d.width = std::clamp(d.width, 8, 8192);
  d.height = std::clamp(d.height, 8, 8192);
  if (d.kind == RenderOutputState::Kind::Turntable) {
    ImGui::SetNextItemWidth(120.f);
    ImGui::InputInt("frames", &d.frames);
    ImGui::SameLine();
    text_fitted("(360 / N degrees each)", ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    d.frames = std::clamp(d.frames, 1, 3600);
  }
}

}  // namespace

void open_render_output_dialog(Workbench& wb, RenderOutputState::Kind kind) {
  RenderOutputState& d = wb.render_output;
  d.kind = kind;
  d.just_opened = true;
  d.error.clear();
  d.width = std::max(8, static_cast<int>(wb.render_view_rect.width()));
  d.height = std::max(8, static_cast<int>(wb.render_view_rect.height()));
  const std::string path = wb.preset_name + (kind == RenderOutputState::Kind::Turntable ? "_%03d.png" : "_render.png");
  std::strncpy(d.path, path.c_str(), sizeof d.path - 1);
  d.path[sizeof d.path - 1] = '\0';
}

void update_render_output(Workbench& wb) {
  if (!wb.render_output.busy()) return;
  try {
    step_render_output(wb);  // the status bar says how far it is, or why it stopped
  } catch (const Error& e) {
    wb.render_output.error = e.what();
  }
}

void draw_render_output_dialog(Workbench& wb) {
  RenderOutputState& d = wb.render_output;
  if (d.kind == RenderOutputState::Kind::None) return;
  const char* name = title(d.kind);
  if (!begin_dialog(name, d.just_opened)) {
    d.kind = RenderOutputState::Kind::None;
    return;
  }
  const auto close = [&] {
    d.kind = RenderOutputState::Kind::None;
    ImGui::CloseCurrentPopup();
  };
  if (!d.saving.empty()) {
    text_fitted(d.saving);
    text_fitted("drawing the image at full quality...");
    if (ImGui::Button("Cancel")) {
      cancel_render_output(wb);  // nothing is written
      set_status(wb, "render view image cancelled: nothing was written");
      close();
    }
  } else if (d.running) {
    const Turntable& t = *d.running;
    text_fitted(t.output().path);
    const std::string progress = "frame " + std::to_string(t.frames_done()) + " of " + std::to_string(t.frame_count());
    ImGui::ProgressBar(static_cast<float>(t.frames_done()) / static_cast<float>(t.frame_count()), ImVec2(-1.f, 0.f),
                       progress.c_str());
    if (ImGui::Button("Cancel")) {
      cancel_render_output(wb);  // nothing of it is written
      set_status(wb, "turntable cancelled: nothing was written");
      close();
    }
  } else if (d.started && d.error.empty()) {
    d.started = false;  // the turntable is written (the status bar names its files)
    close();
  } else {
    d.started = false;
    draw_fields(d);
    if (!d.error.empty()) text_wrapped_coloured(ImVec4(1.f, 0.4f, 0.4f, 1.f), d.error);
    const bool turntable = d.kind == RenderOutputState::Kind::Turntable;
    if (ImGui::Button(turntable ? "Write" : "Save") && std::strlen(d.path) > 0 && run(wb)) close();
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape))) close();
  }
  check_panel_fits(wb, "render output dialog");
  ImGui::EndPopup();
}

}  // namespace tfwb::app::gui
