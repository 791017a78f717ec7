// File > Export for ParaView: the workbench's scene as `tfwb export paraview` writes it (the TF,
// window, render settings and lighting of the document; the view's camera and size), into a
// folder the user names (scene/paraview_export.h).
#include <algorithm>
#include <string>

#include "app/gui/workbench.h"
#include "app/gui/view_camera.h"
#include "app/gui/workbench_actions.h"
#include "scene/document_scene.h"
#include "scene/paraview_document_export.h"
#include "scene/render_lighting.h"

namespace tfwb::app::gui {

void export_paraview_folder(Workbench& wb, const std::filesystem::path& dir) {
  const RenderSettings& r = wb.doc().render;
  FrameSettings settings = frame_settings_for(r);
  apply_render_lighting(r, settings);
  settings.camera = oriented_camera(wb.view.camera, wb.analysis->volume().metadata());
  settings.width = std::max(8, static_cast<int>(wb.render_view_rect.width()));
  settings.height = std::max(8, static_cast<int>(wb.render_view_rect.height()));
  ParaViewExportInput input;
  input.volume_path = wb.options.volume.rfind("synthetic:", 0) == 0 ? "" : wb.options.volume;
  input.background = {float(r.background[0]), float(r.background[1]), float(r.background[2])};
  const ParaViewExportFiles files = export_document_for_paraview(dir, *wb.analysis, wb.doc(), settings, input).files;
  set_status(wb, "exported for ParaView: " + (dir / "render.py").string() + (files.writes_volume ? " and volume.vti" : "") +
                     (files.notes.empty() ? "" : " (" + std::to_string(files.notes.size()) + " notes in README.txt)"));
}

}  // namespace tfwb::app::gui
