#pragma once
// The legacy VTK (.vtk) reader: STRUCTURED_POINTS with POINT_DATA, ASCII or BINARY (big-endian),
// one SCALARS, COLOR_SCALARS or FIELD array chosen by ReadOptions::array (default: the first
// SCALARS or COLOR_SCALARS, VTK's active scalars, else the first FIELD array). docs/formats.md describes what it reads and refuses. Throws tfwb::Error naming
// the file, the line or byte, and what is wrong.
#include <string>

#include "classify/io/volume_readers.h"
#include "classify/volume.h"

namespace tfwb {

Volume read_vtk_legacy(const std::string& path, const ReadOptions& options);

}  // namespace tfwb
