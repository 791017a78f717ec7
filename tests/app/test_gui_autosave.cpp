// Autosave keeps work it cannot restore and knows a crashed session across reboots: an
// autosave that could not be restored (written by a newer preset version) was overwritten with
// "untitled" on the new session's first frame, without an edit; and a marker whose process id
// belonged to any live process (reused after a reboot: pid 1) switched recovery and autosave off.
// Now the unrestorable file is renamed aside and the message says where, an untouched session
// writes no autosave, and a session is identified by its process id, boot id and start time.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>

#include "support/gui_script.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

namespace fs = std::filesystem;

using tfwb::test::quoted;

// Runs the workbench in `dir` under Xvfb with its state folder inside `dir`.
test::CommandResult run_gui(const test::TempDir& dir, const std::string& script) {
  return test::run_gui_script(dir, "synthetic:phantom:16", script);
}

std::string this_boot() {
  std::ifstream in("/proc/sys/kernel/random/boot_id");
  std::string id;
  in >> id;
  return id;
}

}  // namespace

TEST(GuiAutosave, AnAutosaveThatCannotBeRestoredIsKeptAsideAndNeverOverwritten) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  test::TempDir dir;
  const fs::path state = dir / "state" / "tfwb";
  fs::create_directories(state);
  const std::string newer = R"({"format": "tfwb-preset", "version": 999, "document": {}})";
  test::write_text(state / "autosave.json", newer);
  test::write_text(state / "session.txt", "pid 0\nvolume synthetic:phantom:16\n");  // a crashed session
  auto r = run_gui(dir, "wait 3\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("cannot be restored"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("it is kept as " + (state / "autosave.unrestored.json").string()), std::string::npos) << r.output;
  EXPECT_EQ(test::read_text(state / "autosave.unrestored.json"), newer);
  EXPECT_FALSE(fs::exists(state / "autosave.json")) << "an untouched session writes no autosave";
  // An edited session autosaves beside it; the kept file stays as it was.
  r = run_gui(dir, "create_widget box 0.3 0.3\nwait 3\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(test::read_text(state / "autosave.json").find("\"box\""), std::string::npos);
  EXPECT_EQ(test::read_text(state / "autosave.unrestored.json"), newer);
}

TEST(GuiAutosave, AMarkerFromAnotherBootOrAReusedProcessIdIsACrashedSession) {
  if (!test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed";
  test::TempDir dir;
  const fs::path state = dir / "state" / "tfwb";
  // A session that autosaves a box and ends cleanly; its marker shows what a session writes.
  auto r = run_gui(dir, "create_widget box 0.3 0.3\nwait 3\nquit\n");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_TRUE(fs::exists(state / "autosave.json"));
  const std::string me = std::to_string(::getpid());
  std::ifstream stat("/proc/self/stat");
  std::string stat_text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  std::istringstream fields(stat_text.substr(stat_text.rfind(')') + 1));
  std::string start;
  for (int i = 3; i <= 22; ++i) fields >> start;

  struct Case {
    std::string marker;
    bool restored;
  };
  const Case cases[] = {
      {"pid 1\nboot 00000000-0000-0000-0000-000000000000\nstart 1\n", true},  // before a reboot: pid 1 lives now
      {"pid " + me + "\nboot " + this_boot() + "\nstart 1\n", true},          // this pid, but a process started later
      {"pid " + me + "\nboot " + this_boot() + "\nstart " + start + "\n", false},  // a live session: this test
  };
  for (const Case& c : cases) {
    test::write_text(state / "session.txt", c.marker + "volume synthetic:phantom:16\n");
    r = run_gui(dir, "wait 2\nquit\n");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(r.output.find("restored the transfer function") != std::string::npos, c.restored) << c.marker << r.output;
    EXPECT_EQ(r.output.find("another workbench session") != std::string::npos, !c.restored) << c.marker << r.output;
  }
}

}  // namespace tfwb
