#pragma once
// Byte-level helpers shared by the loaders and writers: whole-file reads, zlib/gzip,
// byte order, and atomic writes (temporary file, then rename, so a failure never leaves a
// half-written file or destroys the old one).
#include <bit>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

namespace tfwb {

enum class Endian { Little, Big };
constexpr Endian host_endian() {
  return std::endian::native == std::endian::little ? Endian::Little : Endian::Big;
}

// Throws Error(path, ...) unless `path` names a regular file (or a link to one): missing, a
// folder, or a FIFO, socket or device, whose reads could block forever or never end. `context`
// follows the sentence (", named by h.nhdr").
void require_regular_file(const std::filesystem::path& path, const std::string& context = "");

// Throws Error(path, ...) when the file is missing, not a regular file or unreadable.
std::vector<std::byte> read_file_bytes(const std::filesystem::path& path);

// Inflating gzip or zlib data (auto-detected, concatenated gzip members allowed) straight into
// the volume's storage, bounded by what the header declares: the first `skip` bytes of the
// decompressed stream are passed over, and inflating stops once `out` is full, so a stream holding
// more than the header declares costs no more than the declared bytes (the rest is ignored, as
// the formats' own readers ignore it). Both return the decompressed bytes seen: skip + out.size()
// when the stream held enough, fewer when it ended first (the caller says "data too short").
// Throw Error(source, ...) on corrupt data.
std::uint64_t inflate_into(std::span<const std::byte> compressed, std::uint64_t skip, std::span<std::byte> out,
                           const std::string& source);
// The last out.size() bytes of the whole stream (NRRD's "byte skip: -1"), in one pass through a
// ring in `out`: memory stays the declared size however long the stream is.
std::uint64_t inflate_tail(std::span<const std::byte> compressed, std::span<std::byte> out, const std::string& source);
// The most that `compressed_bytes` of deflate data can inflate to (zlib's FAQ: 1032:1), so that a
// header declaring more than its compressed data can hold is refused before anything is allocated.
std::uint64_t max_inflated_bytes(std::uint64_t compressed_bytes);

// Deflates into a gzip stream (level 6).
std::vector<std::byte> gzip_bytes(std::span<const std::byte> data);

// Reverses the byte order of each element_size-byte element in place.
void swap_byte_order(std::span<std::byte> data, std::size_t element_size);

// Writes `data` to `path` through a temporary file in the same folder and a rename.
// Throws Error(path, ...) and leaves any existing file untouched on failure.
void write_file_atomic(const std::filesystem::path& path, std::span<const std::byte> data);
void write_file_atomic(const std::filesystem::path& path, const std::string& text);

// An output a command is about to write, and the option that named it ("-o", "--csv").
struct OutputPath {
  std::string option;
  std::filesystem::path path;
};
// Checks every output of a command before it writes any: a name is given, it is not a folder,
// its folder exists and can be written, and no two outputs are the same file. Throws Error naming
// the file and the option, so that a command with several outputs fails before touching one.
void check_output_paths(const std::vector<OutputPath>& outputs);

}  // namespace tfwb
