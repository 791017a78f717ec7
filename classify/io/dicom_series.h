#pragma once
// Finding the DICOM series a user means: VOLUME may be a folder, one file of a series (the series
// is gathered from the file's folder), or a DICOMDIR (its image records). Files are read up to
// their pixel data with GDCM, grouped by SeriesInstanceUID (and SeriesNumber, which tells apart
// copies of one series stored under different numbers), and anything that is not a DICOM image
// (a DICOMDIR, a LICENSE) is skipped and said. No pixels are decoded here.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "classify/io/dicom_geometry.h"

namespace tfwb {

// What one file's header says, as far as reading the volume needs.
struct DicomFileHeader {
  std::string path;
  std::string name;  // the file name, for messages
  std::string series_uid;
  std::string series_number;  // as written, "" when absent
  std::string modality, description, rescale_type, photometric, transfer_syntax;
  std::size_t rows = 0, columns = 0, frames = 1, samples_per_pixel = 1;
  unsigned bits_allocated = 0, bits_stored = 0, high_bit = 0, pixel_representation = 0;
  std::optional<DicomSliceGeometry> geometry;  // absent without position, orientation or spacing
  double slope = 1.0, intercept = 0.0;
  std::optional<double> window_center, window_width;  // the first of the values given
  std::optional<double> padding_value;                // PixelPaddingValue
};

struct DicomSeries {
  std::string uid, number, modality, description;
  std::size_t rows = 0, columns = 0;
  std::vector<DicomFileHeader> files;
};

struct DicomScan {
  std::vector<DicomSeries> series;  // in the order of their series numbers, then UIDs
  std::vector<std::string> notes;   // files skipped, and why
};

// True for a folder, a file with the DICM preamble, or a file that starts like a raw DICOM
// dataset (no preamble: a group 0x0002 or 0x0008 tag, little-endian). Reads 132 bytes at most.
bool looks_like_dicom(const std::string& path);

// The series at `path`. Throws Error naming the path when it holds no DICOM image, or a file
// of it cannot be read; a file that is not DICOM is skipped with a note.
DicomScan scan_dicom(const std::string& path);

// The series `choice` names (a number from 1 as listed, or a UID); empty `choice` with one series:
// that one. Throws Error(source, ...) when there are several and no choice, listing them.
const DicomSeries& choose_series(const DicomScan& scan, const std::string& choice, const std::string& source);

// "1.2.840...: CT 'STD BRAIN 5MM', 512 x 512, 28 slices": one line per series, for messages
// and tfwb info.
std::string describe_series(const DicomSeries& series);

}  // namespace tfwb
