#include "scene/paraview_document_export.h"

#include "scene/document_scene.h"

namespace tfwb {

ParaViewDocumentExport export_document_for_paraview(const std::filesystem::path& dir, VolumeAnalysis& analysis,
                                                    const TfDocument& document, const FrameSettings& settings,
                                                    ParaViewExportInput input, bool progress_lines) {
  DocumentScene scene(analysis, progress_lines);  // CPU gradients (the default): the export reads g_max
  scene.set_document(document);
  FrameSettings needs = settings;
  needs.mode = RenderMode::Post;  // the TF tables and gradients only, whatever the frame draws
  needs.shading = settings.shading || scene.tf_is_2d();
  const SceneData& data = scene.prepare(needs);
  input.volume = &analysis.volume();
  input.window = scene.window();
  return {write_paraview_export(dir, input, data, settings), scene.tf_is_2d()};
}

}  // namespace tfwb
