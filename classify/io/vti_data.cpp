// A VTK XML DataArray's bytes: a source that hands out the next n bytes (raw appended bytes in
// place, or base64 decoded as VTK's reader decodes it), the size header that comes first, and
// the uncompressed or block-compressed values after it; ascii values parsed strictly.
#include "classify/io/vti_data.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>
#include <vector>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/text_parse.h"

namespace tfwb {
namespace {

// The 6-bit value of each base64 digit; -1 for every other byte.
constexpr std::array<std::int8_t, 256> kBase64Values = [] {
  std::array<std::int8_t, 256> values{};
  values.fill(-1);
  const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  for (int i = 0; i < 64; ++i) values[static_cast<unsigned char>(digits[i])] = static_cast<std::int8_t>(i);
  return values;
}();

int base64_value(char c) { return kBase64Values[static_cast<unsigned char>(c)]; }

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// The next bytes of an array's data. VTK base64-encodes the size header and the data either as
// one stream or as two (the header padded with '=' on its own); decoding quad after quad, where
// a padded quad gives fewer bytes and the next quad starts afresh, reads both alike.
class ByteSource {
 public:
  ByteSource(std::span<const std::byte> raw, const std::string& file, const std::string& position)
      : raw_(raw), file_(file), position_(position) {}
  ByteSource(std::string_view base64, const std::string& file, const std::string& position)
      : base64_(base64), is_base64_(true), file_(file), position_(position) {}

  // The next n bytes; `what` names them for the message when the data ends first.
  std::span<const std::byte> take(std::size_t n, const std::string& what) {
    if (!is_base64_) {
      if (n > raw_.size() - used_) truncated(n, raw_.size() - used_, what);
      const auto out = raw_.subspan(used_, n);
      used_ += n;
      return out;
    }
    // At most 3 bytes for every 4 characters left: checked before anything is allocated.
    if (n / 3 > (base64_.size() - pos_) / 4 + 1) truncated(n, bytes_left(), what);
    buffer_.resize(n);
    std::size_t got = 0;
    while (got < n) {
      if (pending_at_ == pending_count_) {
        got += decode_run(std::span(buffer_).subspan(got));
        if (got == n) break;
        if (!decode_quad()) truncated(n, got, what);
      }
      buffer_[got++] = pending_[pending_at_++];
    }
    return buffer_;
  }

  // Passes over the next n bytes without decoding them, with take's message when they are not
  // there (for base64, the digits left say how many bytes at most; padding only makes fewer).
  void skip(std::size_t n, const std::string& what) {
    if (!skip_left_) skip_left_ = is_base64_ ? bytes_left() : raw_.size() - used_;
    if (n > *skip_left_) truncated(n, *skip_left_, what);
    *skip_left_ -= n;
  }

 private:
  [[noreturn]] void truncated(std::size_t needed, std::size_t left, const std::string& what) const {
    throw Error(file_, position_,
                "data ends early: " + std::to_string(needed) + " bytes are needed for " + what + " but only " +
                    std::to_string(left) + " are left" + (is_base64_ ? " (after base64 decoding)" : ""));
  }
  // The bytes the rest of the base64 text holds (for the message only: it reads the rest).
  std::size_t bytes_left() const {
    std::size_t digits = 0;
    for (std::size_t i = pos_; i < base64_.size(); ++i) digits += base64_value(base64_[i]) >= 0;
    return pending_count_ - pending_at_ + digits * 3 / 4;
  }
  // Decodes whole groups of four base64 digits straight into `out` while they last (no white
  // space, no padding), up to out's size rounded down to 3 bytes; returns the bytes decoded.
  std::size_t decode_run(std::span<std::byte> out) {
    std::size_t got = 0;
    const char* text = base64_.data();
    while (got + 3 <= out.size() && pos_ + 4 <= base64_.size()) {
      const int a = base64_value(text[pos_]), b = base64_value(text[pos_ + 1]), c = base64_value(text[pos_ + 2]),
                d = base64_value(text[pos_ + 3]);
      if ((a | b | c | d) < 0) break;
      const auto bits = (std::uint32_t(a) << 18) | (std::uint32_t(b) << 12) | (std::uint32_t(c) << 6) | std::uint32_t(d);
      out[got] = std::byte(bits >> 16);
      out[got + 1] = std::byte((bits >> 8) & 0xff);
      out[got + 2] = std::byte(bits & 0xff);
      got += 3;
      pos_ += 4;
    }
    return got;
  }
  // Decodes the next quad into pending_; false at the end of the text.
  bool decode_quad() {
    int values[4];
    int count = 0, padding = 0;
    while (count < 4) {
      while (pos_ < base64_.size() && is_space(base64_[pos_])) ++pos_;
      if (pos_ == base64_.size()) {
        if (count == 0) return false;
        throw Error(file_, position_, "base64 data ends inside a group of four characters");
      }
      const char c = base64_[pos_];
      const int v = base64_value(c);
      if (v < 0 && !(c == '=' && count >= 2))
        throw Error(file_, position_,
                    "base64 data holds " + quote_token(std::string_view(&c, 1)) + " at character " +
                        std::to_string(pos_) + ", which is not base64");
      if (v >= 0 && padding > 0) throw Error(file_, position_, "base64 data goes on inside a padded group");
      padding += v < 0;
      values[count++] = v < 0 ? 0 : v;
      ++pos_;
    }
    const std::uint32_t bits = (std::uint32_t(values[0]) << 18) | (std::uint32_t(values[1]) << 12) |
                               (std::uint32_t(values[2]) << 6) | std::uint32_t(values[3]);
    pending_[0] = std::byte(bits >> 16);
    pending_[1] = std::byte((bits >> 8) & 0xff);
    pending_[2] = std::byte(bits & 0xff);
    pending_count_ = 3 - static_cast<std::size_t>(padding);
    pending_at_ = 0;
    return true;
  }

  std::span<const std::byte> raw_;
  std::size_t used_ = 0;
  std::string_view base64_;
  bool is_base64_ = false;
  std::size_t pos_ = 0;
  std::byte pending_[3]{};
  std::size_t pending_count_ = 0, pending_at_ = 0;
  std::vector<std::byte> buffer_;
  std::optional<std::size_t> skip_left_;
  const std::string& file_;
  const std::string& position_;
};

std::uint64_t header_word(std::span<const std::byte> bytes, std::size_t i, const VtiLayout& layout) {
  std::byte word[8];
  std::memcpy(word, bytes.data() + i * layout.header_size, layout.header_size);
  if (layout.big_endian != (host_endian() == Endian::Big))
    swap_byte_order({word, layout.header_size}, layout.header_size);
  if (layout.header_size == 4) {
    std::uint32_t v;
    std::memcpy(&v, word, 4);
    return v;
  }
  std::uint64_t v;
  std::memcpy(&v, word, 8);
  return v;
}

// The uncompressed data's size header, checked against the bytes the extent and type need.
void read_size_header(ByteSource& source, const VtiLayout& layout, std::size_t needed, const std::string& file,
                      const std::string& position) {
  const std::uint64_t size = header_word(source.take(layout.header_size, "the size header"), 0, layout);
  if (size != needed)
    throw Error(file, position,
                "data size header says " + std::to_string(size) + " bytes but the extent and type need " +
                    std::to_string(needed));
}

void read_uncompressed(ByteSource& source, const VtiLayout& layout, std::span<std::byte> out, const std::string& file,
                       const std::string& position) {
  read_size_header(source, layout, out.size(), file, position);
  const auto bytes = source.take(out.size(), "the data");
  if (!out.empty()) std::memcpy(out.data(), bytes.data(), out.size());
}

// [nblocks, blocksize, lastblocksize, compressed size of each block], checked against the bytes
// the extent and type need.
struct CompressionHeader {
  std::uint64_t block_size = 0, last_size = 0;
  std::vector<std::uint64_t> sizes;  // compressed, one per block
  std::size_t inflated(std::size_t i) const {
    return static_cast<std::size_t>(i + 1 == sizes.size() && last_size ? last_size : block_size);
  }
  static std::string name(std::size_t i, std::size_t blocks) {
    return "block " + std::to_string(i + 1) + " of " + std::to_string(blocks);
  }
};

CompressionHeader read_compression_header(ByteSource& source, const VtiLayout& layout, std::size_t needed,
                                          const std::string& file, const std::string& position) {
  const std::size_t h = layout.header_size;
  const auto head = source.take(3 * h, "the compression header");
  const std::uint64_t blocks = header_word(head, 0, layout);
  CompressionHeader header{header_word(head, 1, layout), header_word(head, 2, layout), {}};
  const std::uint64_t block_size = header.block_size, last_size = header.last_size;
  if (blocks == 0 ? needed != 0
                  : block_size == 0 || last_size > block_size || blocks - 1 > needed / block_size ||
                        (blocks - 1) * block_size + (last_size ? last_size : block_size) != needed)
    throw Error(file, position,
                "the compression header (" + std::to_string(blocks) + " blocks of " + std::to_string(block_size) +
                    " bytes, the last " + std::to_string(last_size) + ") does not give the " +
                    std::to_string(needed) + " bytes the extent and type need");
  const auto sizes_bytes = source.take(blocks * h, "the compressed block sizes");
  header.sizes.resize(blocks);
  for (std::size_t i = 0; i < blocks; ++i) {
    header.sizes[i] = header_word(sizes_bytes, i, layout);
    if (header.sizes[i] > std::numeric_limits<std::size_t>::max() / 2)
      throw Error(file, position,
                  CompressionHeader::name(i, blocks) + " declares an impossible compressed size " +
                      std::to_string(header.sizes[i]));
  }
  return header;
}

void read_compressed(ByteSource& source, const VtiLayout& layout, std::span<std::byte> out, const std::string& file,
                     const std::string& position) {
  const CompressionHeader header = read_compression_header(source, layout, out.size(), file, position);
  std::size_t at = 0;
  for (std::size_t i = 0; i < header.sizes.size(); ++i) {
    const std::string block = CompressionHeader::name(i, header.sizes.size());
    const auto compressed = source.take(header.sizes[i], block);
    inflate_vti_block(layout.compressor, compressed, out.subspan(at, header.inflated(i)), file,
                      position + ", " + block);
    at += header.inflated(i);
  }
}

// The blocks are there and none inflates by more than its compressor can; nothing is inflated.
void check_compressed(ByteSource& source, const VtiLayout& layout, std::size_t needed, const std::string& file,
                      const std::string& position) {
  const CompressionHeader header = read_compression_header(source, layout, needed, file, position);
  for (std::size_t i = 0; i < header.sizes.size(); ++i) {
    const std::string block = CompressionHeader::name(i, header.sizes.size());
    source.skip(header.sizes[i], block);
    if (header.inflated(i) > vti_block_max_inflated(layout.compressor, header.sizes[i]))
      throw Error(file, position + ", " + block,
                  "declares " + std::to_string(header.inflated(i)) + " bytes from a compressed block of " +
                      std::to_string(header.sizes[i]) + ", more than its compressor can inflate to");
  }
}

// How many whitespace-separated words the text holds.
std::size_t word_count(std::string_view text) {
  std::size_t words = 0;
  for (std::size_t i = 0; i < text.size(); ++i) words += !is_space(text[i]) && (i == 0 || is_space(text[i - 1]));
  return words;
}

// format="ascii": whitespace-separated numbers, as many as the extent needs, each valid for the type.
void read_ascii(std::string_view text, ScalarType type, std::span<std::byte> out, const std::string& file,
                const std::string& position) {
  visit_scalar(type, [&](auto tag) {
    using T = decltype(tag);
    const std::size_t count = out.size() / sizeof(T);
    std::size_t n = 0, i = 0;
    while (true) {
      while (i < text.size() && is_space(text[i])) ++i;
      if (i == text.size()) break;
      const std::size_t start = i;
      while (i < text.size() && !is_space(text[i])) ++i;
      const std::string_view word = text.substr(start, i - start);
      if (n == count)
        throw Error(file, position,
                    "ascii data holds more than the " + std::to_string(count) + " values the extent needs");
      const auto v = parse_double(word);
      bool ok = v.has_value();
      if (ok && !std::is_floating_point_v<T>)
        ok = std::isfinite(*v) && *v == std::floor(*v) && *v >= static_cast<double>(std::numeric_limits<T>::lowest()) &&
             *v <= static_cast<double>(std::numeric_limits<T>::max());
      if (!ok)
        throw Error(file, position,
                    "ascii value " + std::to_string(n) + " " + quote_token(word) + " is not a valid " +
                        std::string(scalar_name(type)));
      const T value = static_cast<T>(*v);
      std::memcpy(out.data() + n * sizeof(T), &value, sizeof(T));
      ++n;
    }
    if (n != count)
      throw Error(file, position,
                  "ascii data holds " + std::to_string(n) + " values but the extent needs " + std::to_string(count));
  });
}

// The data's bytes after the appended offset, as raw bytes or base64 text.
ByteSource byte_source(const VtiArrayData& data, const std::string& file, const std::string& position) {
  using Format = VtiArrayData::Format;
  std::string_view text = data.text;
  if (data.format != Format::Binary) {
    if (data.offset > text.size())
      throw Error(file, position,
                  "offset " + std::to_string(data.offset) + " is beyond the appended data, which holds " +
                      std::to_string(text.size()) + (data.format == Format::AppendedRaw ? " bytes" : " characters"));
    text.remove_prefix(data.offset);
  }
  return data.format == Format::AppendedRaw
             ? ByteSource(std::as_bytes(std::span(text.data(), text.size())), file, position)
             : ByteSource(text, file, position);
}

}  // namespace

void check_vti_array_size(const VtiLayout& layout, const VtiArrayData& data, ScalarType type, std::size_t bytes,
                          const std::string& file, const std::string& position) {
  const std::size_t count = bytes / scalar_size(type);
  if (data.format == VtiArrayData::Format::Ascii) {
    // Too many values is read_ascii's to say, at the first one too many.
    if (const std::size_t n = word_count(data.text); n < count)
      throw Error(file, position,
                  "ascii data holds " + std::to_string(n) + " values but the extent needs " + std::to_string(count));
    return;
  }
  ByteSource source = byte_source(data, file, position);
  if (layout.compressor != VtiCompressor::None) return check_compressed(source, layout, bytes, file, position);
  read_size_header(source, layout, bytes, file, position);
  source.skip(bytes, "the data");
}

void decode_vti_array(const VtiLayout& layout, const VtiArrayData& data, ScalarType type, std::span<std::byte> out,
                      const std::string& file, const std::string& position) {
  if (data.format == VtiArrayData::Format::Ascii) return read_ascii(data.text, type, out, file, position);
  ByteSource source = byte_source(data, file, position);
  if (layout.compressor == VtiCompressor::None)
    read_uncompressed(source, layout, out, file, position);
  else
    read_compressed(source, layout, out, file, position);
  if (layout.big_endian != (host_endian() == Endian::Big)) swap_byte_order(out, scalar_size(type));
}

}  // namespace tfwb
