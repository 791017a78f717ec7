#pragma once
// A TF document's scene on a volume, written for ParaView (scene/paraview_export.h): the scene is
// prepared for what the export reads (the TF tables, and gradients with their g_max for shading
// and a 2D TF's gradient axis), whatever mode the frame draws. `tfwb export paraview` and the
// workbench's File > Export for ParaView both write through it.
#include <filesystem>

#include "classify/analysis/volume_analysis.h"
#include "scene/paraview_export.h"
#include "widgets/tf_document.h"

namespace tfwb {

struct ParaViewDocumentExport {
  ParaViewExportFiles files;
  bool tf_is_2d = false;
};

// `input`'s volume and window are the analysis' and the document's (set here); its path, array
// and background are the caller's. Throws tfwb::Error naming the folder or file.
ParaViewDocumentExport export_document_for_paraview(const std::filesystem::path& dir, VolumeAnalysis& analysis,
                                                    const TfDocument& document, const FrameSettings& settings,
                                                    ParaViewExportInput input, bool progress_lines = false);

}  // namespace tfwb
