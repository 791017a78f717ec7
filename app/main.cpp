// tfwb: the transfer-function workbench's command line. Glue only.
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "app/commands.h"
#include "classify/error.h"

int main(int argc, char** argv) {
  CLI::App app{"tfwb: transfer-function design workbench for direct volume rendering"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "tfwb 0.1.0");
  tfwb::app::add_info_command(app);
  tfwb::app::add_histogram_command(app);
  tfwb::app::add_boundaries_command(app);
  tfwb::app::add_gallery_command(app);
  tfwb::app::add_suggest_command(app);
  tfwb::app::add_convert_command(app);
  tfwb::app::add_render_command(app);
  tfwb::app::add_export_command(app);
  tfwb::app::add_preset_command(app);
  tfwb::app::add_preintegrate_command(app);
  tfwb::app::add_bench_command(app);
  tfwb::app::add_gui_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const tfwb::Error& e) {
    std::cerr << "tfwb: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "tfwb: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
