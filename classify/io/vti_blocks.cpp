// The compressed blocks of VTK XML data: one function per vtkDataCompressor (zlib's compress2
// stream, LZ4's raw block, LZMA's xz stream), each inflating into exactly the block's declared
// size and refusing a block that holds more or less.
#include <lz4.h>
#include <lzma.h>
#include <zlib.h>

#include <climits>
#include <cstdint>

#include "classify/error.h"
#include "classify/io/vti_data.h"

namespace tfwb {
namespace {

[[noreturn]] void block_error(const std::string& file, const std::string& position, const char* compressor,
                              const std::string& what) {
  throw Error(file, position, std::string(compressor) + " block " + what);
}

void inflate_zlib(std::span<const std::byte> block, std::span<std::byte> out, const std::string& file,
                  const std::string& position) {
  if (block.size() > UINT_MAX || out.size() > UINT_MAX)
    block_error(file, position, "zlib", "is larger than 4 GiB, more than VTK writes");
  z_stream zs{};
  if (inflateInit(&zs) != Z_OK) block_error(file, position, "zlib", "cannot be inflated: zlib does not start");
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<std::byte*>(block.data()));
  zs.avail_in = static_cast<uInt>(block.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = static_cast<uInt>(out.size());
  int rc = inflate(&zs, Z_FINISH);
  std::string why = zs.msg ? zs.msg : "";
  const std::size_t produced = out.size() - zs.avail_out;
  if (rc != Z_STREAM_END && zs.avail_out == 0 && !(rc == Z_DATA_ERROR || rc == Z_MEM_ERROR)) {
    // The output is full but the stream goes on: is there more data, or only its end?
    Bytef probe = 0;
    zs.next_out = &probe;
    zs.avail_out = 1;
    rc = inflate(&zs, Z_FINISH);
    if (zs.avail_out == 0) {
      inflateEnd(&zs);
      block_error(file, position, "zlib",
                  "inflates to more than its declared " + std::to_string(out.size()) + " bytes");
    }
    why = zs.msg ? zs.msg : "";
  }
  inflateEnd(&zs);
  if (rc == Z_STREAM_END && produced == out.size()) return;
  if (rc == Z_STREAM_END)
    block_error(file, position, "zlib",
                "inflates to " + std::to_string(produced) + " bytes, not its declared " + std::to_string(out.size()));
  block_error(file, position, "zlib",
              "is corrupt (" + (why.empty() ? std::string("the stream ends before its end marker") : why) + ")");
}

void inflate_lz4(std::span<const std::byte> block, std::span<std::byte> out, const std::string& file,
                 const std::string& position) {
  if (block.size() > INT_MAX || out.size() > INT_MAX)
    block_error(file, position, "LZ4", "is larger than 2 GiB, more than LZ4 allows");
  const int n = LZ4_decompress_safe(reinterpret_cast<const char*>(block.data()), reinterpret_cast<char*>(out.data()),
                                    static_cast<int>(block.size()), static_cast<int>(out.size()));
  if (n < 0)
    block_error(file, position, "LZ4",
                "is corrupt or inflates to more than its declared " + std::to_string(out.size()) + " bytes");
  if (static_cast<std::size_t>(n) != out.size())
    block_error(file, position, "LZ4",
                "inflates to " + std::to_string(n) + " bytes, not its declared " + std::to_string(out.size()));
}

void inflate_lzma(std::span<const std::byte> block, std::span<std::byte> out, const std::string& file,
                  const std::string& position) {
  lzma_stream zs = LZMA_STREAM_INIT;
  if (lzma_stream_decoder(&zs, UINT64_MAX, 0) != LZMA_OK)
    block_error(file, position, "LZMA", "cannot be inflated: liblzma does not start");
  zs.next_in = reinterpret_cast<const std::uint8_t*>(block.data());
  zs.avail_in = block.size();
  zs.next_out = reinterpret_cast<std::uint8_t*>(out.data());
  zs.avail_out = out.size();
  lzma_ret rc = lzma_code(&zs, LZMA_FINISH);
  const std::size_t produced = out.size() - zs.avail_out;
  std::uint8_t probe = 0;
  if (rc == LZMA_OK && zs.avail_out == 0) {
    // The output is full but the stream goes on: is there more data, or only its end?
    zs.next_out = &probe;
    zs.avail_out = 1;
    rc = lzma_code(&zs, LZMA_FINISH);
    if (zs.avail_out == 0) {
      lzma_end(&zs);
      block_error(file, position, "LZMA",
                  "inflates to more than its declared " + std::to_string(out.size()) + " bytes");
    }
  }
  lzma_end(&zs);
  if (rc == LZMA_STREAM_END && produced == out.size()) return;
  if (rc == LZMA_STREAM_END)
    block_error(file, position, "LZMA",
                "inflates to " + std::to_string(produced) + " bytes, not its declared " + std::to_string(out.size()));
  block_error(file, position, "LZMA",
              rc == LZMA_BUF_ERROR ? "is truncated" : "is corrupt (liblzma error " + std::to_string(rc) + ")");
}

}  // namespace

std::uint64_t vti_block_max_inflated(VtiCompressor compressor, std::uint64_t compressed) {
  // deflate's longest match (258 bytes) in a 2-bit code is 1032:1; an LZ4 sequence adds at most
  // 255 bytes of match per byte; LZMA's adaptive range coder reaches about 7000:1 on zeros
  // (LZMA2 chunks of 2 MiB), bounded here at 2^15:1.
  const std::uint64_t ratio = compressor == VtiCompressor::ZLib  ? 1032
                              : compressor == VtiCompressor::LZ4  ? 256
                              : compressor == VtiCompressor::LZMA ? std::uint64_t(1) << 15
                                                                  : 1;
  return compressed > UINT64_MAX / ratio ? UINT64_MAX : compressed * ratio + 64;
}

void inflate_vti_block(VtiCompressor compressor, std::span<const std::byte> block, std::span<std::byte> out,
                       const std::string& file, const std::string& position) {
  switch (compressor) {
    case VtiCompressor::ZLib: return inflate_zlib(block, out, file, position);
    case VtiCompressor::LZ4: return inflate_lz4(block, out, file, position);
    case VtiCompressor::LZMA: return inflate_lzma(block, out, file, position);
    case VtiCompressor::None: break;
  }
  if (block.size() != out.size()) block_error(file, position, "uncompressed", "has the wrong size");
}

}  // namespace tfwb
