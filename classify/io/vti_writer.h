#pragma once
// Writing a Volume as VTK XML image data (.vti), which ParaView and VTK's
// vtkXMLImageDataReader read: one point-data array "scalars", appended raw data with a UInt64
// size header, little-endian, zlib-compressed blocks when asked; Origin, Spacing and the
// Direction of metadata().axes. VTK has no rescale field, so a volume whose value mapping is
// not the identity is written as its data values (Float32 when every value is exact in it,
// else Float64).
#include <string>

#include "classify/io/volume_writers.h"
#include "classify/volume.h"

namespace tfwb {

// Atomic (a temporary file beside it, then a rename): throws Error naming the file on failure
// and leaves an existing file untouched.
void write_vti(const Volume& volume, const std::string& path, const WriteOptions& options = {});

}  // namespace tfwb
