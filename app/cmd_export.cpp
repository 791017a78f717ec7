// tfwb export paraview: a preset's scene as a ParaView 5.11 script (render.py for pvbatch, one
// rank or many) and README.txt, with the camera, size, background and shading of tfwb render.
#include <iostream>
#include <memory>
#include <set>
#include <string>

#include "app/camera_args.h"
#include "app/cli_parse.h"
#include "app/commands.h"
#include "app/lighting_args.h"
#include "app/volume_args.h"
#include "classify/analysis/volume_analysis.h"
#include "classify/error.h"
#include "scene/document_scene.h"
#include "scene/paraview_document_export.h"
#include "scene/render_lighting.h"
#include "widgets/preset_json.h"

namespace tfwb::app {
namespace {

struct ExportArgs {
  VolumeArgs volume;
  std::string preset;
  bool shade = false;
  bool surface_scalar = true;
  CameraArgs camera;
  std::string background;  // "" = the preset's
  std::string output;
  LightingArgs lighting;
  std::set<std::string> given;
};

void run_export_paraview(const ExportArgs& a) {
  const Preset preset = load_preset(a.preset);
  const RenderSettings& r = preset.document.render;
  FrameSettings settings = frame_settings_for(r);
  settings.shading = a.given.count("--shade") > 0 ? a.shade : r.shading;
  settings.surface_scalar = a.given.count("--surface-scalar") > 0 ? a.surface_scalar : r.surface_scalar;
  apply_render_lighting(r, settings);
  apply_lighting_args(a.lighting, settings);
  apply_camera_args(a.camera, settings);  // as tfwb render sets its camera
  const Rgbf background = a.background.empty() ? Rgbf{float(r.background[0]), float(r.background[1]), float(r.background[2])}
                                               : parse_background(a.background);

  VolumeAnalysis analysis(a.volume.load());
  if (const std::string note = apply_volume_orientation(a.camera, analysis.volume(), settings); !note.empty())
    std::cerr << "tfwb: note: " << note << "\n";
  ParaViewExportInput input;
  input.volume_path = a.volume.spec.rfind("synthetic:", 0) == 0 ? "" : a.volume.spec;
  input.array = a.volume.array;
  input.background = background;
  const ParaViewDocumentExport exported =
      export_document_for_paraview(a.output, analysis, preset.document, settings, input, /*progress_lines=*/true);
  const ParaViewExportFiles& files = exported.files;
  std::cout << "wrote " << a.output << "/render.py and README.txt" << (files.writes_volume ? " and volume.vti" : "")
            << ": " << settings.width << "x" << settings.height << (exported.tf_is_2d ? ", 2D TF" : ", 1D TF")
            << (settings.shading ? ", shaded" : "") << "\n";
  for (const std::string& note : files.notes) std::cerr << "tfwb: note: " << note << "\n";
  std::cout << "run: pvbatch " << a.output << "/render.py, or mpiexec -n N pvbatch " << a.output << "/render.py\n";
}

}  // namespace

void add_export_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("export", "Export a scene for another renderer");
  cmd->require_subcommand(1);
  auto args = std::make_shared<ExportArgs>();
  auto* pv = cmd->add_subcommand("paraview", "A ParaView 5.11 script (pvbatch, MPI ranks) drawing the preset's scene");
  args->volume.add_to(*pv, true);
  pv->add_option("--preset", args->preset, "A tfwb preset: its TF, value window and render settings")->required();
  pv->add_flag("--shade,!--no-shade", args->shade, "Shading (default: the preset's)");
  pv->add_flag("--surface-scalar,!--no-surface-scalar", args->surface_scalar, "Noted only: ParaView has no surface scalar");
  add_camera_options(*pv, args->camera,
                     "Axis view looking along +x -x +y -y +z -z of the volume's world space, or an anatomical view: "
                     "anterior posterior left right superior inferior");
  pv->add_option("--background", args->background, "Background colour r,g,b in [0, 1] (default: the preset's)");
  add_lighting_options(*pv, args->lighting);
  pv->add_option("-o,--output", args->output, "Folder for render.py and README.txt (created when missing)")->required();
  pv->callback([args, pv] {
    note_given_lighting_options(*pv, args->lighting);
    for (const char* option : {"--shade", "--surface-scalar"})
      if (pv->count(option) > 0) args->given.insert(option);
    run_export_paraview(*args);
  });
}

}  // namespace tfwb::app
