#pragma once
// Shared helpers for tfwb's tests: where the real data lives, temporary folders, running the CLI.
#include <filesystem>
#include <optional>
#include <string>

namespace tfwb::test {

// ../shared/data (or $TFWB_DATA_DIR); empty when it does not exist.
std::filesystem::path shared_data_dir();

// A fresh, empty folder under the system temp dir, removed when the object goes away.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

struct CommandResult {
  int exit_code = -1;
  std::string output;  // stdout and stderr together
};
// Runs a shell command line and captures its output.
CommandResult run_command(const std::string& command_line);
// "tfwb render synthetic:sphere:32 ARGS 2>&1": a small render on the command line.
std::string render_cmd(const std::string& args);
// Path of the built tfwb executable, and of teem's unu ("" when not installed).
std::string tfwb_exe();
std::string teem_unu();

// The whole file, byte for byte ("" when it cannot be read).
std::string read_text(const std::filesystem::path& path);
// Writes `text` as the whole file, byte for byte.
void write_text(const std::filesystem::path& path, const std::string& text);
// `path` in single quotes, for a shell command line.
std::string quoted(const std::filesystem::path& path);

// The number after `label` in `text` (like "RMSE 1.2e-4," in a command's report), if any.
std::optional<double> number_after(const std::string& text, const std::string& label);

}  // namespace tfwb::test

// Skips the current test when the shared data folder is absent.
#define TFWB_REQUIRE_SHARED_DATA()                                                              \
  do {                                                                                          \
    if (::tfwb::test::shared_data_dir().empty())                                                \
      GTEST_SKIP() << "../shared/data not found: the real-volume tests need it (set TFWB_DATA_DIR)"; \
  } while (0)
