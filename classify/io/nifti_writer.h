#pragma once
// Writing a Volume as NIfTI-1: one file (magic "n+1", data from byte 352), gzip-compressed when the
// name ends in .nii.gz. The voxels keep their type and this machine's byte order; pixdim holds the
// spacing, scl_slope / scl_inter the value mapping, and the qform and sform (both code 1, scanner
// anatomical) the origin and axes, converted from the volume's space to NIfTI's RAS.
#include <string>

#include "classify/io/volume_writers.h"
#include "classify/volume.h"

namespace tfwb {

// Throws Error naming the file on failure (an axis longer than NIfTI-1's 32767 voxels, a
// compressed .nii, a file that cannot be written); an existing file is left untouched then.
void write_nifti(const Volume& volume, const std::string& path, const WriteOptions& options = {});

}  // namespace tfwb
