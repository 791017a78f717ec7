#pragma once
// Decoding one VTK XML DataArray's values (docs/formats.md, "VTK XML image data"): ascii text,
// inline base64 ("binary"), and appended raw or base64 data, each uncompressed or in
// compressed blocks (zlib, LZ4, LZMA), with a UInt32 or UInt64 size header, in either byte
// order. The caller gives the exact byte count the extent and type need; nothing larger is
// ever allocated, and every size the file declares is checked against it.
#include <cstddef>
#include <cstdint>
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

// Checks, before anything is allocated for the values, that `data` can hold `bytes` bytes of
// them: ascii text holds that many numbers; the size header declares them and the data is long
// enough; the compression header declares them, the blocks are there, and none would have to
// inflate by more than its compressor can (vti_block_max_inflated). A small file that declares a
// huge extent is refused here, with the message decode_vti_array would give.
void check_vti_array_size(const VtiLayout& layout, const VtiArrayData& data, ScalarType type, std::size_t bytes,
                          const std::string& file, const std::string& position);

// The most bytes `compressed` bytes of the compressor's block can inflate to (zlib's deflate
// at most 1032:1, LZ4 255:1, LZMA about 7000:1 measured on zeros; each bound with room to spare).
std::uint64_t vti_block_max_inflated(VtiCompressor compressor, std::uint64_t compressed);

// Inflates one compressed block into exactly `out`; throws Error when the block is corrupt or
// inflates to more or fewer bytes than out holds.
void inflate_vti_block(VtiCompressor compressor, std::span<const std::byte> block, std::span<std::byte> out,
                       const std::string& file, const std::string& position);

}  // namespace tfwb
