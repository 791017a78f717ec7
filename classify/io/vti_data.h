#pragma once
// Decoding one VTK XML DataArray's values (docs/formats.md, "VTK XML image data"): ascii text,
// inline base64 ("binary"), and appended raw or base64 data, each uncompressed or in
// compressed blocks (zlib, LZ4, LZMA), with a UInt32 or UInt64 size header, in either byte
// order. The caller gives the exact byte count the extent and type need; nothing larger is
// ever allocated, and every size the file declares is checked against it.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>

#include "classify/scalar_type.h"

namespace tfwb {

enum class VtiCompressor { None, ZLib, LZ4, LZMA };

// The VTKFile element's attributes that say how binary data is laid out.
struct VtiLayout {
  bool big_endian = false;      // byte_order="BigEndian"
  std::size_t header_size = 4;  // header_type: UInt32 (4) or UInt64 (8)
  VtiCompressor compressor = VtiCompressor::None;
};

// Where one array's data is, and how it is written.
struct VtiArrayData {
  enum class Format { Ascii, Binary, AppendedRaw, AppendedBase64 };
  Format format = Format::Ascii;
  // Ascii and Binary: the element's text. Appended: everything after the '_' marker.
  std::string_view text;
  std::size_t offset = 0;  // appended: the array's offset attribute
};

// Fills `out` (exactly the array's values, host byte order) from `data`. Throws Error(file,
// position, ...) saying what is wrong: sizes that disagree with `out`, truncated data, bad
// base64 or numbers, corrupt compressed blocks.
void decode_vti_array(const VtiLayout& layout, const VtiArrayData& data, ScalarType type, std::span<std::byte> out,
                      const std::string& file, const std::string& position);

// Inflates one compressed block into exactly `out`; throws Error when the block is corrupt or
// inflates to more or fewer bytes than out holds.
void inflate_vti_block(VtiCompressor compressor, std::span<const std::byte> block, std::span<std::byte> out,
                       const std::string& file, const std::string& position);

}  // namespace tfwb
