#pragma once
// Byte-level helpers shared by the loaders and writers: whole-file reads, zlib/gzip,
// byte order, and atomic writes (temporary file, then rename, so a failure never leaves a
// half-written file or destroys the old one).
#include <bit>
#include <cstddef>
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

// Inflates gzip or zlib data (auto-detected, concatenated gzip members allowed).
// `expected_size`, when non-zero, is the size the caller needs; inflating stops there.
// Throws Error(source, ...) on corrupt or truncated data.
std::vector<std::byte> inflate_bytes(std::span<const std::byte> compressed, const std::string& source,
                                     std::size_t expected_size = 0);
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
