#pragma once
// The MetaImage (MetaIO) text header of a .mhd or .mha file: "Key = Value" lines ending with
// ElementDataFile, and where the voxel data lives. Parsed and checked here; the reader
// (metaimage_reader.cpp) fetches and decodes the data.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "classify/volume.h"

namespace tfwb {

enum class MetaDataLayout {
  Local,    // ElementDataFile = LOCAL: data follows the header in the same file
  Single,   // ElementDataFile = name: one detached file
  List,     // ElementDataFile = LIST [ND]: the file names follow, one per line
  Pattern,  // ElementDataFile = name%03d.raw min max step: numbered files, one slice each
};

struct MetaImageHeader {
  Dims dims{1, 1, 1};
  ScalarType type = ScalarType::U8;
  Vec3d spacing_mm{1.0, 1.0, 1.0};
  Vec3d origin_mm{0.0, 0.0, 0.0};
  // TransformMatrix (or Rotation, Orientation): the unit world (LPS, as ITK takes it) direction
  // of each index axis; empty when the header has none.
  std::optional<std::array<Vec3d, 3>> axes;
  bool msb = false;         // ElementByteOrderMSB / BinaryDataByteOrderMSB
  bool binary = true;       // BinaryData = False: whitespace-separated numbers
  bool compressed = false;  // CompressedData = True: zlib stream(s)
  std::optional<std::size_t> compressed_size;  // CompressedDataSize (single data stream only)
  std::int64_t header_size = 0;  // HeaderSize: bytes to skip in each data file; -1: data is at the end
  std::optional<double> intensity_slope;   // ElementToIntensityFunctionSlope
  std::optional<double> intensity_offset;  // ElementToIntensityFunctionOffset

  MetaDataLayout layout = MetaDataLayout::Local;
  std::vector<std::string> data_files;  // as written (relative to the header's folder)
  std::vector<std::size_t> data_file_lines;  // header line of each name, for messages
  std::size_t voxels_per_file = 0;
  std::size_t data_start = 0;  // byte after the ElementDataFile line (where LOCAL data starts)
  std::size_t data_file_line = 0;
};

// Throws Error(source, "line N", ...) for malformed lines and numbers, wrong counts, unknown
// or unsupported values, missing required fields.
MetaImageHeader parse_metaimage_header(std::span<const std::byte> file, const std::string& source);

}  // namespace tfwb
