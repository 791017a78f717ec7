// MetaImage reader: .mha (ElementDataFile = LOCAL) and .mhd with detached data (one file, a
// LIST of files or a numbered file pattern), raw or zlib-compressed, binary or text.
#include <cmath>
#include <cstring>
#include <filesystem>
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

// Decodes one data file's block into `out`. `text_end` is where the header text ends in this
// file (LOCAL) or 0 (a detached file).
void read_block(std::span<const std::byte> file, std::size_t text_end, const std::string& source,
                const MetaImageHeader& h, bool only_block, std::span<std::byte> out) {
  const std::size_t size = file.size();
  std::size_t start = text_end;
  if (h.header_size > 0) {
    // MetaIO seeks to HeaderSize from the start of the file, also for LOCAL data.
    start = static_cast<std::size_t>(h.header_size);
    if (start < text_end)
      throw Error(source, "byte " + std::to_string(start),
                  "HeaderSize " + std::to_string(h.header_size) + " points into the header text, which ends at byte " +
                      std::to_string(text_end));
    if (start > size)
      throw Error(source, "", "HeaderSize " + std::to_string(h.header_size) + " is past the end of the file (" +
                                  std::to_string(size) + " bytes)");
  } else if (h.header_size == -1) {
    // The data is the last bytes of the file, whatever comes before it.
    if (size - text_end < out.size())
      throw Error(source, "", "data is short: DimSize and ElementType need " + std::to_string(out.size()) +
                                  " bytes, the file holds " + std::to_string(size - text_end) +
                                  (text_end ? " after the header" : ""));
    start = size - out.size();
  }
  const std::span<const std::byte> rest = file.subspan(start);

  if (h.compressed) {
    std::span<const std::byte> stream = rest;
    if (only_block && h.compressed_size) {
      if (*h.compressed_size > rest.size())
        throw Error(source, "byte " + std::to_string(start),
                    "CompressedDataSize is " + std::to_string(*h.compressed_size) + " but only " +
                        std::to_string(rest.size()) + " bytes follow the header");
      stream = rest.first(*h.compressed_size);
    }
    const auto inflated = inflate_bytes(stream, source, out.size());
    std::memcpy(out.data(), inflated.data(), out.size());
    return;
  }
  if (!h.binary) {
    decode_text(std::string_view(reinterpret_cast<const char*>(rest.data()), rest.size()), out, h.type, source, start);
    return;
  }
  if (rest.size() != out.size())
    throw Error(source, "byte " + std::to_string(start),
                std::string(rest.size() < out.size() ? "data is short" : "data is too long") +
                    ": DimSize and ElementType need " + std::to_string(out.size()) + " bytes, the file holds " +
                    std::to_string(rest.size()) + (start ? " after byte " + std::to_string(start) : std::string()) +
                    (rest.size() > out.size() ? " (HeaderSize = -1 reads the data from the end of a longer file)" : ""));
  std::memcpy(out.data(), rest.data(), out.size());
}

}  // namespace

Volume read_metaimage(const std::string& path) {
  const std::vector<std::byte> header_file = read_file_bytes(path);
  const MetaImageHeader h = parse_metaimage_header(header_file, path);

  Volume volume(h.dims, h.type, h.spacing_mm, h.origin_mm, path);
  const auto out = volume.mutable_bytes();
  const std::size_t block = h.voxels_per_file * scalar_size(h.type);

  if (h.layout == MetaDataLayout::Local) {
    read_block(header_file, h.data_start, path, h, true, out);
  } else {
    const bool only_block = h.data_files.size() == 1;
    for (std::size_t i = 0; i < h.data_files.size(); ++i) {
      const std::string file = data_path(path, h.data_files[i]);
      std::vector<std::byte> bytes;
      try {
        bytes = read_file_bytes(file);
      } catch (const Error& e) {
        throw Error(path, line_position(h.data_file_lines[i]),
                    "data file " + quote_token(h.data_files[i]) + " (" + file + "): " + e.message());
      }
      read_block(bytes, 0, file, h, only_block, out.subspan(i * block, block));
    }
  }

  if (h.binary && h.msb != (host_endian() == Endian::Big)) swap_byte_order(out, scalar_size(h.type));
  if (h.intensity_slope || h.intensity_offset)
    volume.set_value_mapping(h.intensity_slope.value_or(1.0), h.intensity_offset.value_or(0.0));
  return volume;
}

}  // namespace tfwb
