// Autosave and the session marker (autosave.h).
#include "app/gui/autosave.h"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>

#include "classify/error.h"
#include "classify/io/byte_io.h"

namespace tfwb::app::gui {
namespace {

// A session is identified by its process id, the boot it runs in and the process's start time,
// so that a marker left by a crash before a reboot (or by a process whose id was reused since) is
// not taken for a live session.
struct Marker {
  long pid = 0;
  std::string boot;                  // /proc/sys/kernel/random/boot_id; empty in older markers
  std::optional<std::uint64_t> start;  // the process's start time (clock ticks after boot)
  std::string volume;
};

std::optional<Marker> read_marker(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  Marker m;
  std::string word;
  while (in >> word) {
    if (word == "pid") in >> m.pid;
    else if (word == "boot") in >> m.boot;
    else if (word == "start") {
      std::uint64_t start = 0;
      if (in >> start) m.start = start;
    } else if (word == "volume") {
      in >> std::ws;
      std::getline(in, m.volume);
    }
  }
  return m;
}

std::string boot_id() {
  std::ifstream in("/proc/sys/kernel/random/boot_id");
  std::string id;
  in >> id;
  return id;
}

// Field 22 of /proc/PID/stat, counted after the command name's closing parenthesis (the name
// itself may hold blanks and parentheses).
std::optional<std::uint64_t> process_start(long pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto close = text.rfind(')');
  if (close == std::string::npos) return std::nullopt;
  std::istringstream fields(text.substr(close + 1));
  std::string field;
  for (int i = 3; i <= 22; ++i)
    if (!(fields >> field)) return std::nullopt;
  try {
    return std::stoull(field);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

bool process_alive(long pid) {
  if (pid <= 0) return false;
  if (::kill(static_cast<pid_t>(pid), 0) == 0) return true;
  return errno == EPERM;  // it exists but belongs to someone else
}

// The marker's session still runs: its process exists, in this boot, started when the marker says.
// A marker without a boot id (written by an older tfwb) can only be checked by its process id.
bool session_alive(const Marker& m) {
  if (!process_alive(m.pid)) return false;
  if (m.boot.empty()) return true;
  return m.boot == boot_id() && m.start && process_start(m.pid) == m.start;
}

// A free name beside the autosave for one that cannot be restored: autosave.unrestored.json, then
// autosave.unrestored-2.json ...
std::filesystem::path aside_path(const std::filesystem::path& dir) {
  std::error_code ec;
  for (int n = 1;; ++n) {
    const std::filesystem::path p =
        dir / (n == 1 ? std::string("autosave.unrestored.json") : "autosave.unrestored-" + std::to_string(n) + ".json");
    if (!std::filesystem::exists(p, ec)) return p;
  }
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
    if (marker->pid != static_cast<long>(::getpid()) && session_alive(*marker)) {
      message_ = "autosave is off: another workbench session (process " + std::to_string(marker->pid) + ") uses " +
                 dir_.string();
      return std::nullopt;
    }
    if (std::filesystem::exists(autosave_path())) {
      try {
        recovered = RecoveredSession{load_preset(autosave_path()), marker->volume, autosave_path()};
        message_ = "restored the transfer function of a session that did not end cleanly (" + autosave_path().string() + ")";
      } catch (const Error& e) {
        // Kept aside, never overwritten by this session's autosaves.
        const std::filesystem::path aside = aside_path(dir_);
        std::error_code rename_error;
        std::filesystem::rename(autosave_path(), aside, rename_error);
        message_ = std::string("the previous session's autosave cannot be restored: ") + e.what() +
                   (rename_error ? "; autosave is off, so that it is not overwritten"
                                 : "; it is kept as " + aside.string());
        if (rename_error) return std::nullopt;
      }
    }
  }
  std::ostringstream text;
  text << "pid " << ::getpid() << "\n";
  if (const std::string boot = boot_id(); !boot.empty()) text << "boot " << boot << "\n";
  if (const auto start = process_start(static_cast<long>(::getpid()))) text << "start " << *start << "\n";
  text << "volume " << volume << "\n";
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
