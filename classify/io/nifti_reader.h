#pragma once
// The NIfTI-1 (.nii, .hdr/.img, optionally gzipped; docs/formats.md) reader. Throws tfwb::Error naming the file, the place in it and what is wrong.
#include <string>

#include "classify/volume.h"

namespace tfwb {

Volume read_nifti(const std::string& path);

}  // namespace tfwb
