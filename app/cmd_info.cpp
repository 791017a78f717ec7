#include "app/commands.h"
#include "classify/error.h"
namespace tfwb::app {
void add_info_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("info", "Print dims, type, spacing, value range, memory size and g_max");
  cmd->callback([] { throw Error("", "", "info is not built yet"); });
}
}  // namespace tfwb::app
