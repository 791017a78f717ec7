#pragma once
// The DICOM reader (GDCM): a folder, one file of a series, or a DICOMDIR becomes one volume in
// patient LPS space. Slices are ordered along their normal; the slice spacing comes from their
// positions; a tilted or unevenly spaced series is resampled onto a regular grid (and says so);
// rescale slope and intercept give real units (HU for CT) in a type that holds them exactly;
// MONOCHROME1 is inverted; the series' window centre/width becomes the suggested window.
// docs/formats.md ("DICOM") says what is read and how. Throws Error naming the file.
#include <string>

#include "classify/io/volume_readers.h"
#include "classify/volume.h"

namespace tfwb {

Volume read_dicom(const std::string& path, const ReadOptions& options);

}  // namespace tfwb
