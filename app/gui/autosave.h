#pragma once
// Autosave: the TF document a session edits is written to the user's state folder
// ($XDG_STATE_HOME/tfwb, default ~/.local/state/tfwb) whenever it changed, atomically, as a
// tfwb preset (autosave.json). A session marker (session.txt: the process id, the boot id and the
// process's start time, and the volume) exists while a session runs and is removed when it ends
// cleanly, so the next start knows when the previous session crashed (also across a reboot or a
// reused process id) and restores its autosave. An autosave that cannot be restored is renamed
// aside (autosave.unrestored.json) and said where, so that no work is ever lost.
#include <filesystem>
#include <optional>
#include <string>

#include "widgets/preset_json.h"

namespace tfwb::app::gui {

// $XDG_STATE_HOME/tfwb when XDG_STATE_HOME is set (and absolute), else $HOME/.local/state/tfwb;
// empty when neither can be found.
std::filesystem::path default_state_dir();

struct RecoveredSession {
  Preset preset;
  std::string volume;  // the volume the crashed session had open
  std::filesystem::path path;
};

class Autosave {
 public:
  explicit Autosave(std::filesystem::path dir);
  ~Autosave();
  Autosave(const Autosave&) = delete;
  Autosave& operator=(const Autosave&) = delete;

  // Starts this session: returns the previous session's autosave when that session did not end
  // cleanly, then writes this session's marker. When another live session holds the folder,
  // this one neither restores nor autosaves (enabled() is false). Problems (a folder that cannot
  // be made, an unreadable autosave) are reported in message() and never stop the workbench.
  std::optional<RecoveredSession> begin_session(const std::string& volume);
  // Writes the preset atomically; false (and message()) when it could not.
  bool save(const Preset& preset);
  // The clean end: removes the marker. The destructor does not, so a crash leaves it behind.
  void end_session();

  bool enabled() const { return enabled_; }
  const std::filesystem::path& dir() const { return dir_; }
  std::filesystem::path autosave_path() const { return dir_ / "autosave.json"; }
  std::filesystem::path marker_path() const { return dir_ / "session.txt"; }
  const std::string& message() const { return message_; }
  int saves() const { return saves_; }

 private:
  std::filesystem::path dir_;
  bool enabled_ = false;
  bool session_open_ = false;
  std::string message_;
  int saves_ = 0;
};

}  // namespace tfwb::app::gui
