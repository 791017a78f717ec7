#pragma once
// `tfwb export paraview`: a scene as a ParaView 5.11 script (pvbatch or pvpython, one rank or
// many under MPI) that draws it with ParaView's volume representation, plus a README saying how
// to run it and what does not carry over (docs/paraview.md). The script reads the volume (the
// original file where ParaView reads it, else a .vti written beside it), maps the 1D TF onto
// ParaView's colour and opacity functions in data units (opacity per ScalarOpacityUnitDistance =
// l0), a 2D TF onto TransferFunction2D boxes over (value, gradient magnitude), sets shading,
// light, camera, size and background as tfwb's frame has them, saves the image and prints each
// rank and the number of ranks.
#include <filesystem>
#include <string>
#include <vector>

#include "classify/volume.h"
#include "render/frame_settings.h"
#include "render/image/image.h"
#include "render/slicer/scene_data.h"

namespace tfwb {

struct ParaViewExportInput {
  const Volume* volume = nullptr;    // as read (data values, spacing)
  std::string volume_path;           // the file it was read from ("" for synthetic volumes)
  std::string array;                 // the point-data array to draw ("" = the file's first)
  ValueWindow window{};              // s in [0, 1] over these data values
  Rgbf background{};                 // the image's background (the script also saves it transparent)
};

struct ParaViewExportFiles {
  std::string render_py;
  std::string readme;
  bool writes_volume = false;  // the volume goes into DIR as volume.vti (ParaView cannot read the original)
  std::vector<std::string> notes;  // what was approximated or left out
};

// Whether ParaView 5.11 reads `path` by itself, as tfwb reads it (no plugin, no orientation
// applied that tfwb's index-space rendering does not apply): .vti, .nrrd, .nhdr, .vtk, .mhd, .mha.
bool paraview_reads_as_is(const std::string& path);

// The script and README for the scene. `scene` is prepared for `settings`.
ParaViewExportFiles paraview_export_files(const ParaViewExportInput& input, const SceneData& scene,
                                          const FrameSettings& settings);

// Writes render.py, README.txt and (when needed) volume.vti into `dir` (created when missing),
// each atomically. Throws tfwb::Error naming the folder or file.
ParaViewExportFiles write_paraview_export(const std::filesystem::path& dir, const ParaViewExportInput& input,
                                          const SceneData& scene, const FrameSettings& settings);

}  // namespace tfwb
