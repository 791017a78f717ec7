#pragma once
// Replays a parsed script (script.h) into the workbench, one ScriptFrame per frame: its named
// actions run through workbench_actions.h, its input replaces the window system's in ImGui's IO.
#include <imgui.h>

#include <string>
#include <vector>

#include "app/gui/script.h"
#include "app/gui/workbench.h"

namespace tfwb::app::gui {

class ScriptPlayer {
 public:
  explicit ScriptPlayer(Script script) : script_(std::move(script)) {}

  bool done() const { return next_ >= script_.frames.size(); }
  // Whether the frame begun last reads the render (screenshot, dump_state, probe, quit): the
  // view then waits for tables built in the background, so scripts give the same result on every
  // run.
  bool frame_reads_render() const { return reads_render_; }
  // After the platform backend's new frame and before ImGui::NewFrame: runs this frame's actions
  // and writes its input into ImGui's IO. Throws tfwb::Error naming the script line of an action
  // that fails (a file that cannot be read, classify_here without a probe, ...).
  void begin_frame(Workbench& wb);
  // After the frame is drawn, before the buffers swap: the screenshots this frame asked for.
  void end_frame(Workbench& wb);
  // Asks for a screenshot of the frame being drawn.
  void request_screenshot(std::string path) { screenshots_.push_back(std::move(path)); }

 private:
  void run(Workbench& wb, const ScriptAction& action);

  Script script_;
  std::size_t next_ = 0;
  bool reads_render_ = false;
  ScriptPoint last_point_;  // the pointer of the frame before and where it was resolved to
  ImVec2 last_mouse_;
  std::vector<std::string> screenshots_;
};

// The workbench's state as JSON text (what `dump_state` writes; docs/gui.md lists the members).
std::string state_json(Workbench& wb);
// The window as it is drawn now, as PNG (atomic). Throws tfwb::Error naming the file.
void write_screenshot(Workbench& wb, const std::string& path);

}  // namespace tfwb::app::gui
