#pragma once
// A command line that must fail cleanly: a non-zero exit, `message` in what it printed, and
// (when given) no file at `not_written`.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "support/test_support.h"

namespace tfwb::test {

inline void expect_refused(const std::string& command_line, const std::string& message,
                           const std::filesystem::path& not_written = {}) {
  const CommandResult r = run_command(command_line);
  EXPECT_NE(r.exit_code, 0) << command_line;
  EXPECT_NE(r.output.find(message), std::string::npos) << command_line << "\n" << r.output;
  if (!not_written.empty()) {
    EXPECT_FALSE(std::filesystem::exists(not_written)) << not_written;
  }
}

}  // namespace tfwb::test
