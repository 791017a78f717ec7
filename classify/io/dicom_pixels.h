#pragma once
// Decoding one DICOM image's pixels with GDCM, whatever its transfer syntax (uncompressed in any
// byte order, RLE, JPEG lossless, JPEG-LS, JPEG 2000: GDCM decodes them all into host order), into
// stored values: the BitsStored bits at HighBit, sign-extended when PixelRepresentation is 1,
// inverted for MONOCHROME1 so that higher values are brighter, as in MONOCHROME2.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>

#include "classify/io/dicom_series.h"
#include "classify/scalar_type.h"

namespace tfwb {

// The tfwb type that holds a file's stored values exactly (u8/i8, u16/i16, u32/i32 by BitsStored
// and PixelRepresentation). Throws Error naming the file for colour, floating or 64-bit pixels.
ScalarType dicom_stored_type(const DicomFileHeader& header);

// The smallest and largest stored value BitsStored can hold.
std::int64_t dicom_stored_min(const DicomFileHeader& header);
std::int64_t dicom_stored_max(const DicomFileHeader& header);

// Decodes the files into `out`, one after the other (out.size() / files.size() bytes each: rows x
// columns x frames values of dicom_stored_type, x fastest), calling progress(files done) on the
// way. GDCM reads and decodes them in contained children (classify/io/contained_process.h), a few
// at a time, so that a file GDCM aborts on is an Error naming it. Throws Error naming the file
// when GDCM cannot decode it (a corrupt stream, or it stopped on it) or the decoded image differs
// from what the header and the series say (size, bits).
void decode_dicom_pixels(std::span<const DicomFileHeader> files, std::span<std::byte> out,
                         const std::function<void(std::size_t)>& progress = {});

}  // namespace tfwb
