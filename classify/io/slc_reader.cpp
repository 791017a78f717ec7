// VolVis SLC reader: the header numbers as fscanf reads them (words between whitespace, the
// icon's and each compressed slice's size ended by an 'X', binary bytes right after it), the
// icon skipped, every slice decoded into the volume with each run checked against the slice.
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <cstring>
#include <span>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/slc_reader.h"
#include "classify/io/text_parse.h"

namespace tfwb {
namespace {

constexpr std::int64_t kMagic = 11111;

class SlcBytes {
 public:
  SlcBytes(std::span<const std::byte> bytes, const std::string& file) : bytes_(bytes), file_(file) {}

  // The next number (digits, sign, point, exponent) after any whitespace.
  std::string_view word(const std::string& what) {
    while (at_ < bytes_.size() && std::isspace(static_cast<unsigned char>(byte(at_)))) ++at_;
    const std::size_t start = at_;
    while (at_ < bytes_.size() && std::strchr("0123456789+-.eE", byte(at_)) && byte(at_) != '\0') ++at_;
    if (at_ == start)
      throw Error(file_, position(start),
                  at_ == bytes_.size() ? "the file ends where " + what + " should be"
                                       : what + " should be a number here, found " +
                                             quote_token(std::string_view(&byte(start), 1)));
    return {&byte(start), at_ - start};
  }
  std::int64_t integer(const std::string& what) {
    const std::size_t start = after_space();
    const std::string_view w = word(what);
    const auto v = parse_int64(w);
    if (!v) throw Error(file_, position(start), what + " must be a whole number, not " + quote_token(w));
    return *v;
  }
  std::int64_t at_least(std::int64_t low, const std::string& what) {
    const std::size_t start = after_space();
    const std::int64_t v = integer(what);
    if (v < low)
      throw Error(file_, position(start), what + " must be at least " + std::to_string(low) + ", not " + std::to_string(v));
    return v;
  }
  double positive(const std::string& what) {
    const std::size_t start = after_space();
    const std::string_view w = word(what);
    const auto v = parse_double(w);
    if (!v || !std::isfinite(*v) || *v <= 0.0)
      throw Error(file_, position(start), what + " must be a number greater than 0, not " + quote_token(w));
    return *v;
  }
  // The 'X' that ends a size, after any whitespace; binary bytes follow it at once.
  void x_mark(const std::string& what) {
    const std::size_t start = after_space();
    if (start == bytes_.size() || byte(start) != 'X')
      throw Error(file_, position(start), "expected the 'X' that ends " + what);
    at_ = start + 1;
  }
  // The next `count` bytes; throws naming `what` when the file ends first.
  std::span<const std::byte> take(std::size_t count, const std::string& what) {
    if (count > bytes_.size() - at_)
      throw Error(file_, position(at_),
                  "the file is truncated: " + what + " needs " + std::to_string(count) + " bytes here, the file has " +
                      std::to_string(bytes_.size() - at_) + " left");
    const auto out = bytes_.subspan(at_, count);
    at_ += count;
    return out;
  }

  std::size_t offset() const { return at_; }
  // Where the next word starts (after whitespace), for messages.
  std::size_t after_space() const {
    std::size_t i = at_;
    while (i < bytes_.size() && std::isspace(static_cast<unsigned char>(byte(i)))) ++i;
    return i;
  }
  std::size_t left() const { return bytes_.size() - at_; }
  static std::string position(std::size_t offset) { return "byte " + std::to_string(offset); }

 private:
  const char& byte(std::size_t i) const { return reinterpret_cast<const char&>(bytes_[i]); }
  std::span<const std::byte> bytes_;
  const std::string& file_;
  std::size_t at_ = 0;
};

// Run-length decoding as vtkSLCReader's: a control byte's low 7 bits count; with the high bit set
// that many bytes follow as they are, else one byte follows, repeated; a count of 0 ends the slice.
// `start` is the data's offset in the file, for messages.
void decode_slice(std::span<const std::byte> in, std::span<std::byte> out, std::size_t slice, std::size_t start,
                  const std::string& file) {
  std::size_t q = 0, written = 0;
  const std::string which = "slice " + std::to_string(slice);
  while (q < in.size()) {
    const std::size_t control_at = q;
    const auto control = static_cast<unsigned char>(in[q++]);
    const std::size_t count = control & 0x7f;
    if (count == 0) break;
    const bool literal = control & 0x80;
    if (written + count > out.size())
      throw Error(file, SlcBytes::position(start + control_at),
                  which + ": a run of " + std::to_string(count) + " bytes after " + std::to_string(written) +
                      " goes past the end of the slice (" + std::to_string(out.size()) + " bytes)");
    if (q + (literal ? count : 1) > in.size())
      throw Error(file, SlcBytes::position(start + control_at),
                  which + ": the run of " + std::to_string(count) + " bytes here goes past the slice's compressed size (" +
                      std::to_string(in.size()) + " bytes)");
    if (literal) {
      std::memcpy(out.data() + written, in.data() + q, count);
      q += count;
    } else {
      std::memset(out.data() + written, static_cast<int>(in[q++]), count);
    }
    written += count;
  }
  if (written != out.size())
    throw Error(file, SlcBytes::position(start),
                which + " decodes to " + std::to_string(written) + " bytes, but a slice has " +
                    std::to_string(out.size()));
}

}  // namespace

Volume read_slc(const std::string& path) {
  const std::vector<std::byte> file = read_file_bytes(path);
  SlcBytes in(file, path);
  {
    const std::string_view first = in.word("the magic number 11111");
    if (parse_int64(first) != kMagic)
      throw Error(path, "byte 0", "not a VolVis SLC file: it starts with " + quote_token(first) +
                                       ", not the magic number 11111");
  }
  Dims dims{};
  for (std::size_t axis = 0; axis < 3; ++axis)
    dims[axis] = static_cast<std::size_t>(in.at_least(1, std::string("the ") + "xyz"[axis] + " size"));
  {
    const std::size_t at = in.after_space();
    const std::int64_t bits = in.integer("the bits per voxel");
    if (bits != 8)
      throw Error(path, SlcBytes::position(at),
                  "bits per voxel is " + std::to_string(bits) + "; tfwb reads 8-bit SLC files, as VTK does");
  }
  Vec3d spacing{};
  for (std::size_t axis = 0; axis < 3; ++axis) spacing[axis] = in.positive(std::string("the ") + "xyz"[axis] + " spacing");
  in.integer("the unit type");
  in.integer("the data origin");
  in.integer("the data modification");
  const std::size_t compression_at = in.after_space();
  const std::int64_t compression = in.integer("the data compression");
  if (compression != 0 && compression != 1)
    throw Error(path, SlcBytes::position(compression_at),
                "data compression is " + std::to_string(compression) + "; SLC has 0 (none) and 1 (run-length)");

  const auto icon_w = static_cast<std::size_t>(in.at_least(0, "the icon width"));
  const auto icon_h = static_cast<std::size_t>(in.at_least(0, "the icon height"));
  in.x_mark("the icon size");
  if (icon_h != 0 && icon_w > in.left() / icon_h / 3)
    throw Error(path, SlcBytes::position(in.offset()),
                "the file is truncated: the icon of " + std::to_string(icon_w) + " x " + std::to_string(icon_h) +
                    " needs 3 planes of that many bytes, the file has " + std::to_string(in.left()) + " left");
  in.take(3 * icon_w * icon_h, "the icon (3 planes of its width x height)");

  // Before allocating: even run-length data needs 2 bytes per 127 voxels of a slice.
  const double plane = static_cast<double>(dims[0]) * static_cast<double>(dims[1]);
  const double least = static_cast<double>(dims[2]) * (compression ? 2.0 * std::ceil(plane / 127.0) : plane);
  if (least > static_cast<double>(in.left())) {
    char need[32];  // as a double: dims near 2^64 make more bytes than any integer type holds
    std::snprintf(need, sizeof need, "%.0f", least);
    throw Error(path, SlcBytes::position(in.offset()),
                "the file is truncated: " + std::to_string(dims[2]) + " slices of " + std::to_string(dims[0]) + " x " +
                    std::to_string(dims[1]) + " voxels need at least " + need + " bytes after the icon, the file has " +
                    std::to_string(in.left()));
  }
  check_volume_size(dims, ScalarType::U8, path);

  Volume volume(dims, ScalarType::U8, spacing, {0.0, 0.0, 0.0}, path);
  const auto out = volume.mutable_bytes();
  const std::size_t slice_bytes = dims[0] * dims[1];
  for (std::size_t z = 0; z < dims[2]; ++z) {
    const std::string which = "slice " + std::to_string(z);
    const auto slice = out.subspan(z * slice_bytes, slice_bytes);
    if (compression == 0) {
      const auto raw = in.take(slice_bytes, which);
      std::memcpy(slice.data(), raw.data(), slice_bytes);
      continue;
    }
    const auto size = static_cast<std::size_t>(in.at_least(1, which + "'s compressed size"));
    in.x_mark(which + "'s compressed size");
    const std::size_t start = in.offset();
    decode_slice(in.take(size, which + " (compressed)"), slice, z, start, path);
  }
  return volume;
}

}  // namespace tfwb
