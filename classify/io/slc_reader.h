#pragma once
// The VolVis SLC (.slc) reader: an ASCII header (magic 11111, dims, 8 bits per voxel, spacing,
// unit, origin, modification and compression codes), an RGB icon, then the slices, raw or
// run-length encoded as VTK's vtkSLCReader reads them (docs/formats.md). Throws tfwb::Error
// naming the file, the byte offset and, in the data, the slice.
#include <string>

#include "classify/volume.h"

namespace tfwb {

Volume read_slc(const std::string& path);

}  // namespace tfwb
