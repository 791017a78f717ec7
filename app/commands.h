#pragma once
// Each `tfwb` subcommand registers itself on the top-level CLI11 app.
#include <CLI/CLI.hpp>

namespace tfwb::app {

void add_info_command(CLI::App& app);
void add_histogram_command(CLI::App& app);
void add_boundaries_command(CLI::App& app);
void add_gallery_command(CLI::App& app);
void add_suggest_command(CLI::App& app);
void add_convert_command(CLI::App& app);
void add_export_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_preset_command(CLI::App& app);
void add_preintegrate_command(CLI::App& app);
void add_bench_command(CLI::App& app);
// `tfwb bench preint`, a subcommand of `bench`.
void add_bench_preint_command(CLI::App& bench);
// `tfwb bench gallery`, a subcommand of `bench`.
void add_bench_gallery_command(CLI::App& bench);
void add_gui_command(CLI::App& app);

}  // namespace tfwb::app
