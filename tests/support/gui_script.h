#pragma once
// The real workbench under Xvfb, driven by a script: what the GUI tests share. Each run writes
// its script into `dir`, runs there with its own state folder (the autosave lives in
// dir/state) on an X screen of 1280x1024 (or `screen`, WIDTHxHEIGHTxDEPTH, for larger windows), and
// returns what tfwb printed (stdout and stderr).
#include <filesystem>
#include <string>

#include "support/test_support.h"

namespace tfwb::test {

inline bool have_xvfb() {
  return run_command("command -v Xvfb >/dev/null 2>&1 && command -v xdpyinfo >/dev/null 2>&1").exit_code == 0;
}

// The start of a command line that runs the rest under an X server of its own with a screen of
// `screen` (tests/support/with_xvfb.sh: a display Xvfb picks itself; xvfb-run -a raced when tests
// ran side by side and now and then failed in its clean-up).
inline std::string under_xvfb(const std::string& screen = "1280x1024x24") {
  return "TFWB_XVFB_SCREEN=" + screen + " sh " + test::quoted(std::filesystem::path(TFWB_SOURCE_DIR) / "tests/support/with_xvfb.sh");
}

// `tfwb gui GUI_ARGS --script script.txt`, GUI_ARGS the volume and any options ("synthetic:phantom:32").
inline CommandResult run_gui_script(const TempDir& dir, const std::string& gui_args, const std::string& script,
                                    const std::string& screen = "1280x1024x24") {
  write_text(dir / "script.txt", script);
  return run_command("cd " + quoted(dir.path()) + " && XDG_STATE_HOME=" + quoted(dir / "state") +
                     " " + under_xvfb(screen) + " " + tfwb_exe() + " gui " + gui_args +
                     " --script script.txt 2>&1");
}

}  // namespace tfwb::test
