// MetaImage reader: .mha (ElementDataFile = LOCAL) and .mhd with detached data (one file, a
// LIST of files or a numbered file pattern), raw or zlib-compressed, binary or text.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/metaimage_header.h"
#include "classify/io/metaimage_reader.h"
#include "classify/io/text_parse.h"

namespace tfwb {
namespace {

std::string data_path(const std::string& header_path, const std::string& name) {
  const std::filesystem::path p(name);
  if (p.is_absolute()) return name;
  return (std::filesystem::path(header_path).parent_path() / p).string();
}

// BinaryData = False: whitespace-separated numbers, converted to the element type. Integers
// must be whole and in range.
void decode_text(std::string_view text, std::span<std::byte> out, ScalarType type, const std::string& source,
                 std::size_t start) {
  visit_scalar(type, [&](auto tag) {
    using T = decltype(tag);
    const std::size_t count = out.size() / sizeof(T);
    std::size_t n = 0;
    for (std::string_view word : split_words(text)) {
      const std::string at = "byte " + std::to_string(start + static_cast<std::size_t>(word.data() - text.data()));
      if (n == count)
        throw Error(source, at,
                    "text data holds more than the " + std::to_string(count) + " values DimSize needs");
      const auto v = parse_double(word);
      bool ok = v.has_value();
      // A finite value beyond the type's range would become infinity (1e39 as MET_FLOAT): refused,
      // as the NRRD reader refuses it; infinities and NaN written as such are kept.
      if (ok && std::is_floating_point_v<T> && std::isfinite(*v) &&
          std::fabs(*v) > static_cast<double>(std::numeric_limits<T>::max()))
        throw Error(source, at,
                    "text value " + std::to_string(n) + " " + quote_token(word) + " is beyond the range of " +
                        std::string(scalar_name(type)) + " (it would become infinite)");
      if (ok && !std::is_floating_point_v<T>)
        ok = std::isfinite(*v) && *v == std::floor(*v) && *v >= static_cast<double>(std::numeric_limits<T>::lowest()) &&
             *v <= static_cast<double>(std::numeric_limits<T>::max());
      if (!ok)
        throw Error(source, at,
                    "text value " + std::to_string(n) + " " + quote_token(word) + " is not a valid " +
                        std::string(scalar_name(type)));
      const T value = static_cast<T>(*v);
      std::memcpy(out.data() + n * sizeof(T), &value, sizeof(T));
      ++n;
    }
    if (n != count)
      throw Error(source, "byte " + std::to_string(start),
                  "text data holds " + std::to_string(n) + " values but DimSize needs " + std::to_string(count));
  });
}

// Where a data file's block starts: after the header text (LOCAL) or at 0, moved by HeaderSize.
std::size_t block_start(std::uint64_t size, std::size_t text_end, const std::string& source, const MetaImageHeader& h,
                        std::size_t block_bytes) {
  if (h.header_size > 0) {
    // MetaIO seeks to HeaderSize from the start of the file, also for LOCAL data.
    const std::size_t start = static_cast<std::size_t>(h.header_size);
    if (start < text_end)
      throw Error(source, "byte " + std::to_string(start),
                  "HeaderSize " + std::to_string(h.header_size) + " points into the header text, which ends at byte " +
                      std::to_string(text_end));
    if (start > size)
      throw Error(source, "", "HeaderSize " + std::to_string(h.header_size) + " is past the end of the file (" +
                                  std::to_string(size) + " bytes)");
    return start;
  }
  if (h.header_size == -1) {
    // The data is the last bytes of the file, whatever comes before it.
    if (size - text_end < block_bytes)
      throw Error(source, "", "data is short: DimSize and ElementType need " + std::to_string(block_bytes) +
                                  " bytes, the file holds " + std::to_string(size - text_end) +
                                  (text_end ? " after the header" : ""));
    return static_cast<std::size_t>(size - block_bytes);
  }
  return text_end;
}

// The bytes of zlib data in a block of `rest` bytes from `start`: CompressedDataSize when it applies.
std::uint64_t stream_size(std::uint64_t rest, std::size_t start, const std::string& source, const MetaImageHeader& h,
                          bool only_block) {
  if (!only_block || !h.compressed_size) return rest;
  if (*h.compressed_size > rest)
    throw Error(source, "byte " + std::to_string(start),
                "CompressedDataSize is " + std::to_string(*h.compressed_size) + " but only " + std::to_string(rest) +
                    " bytes follow the header");
  return *h.compressed_size;
}

[[noreturn]] void wrong_binary_length(std::uint64_t rest, std::size_t start, const std::string& source,
                                      std::size_t block_bytes) {
  throw Error(source, "byte " + std::to_string(start),
              std::string(rest < block_bytes ? "data is short" : "data is too long") +
                  ": DimSize and ElementType need " + std::to_string(block_bytes) + " bytes, the file holds " +
                  std::to_string(rest) + (start ? " after byte " + std::to_string(start) : std::string()) +
                  (rest > block_bytes ? " (HeaderSize = -1 reads the data from the end of a longer file)" : ""));
}

// Decodes one data file's block into `out`. `text_end` is where the header text ends in this
// file (LOCAL) or 0 (a detached file).
void read_block(std::span<const std::byte> file, std::size_t text_end, const std::string& source,
                const MetaImageHeader& h, bool only_block, std::span<std::byte> out) {
  const std::size_t start = block_start(file.size(), text_end, source, h, out.size());
  const std::span<const std::byte> rest = file.subspan(start);
  if (h.compressed) {
    // Inflating stops once the block is full: zlib data beyond it are not read, as MetaIO does.
    const std::span<const std::byte> stream =
        rest.first(static_cast<std::size_t>(stream_size(rest.size(), start, source, h, only_block)));
    const std::uint64_t seen = inflate_into(stream, 0, out, source);
    if (seen < out.size())
      throw Error(source, "byte " + std::to_string(start),
                  "data is short: DimSize and ElementType need " + std::to_string(out.size()) +
                      " bytes, the compressed data hold " + std::to_string(seen));
    return;
  }
  if (!h.binary) {
    decode_text(std::string_view(reinterpret_cast<const char*>(rest.data()), rest.size()), out, h.type, source, start);
    return;
  }
  if (rest.size() != out.size()) wrong_binary_length(rest.size(), start, source, out.size());
  std::memcpy(out.data(), rest.data(), out.size());
}

// Before the volume is allocated: a block of `size` bytes must be able to hold what DimSize and
// ElementType need (binary: exactly; zlib: within deflate's 1032:1; text: a byte per value), so
// that a small file declaring gigabytes costs nothing. `read` reads the file, only when needed.
void check_block(std::uint64_t size, std::size_t text_end, const std::string& source, const MetaImageHeader& h,
                 bool only_block, std::size_t block_bytes, const std::function<std::vector<std::byte>()>& read) {
  const std::size_t start = block_start(size, text_end, source, h, block_bytes);
  const std::uint64_t rest = size - start;
  if (h.compressed) {
    const std::uint64_t stream = stream_size(rest, start, source, h, only_block);
    if (max_inflated_bytes(stream) < block_bytes)
      throw Error(source, "byte " + std::to_string(start),
                  "data is short: DimSize and ElementType need " + std::to_string(block_bytes) + " bytes, but " +
                      std::to_string(stream) + " bytes of zlib data can hold at most " +
                      std::to_string(max_inflated_bytes(stream)) + " (deflate's limit is 1032:1)");
  } else if (h.binary) {
    if (rest != block_bytes) wrong_binary_length(rest, start, source, block_bytes);
  } else if (rest < block_bytes / scalar_size(h.type)) {
    // Certainly short (each value takes a byte at least): count the values for the message.
    const std::vector<std::byte> file = read();
    const std::string_view text(reinterpret_cast<const char*>(file.data()) + start, file.size() - start);
    throw Error(source, "byte " + std::to_string(start),
                "text data holds " + std::to_string(split_words(text).size()) + " values but DimSize needs " +
                    std::to_string(block_bytes / scalar_size(h.type)));
  }
}

std::vector<std::byte> read_data_file(const std::string& path, const MetaImageHeader& h, std::size_t i) {
  const std::string file = data_path(path, h.data_files[i]);
  try {
    return read_file_bytes(file);
  } catch (const Error& e) {
    throw Error(path, line_position(h.data_file_lines[i]),
                "data file " + quote_token(h.data_files[i]) + " (" + file + "): " + e.message());
  }
}

std::uint64_t data_file_size(const std::string& path, const MetaImageHeader& h, std::size_t i) {
  const std::string file = data_path(path, h.data_files[i]);
  std::error_code ec;
  try {
    require_regular_file(file);
  } catch (const Error& e) {
    throw Error(path, line_position(h.data_file_lines[i]),
                "data file " + quote_token(h.data_files[i]) + " (" + file + "): " + e.message());
  }
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  return ec ? 0 : size;
}

}  // namespace

Volume read_metaimage(const std::string& path) {
  const std::vector<std::byte> header_file = read_file_bytes(path);
  const MetaImageHeader h = parse_metaimage_header(header_file, path);
  const std::size_t block = h.voxels_per_file * scalar_size(h.type);
  const bool only_block = h.layout == MetaDataLayout::Local || h.data_files.size() == 1;

  if (h.layout == MetaDataLayout::Local) {
    check_block(header_file.size(), h.data_start, path, h, true, h.dims[0] * h.dims[1] * h.dims[2] * scalar_size(h.type),
                [&] { return header_file; });
  } else {
    for (std::size_t i = 0; i < h.data_files.size(); ++i)
      check_block(data_file_size(path, h, i), 0, data_path(path, h.data_files[i]), h, only_block, block,
                  [&] { return read_data_file(path, h, i); });
  }

  Volume volume(h.dims, h.type, h.spacing_mm, h.origin_mm, path);
  const auto out = volume.mutable_bytes();
  if (h.layout == MetaDataLayout::Local) {
    read_block(header_file, h.data_start, path, h, true, out);
  } else {
    for (std::size_t i = 0; i < h.data_files.size(); ++i)
      read_block(read_data_file(path, h, i), 0, data_path(path, h.data_files[i]), h, only_block,
                 out.subspan(i * block, block));
  }

  if (h.binary && h.msb != (host_endian() == Endian::Big)) swap_byte_order(out, scalar_size(h.type));
  if (h.intensity_slope || h.intensity_offset)
    volume.set_value_mapping(h.intensity_slope.value_or(1.0), h.intensity_offset.value_or(0.0));
  if (h.axes) {
    volume.mutable_metadata().space = "LPS";
    volume.mutable_metadata().axes = *h.axes;
  }
  return volume;
}

}  // namespace tfwb
