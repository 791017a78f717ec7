#include "app/gui/autosave.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

#include "classify/error.h"
#include "classify/io/byte_io.h"

namespace tfwb::app::gui {
namespace {

struct Marker {
  long pid = 0;
  std::string volume;
};

std::optional<Marker> read_marker(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  Marker m;
  std::string word;
  while (in >> word) {
    if (word == "pid") in >> m.pid;
    else if (word == "volume") {
      in >> std::ws;
      std::getline(in, m.volume);
    }
  }
  return m;
}

bool process_alive(long pid) {
  if (pid <= 0) return false;
  if (::kill(static_cast<pid_t>(pid), 0) == 0) return true;
  return errno == EPERM;  // it exists but belongs to someone else
}

}  // namespace

std::filesystem::path default_state_dir() {
  if (const char* xdg = std::getenv("XDG_STATE_HOME"); xdg && *xdg && std::filesystem::path(xdg).is_absolute())
    return std::filesystem::path(xdg) / "tfwb";
  if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".local" / "state" / "tfwb";
  return {};
}

Autosave::Autosave(std::filesystem::path dir) : dir_(std::move(dir)) {}

Autosave::~Autosave() = default;

std::optional<RecoveredSession> Autosave::begin_session(const std::string& volume) {
  if (dir_.empty()) {
    message_ = "autosave is off: neither XDG_STATE_HOME nor HOME is set";
    return std::nullopt;
  }
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec) {
    message_ = "autosave is off: cannot create " + dir_.string() + ": " + ec.message();
    return std::nullopt;
  }
  std::optional<RecoveredSession> recovered;
  if (const auto marker = read_marker(marker_path())) {
    if (marker->pid != static_cast<long>(::getpid()) && process_alive(marker->pid)) {
      message_ = "autosave is off: another workbench session (process " + std::to_string(marker->pid) + ") uses " +
                 dir_.string();
      return std::nullopt;
    }
    if (std::filesystem::exists(autosave_path())) {
      try {
        recovered = RecoveredSession{load_preset(autosave_path()), marker->volume, autosave_path()};
        message_ = "restored the transfer function of a session that did not end cleanly (" + autosave_path().string() + ")";
      } catch (const Error& e) {
        message_ = std::string("the previous session's autosave cannot be restored: ") + e.what();
      }
    }
  }
  std::ostringstream text;
  text << "pid " << ::getpid() << "\nvolume " << volume << "\n";
  try {
    write_file_atomic(marker_path(), text.str());
  } catch (const Error& e) {
    message_ = std::string("autosave is off: ") + e.what();
    return recovered;
  }
  enabled_ = true;
  session_open_ = true;
  return recovered;
}

bool Autosave::save(const Preset& preset) {
  if (!enabled_) return false;
  try {
    save_preset(autosave_path(), preset);
    ++saves_;
    return true;
  } catch (const Error& e) {
    message_ = std::string("autosave failed: ") + e.what();
    return false;
  }
}

void Autosave::end_session() {
  if (!session_open_) return;
  std::error_code ec;
  std::filesystem::remove(marker_path(), ec);
  session_open_ = false;
}

}  // namespace tfwb::app::gui
