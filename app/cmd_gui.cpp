// tfwb gui: the interactive workbench (GLFW + Dear ImGui), or a script replayed in it.
#include <cstdlib>
#include <iostream>
#include <memory>

#include "app/commands.h"
#include "app/gui/workbench.h"
#include "app/volume_args.h"
#include "app/y_volume_args.h"
#include "classify/error.h"
#include "render/gl/gl_error.h"
#include "widgets/preset_json.h"

namespace tfwb::app {
namespace {

struct GuiArgs {
  VolumeArgs volume;
  YVolumeArgs y_volume;
  gui::WorkbenchOptions options;
};

constexpr const char* kNoWindowHint =
    "tfwb gui needs a display; for images without one use `tfwb render VOLUME [--preset P] -o out.png`";

int run_gui(GuiArgs& args) {
  // Bad input is reported first, with or without a display.
  std::optional<gui::Script> script;
  std::optional<Preset> preset;
  if (!args.options.script.empty()) script = gui::load_script(args.options.script);
  if (!args.options.preset.empty()) preset = load_preset(args.options.preset);
  const std::optional<ValueWindow> y_range = args.y_volume.preset_y_range(preset, args.options.preset);
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) {
    std::cerr << "tfwb gui: no display is available (neither DISPLAY nor WAYLAND_DISPLAY is set). " << kNoWindowHint
              << "\n";
    return 2;
  }
  args.options.volume = args.volume.spec;
  Volume volume = args.volume.load();
  std::shared_ptr<const Volume> y = args.y_volume.load(volume);
  gui::WorkbenchInput input{std::move(volume), std::move(y), args.y_volume.name(), y_range, std::move(preset),
                            std::move(script)};
  try {
    return gui::run_workbench(args.options, std::move(input));
  } catch (const GlError& e) {
    std::cerr << "tfwb gui: no window can be opened: " << e.what() << ". " << kNoWindowHint << "\n";
    return 2;
  }
}

}  // namespace

void add_gui_command(CLI::App& app) {
  auto args = std::make_shared<GuiArgs>();
  auto* cmd = app.add_subcommand("gui", "The interactive workbench: TF editors over the histograms, render view, probing");
  args->volume.add_to(*cmd, false);
  args->y_volume.add_to(*cmd);
  cmd->add_option("--preset", args->options.preset, "Start with this tfwb preset");
  cmd->add_option("--script", args->options.script,
                  "Replay a script of input and named actions (docs/gui.md), at a fixed window size");
  cmd->add_option("--screenshot", args->options.screenshot, "Write the window as PNG when the script ends, then quit")
      ->needs(cmd->get_option("--script"));
  cmd->add_option("--width", args->options.width, "Window width in pixels")->check(CLI::Range(640, 8192))->capture_default_str();
  cmd->add_option("--height", args->options.height, "Window height in pixels")->check(CLI::Range(480, 8192))->capture_default_str();
  cmd->callback([args] {
    const int status = run_gui(*args);
    if (status != 0) throw CLI::RuntimeError(status);
  });
}

}  // namespace tfwb::app
