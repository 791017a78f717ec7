#pragma once
// The VTK XML image data (.vti; docs/formats.md) reader: one point-data array of a
// vtkImageData file, chosen by ReadOptions::array, with its origin, spacing and direction.
// Throws tfwb::Error naming the file, the line and element, and what is wrong.
#include <string>

#include "classify/io/volume_readers.h"
#include "classify/volume.h"

namespace tfwb {

Volume read_vti(const std::string& path, const ReadOptions& options = {});

}  // namespace tfwb
