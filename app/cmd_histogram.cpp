#include "app/commands.h"
#include "classify/error.h"
namespace tfwb::app {
void add_histogram_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("histogram", "Write the 1D or 2D histogram as an image (and CSV)");
  cmd->callback([] { throw Error("", "", "histogram is not built yet"); });
}
}  // namespace tfwb::app
