#include "classify/io/metaimage_header.h"

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <string_view>

#include "classify/error.h"
#include "classify/io/metaimage_orientation.h"
#include "classify/io/text_parse.h"

namespace tfwb {
namespace {

constexpr int kMaxDims = 10;  // MetaIO's limit

// The fields tfwb interprets. MetaIO matches field names case-sensitively and skips fields
// it does not know (AnatomicalOrientation, CenterOfRotation, ...).
enum class Key {
  ObjectType, NDims, DimSize, ElementType, ElementSpacing, ElementSize, Offset, Position, Origin,
  ElementByteOrderMSB, BinaryDataByteOrderMSB, BinaryData, CompressedData, CompressedDataSize,
  HeaderSize, ElementNumberOfChannels, ElementToIntensityFunctionSlope,
  ElementToIntensityFunctionOffset, TransformMatrix, ElementDataFile,
};
constexpr std::pair<std::string_view, Key> kKeys[] = {
    {"ObjectType", Key::ObjectType},       {"NDims", Key::NDims},
    {"DimSize", Key::DimSize},             {"ElementType", Key::ElementType},
    {"ElementSpacing", Key::ElementSpacing}, {"ElementSize", Key::ElementSize},
    {"Offset", Key::Offset},               {"Position", Key::Position},
    {"Origin", Key::Origin},               {"ElementByteOrderMSB", Key::ElementByteOrderMSB},
    {"BinaryDataByteOrderMSB", Key::BinaryDataByteOrderMSB}, {"BinaryData", Key::BinaryData},
    {"CompressedData", Key::CompressedData}, {"CompressedDataSize", Key::CompressedDataSize},
    {"HeaderSize", Key::HeaderSize},       {"ElementNumberOfChannels", Key::ElementNumberOfChannels},
    {"ElementToIntensityFunctionSlope", Key::ElementToIntensityFunctionSlope},
    {"ElementToIntensityFunctionOffset", Key::ElementToIntensityFunctionOffset},
    // MetaIO's three names of one matrix: row i is the world direction of index axis i.
    {"TransformMatrix", Key::TransformMatrix}, {"Rotation", Key::TransformMatrix},
    {"Orientation", Key::TransformMatrix},  {"ElementDataFile", Key::ElementDataFile},
};

struct ElementTypeInfo {
  std::string_view name;
  std::optional<ScalarType> type;
  const char* why_not = "";
};
// metaTypes.h: MET_LONG / MET_ULONG are 32-bit (int32_t / uint32_t), MET_LONG_LONG 64-bit.
// The _ARRAY forms name the same element with channels; with one channel they are the same.
const ElementTypeInfo kElementTypes[] = {
    {"MET_UCHAR", ScalarType::U8},           {"MET_CHAR", ScalarType::I8},
    {"MET_USHORT", ScalarType::U16},         {"MET_SHORT", ScalarType::I16},
    {"MET_UINT", ScalarType::U32},           {"MET_INT", ScalarType::I32},
    {"MET_ULONG", ScalarType::U32},          {"MET_LONG", ScalarType::I32},
    {"MET_FLOAT", ScalarType::F32},          {"MET_DOUBLE", ScalarType::F64},
    {"MET_UCHAR_ARRAY", ScalarType::U8},     {"MET_CHAR_ARRAY", ScalarType::I8},
    {"MET_USHORT_ARRAY", ScalarType::U16},   {"MET_SHORT_ARRAY", ScalarType::I16},
    {"MET_UINT_ARRAY", ScalarType::U32},     {"MET_INT_ARRAY", ScalarType::I32},
    {"MET_ULONG_ARRAY", ScalarType::U32},    {"MET_LONG_ARRAY", ScalarType::I32},
    {"MET_FLOAT_ARRAY", ScalarType::F32},    {"MET_DOUBLE_ARRAY", ScalarType::F64},
    {"MET_LONG_LONG", std::nullopt, "64-bit integers"},
    {"MET_ULONG_LONG", std::nullopt, "64-bit integers"},
    {"MET_LONG_LONG_ARRAY", std::nullopt, "64-bit integers"},
    {"MET_ULONG_LONG_ARRAY", std::nullopt, "64-bit integers"},
    {"MET_ASCII_CHAR", std::nullopt, "text characters"},
    {"MET_STRING", std::nullopt, "strings"},
    {"MET_FLOAT_MATRIX", std::nullopt, "matrices"},
    {"MET_NONE", std::nullopt, "no type"},
    {"MET_OTHER", std::nullopt, "an unspecified type"},
};

struct Line {
  std::string_view text;
  std::size_t number = 0;
  std::size_t next = 0;  // byte offset of the following line
};

// Lines end at '\n'; a '\r' before it is dropped (files written on Windows).
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  std::optional<Line> next() {
    if (pos_ >= text_.size()) return std::nullopt;
    const std::size_t nl = text_.find('\n', pos_);
    const std::size_t end = nl == std::string_view::npos ? text_.size() : nl;
    Line line{text_.substr(pos_, end - pos_), ++number_, nl == std::string_view::npos ? text_.size() : nl + 1};
    if (!line.text.empty() && line.text.back() == '\r') line.text.remove_suffix(1);
    pos_ = line.next;
    return line;
  }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

// A numeric field kept until NDims is known (MetaIO wants NDims first; tfwb accepts any order).
struct NumberList {
  std::vector<double> values;
  std::size_t line = 0;
};

class HeaderParser {
 public:
  explicit HeaderParser(const std::string& source) : source_(source) {}

  [[noreturn]] void fail(std::size_t line, const std::string& message) const {
    throw Error(source_, line ? line_position(line) : std::string(), message);
  }

  MetaImageHeader parse(std::string_view text) {
    LineReader lines(text);
    bool ended = false;
    while (auto line = lines.next()) {
      const std::string_view content = trim(line->text);
      if (content.empty()) continue;
      const std::size_t sep = content.find_first_of("=:");  // MetaIO accepts both separators
      if (sep == std::string_view::npos)
        fail(line->number, "expected 'Key = Value', found " + quote_token(content));
      const std::string_view key = trim(content.substr(0, sep));
      const std::string_view value = trim(content.substr(sep + 1));
      if (key.empty()) fail(line->number, "line starts with '" + std::string(1, content[sep]) + "' but has no key");
      if (handle(key, value, line->number)) {
        header_.data_start = line->next;
        header_.data_file_line = line->number;
        ended = true;
        break;
      }
    }
    if (!ended)
      fail(0, "ElementDataFile is missing: it must be the last field of a MetaImage header");
    finish();
    read_data_file_names(lines);
    return header_;
  }

 private:
  // Returns true for ElementDataFile, the field that ends the header.
  bool handle(std::string_view key, std::string_view value, std::size_t line) {
    const Key* found = nullptr;
    for (const auto& [name, k] : kKeys) {
      if (name == key) found = &k;
      else if (iequals(name, key))
        fail(line, "field names are case-sensitive: " + quote_token(key) + " should be written " + std::string(name));
    }
    if (!found) return false;  // a MetaIO field tfwb has no use for, or a user's own: skipped
    if (auto [it, fresh] = seen_.emplace(*found, line); !fresh)
      fail(line, std::string(key) + " is given twice (first on line " + std::to_string(it->second) + ")");
    if (value.empty()) fail(line, std::string(key) + " has no value");

    switch (*found) {
      case Key::ObjectType:
        if (value != "Image")
          fail(line, "ObjectType is " + quote_token(value) + "; only Image objects hold volumes");
        break;
      case Key::NDims: {
        const auto n = parse_int64(value);
        if (!n) fail(line, "NDims " + quote_token(value) + " is not an integer");
        if (*n < 1 || *n > kMaxDims) fail(line, "NDims is " + std::to_string(*n) + ", must be 1..10");
        ndims_ = static_cast<int>(*n);
        ndims_line_ = line;
        break;
      }
      case Key::DimSize: dim_size_ = numbers(key, value, line); break;
      case Key::ElementSpacing: spacing_ = numbers(key, value, line); break;
      case Key::ElementSize: element_size_ = numbers(key, value, line); break;
      case Key::Offset: offset_ = numbers(key, value, line); break;
      case Key::Position: position_ = numbers(key, value, line); break;
      case Key::Origin: origin_ = numbers(key, value, line); break;
      case Key::TransformMatrix: transform_ = numbers(key, value, line); break;
      case Key::ElementType: {
        const ElementTypeInfo* info = nullptr;
        for (const auto& t : kElementTypes)
          if (t.name == value) info = &t;
        if (!info)
          fail(line, "unknown ElementType " + quote_token(value) +
                         "; expected MET_UCHAR MET_CHAR MET_USHORT MET_SHORT MET_UINT MET_INT MET_ULONG MET_LONG "
                         "MET_FLOAT or MET_DOUBLE");
        if (!info->type)
          fail(line, "unsupported ElementType " + std::string(value) + " (" + info->why_not +
                         "); tfwb reads MET_UCHAR MET_CHAR MET_USHORT MET_SHORT MET_UINT MET_INT MET_ULONG MET_LONG "
                         "MET_FLOAT MET_DOUBLE");
        header_.type = *info->type;
        type_known_ = true;
        break;
      }
      case Key::ElementByteOrderMSB:
      case Key::BinaryDataByteOrderMSB: {
        const bool msb = boolean(key, value, line);
        if (msb_ && *msb_ != msb)
          fail(line, "ElementByteOrderMSB and BinaryDataByteOrderMSB disagree");
        msb_ = msb;
        break;
      }
      case Key::BinaryData: header_.binary = boolean(key, value, line); break;
      case Key::CompressedData: header_.compressed = boolean(key, value, line); break;
      case Key::CompressedDataSize: {
        const auto n = parse_int64(value);
        if (!n || *n < 0) fail(line, "CompressedDataSize " + quote_token(value) + " is not a byte count");
        if (*n > 0) header_.compressed_size = static_cast<std::size_t>(*n);  // 0: unknown, as in MetaIO
        break;
      }
      case Key::HeaderSize: {
        const auto n = parse_int64(value);
        if (!n || *n < -1)
          fail(line, "HeaderSize " + quote_token(value) + " is not a byte count (or -1 for data at the end of the file)");
        header_.header_size = *n;
        break;
      }
      case Key::ElementNumberOfChannels: {
        const auto n = parse_int64(value);
        if (!n || *n < 1) fail(line, "ElementNumberOfChannels " + quote_token(value) + " is not a positive integer");
        if (*n != 1)
          fail(line, "ElementNumberOfChannels is " + std::to_string(*n) +
                         "; tfwb reads scalar volumes (one channel) only");
        break;
      }
      case Key::ElementToIntensityFunctionSlope:
        header_.intensity_slope = finite_number(key, value, line);
        if (*header_.intensity_slope == 0.0) fail(line, "ElementToIntensityFunctionSlope is 0");
        break;
      case Key::ElementToIntensityFunctionOffset: header_.intensity_offset = finite_number(key, value, line); break;
      case Key::ElementDataFile:
        data_file_value_ = std::string(value);
        return true;
    }
    return false;
  }

  NumberList numbers(std::string_view key, std::string_view value, std::size_t line) const {
    NumberList list{{}, line};
    for (std::string_view word : split_words(value)) {
      const auto v = parse_double(word);
      if (!v || !std::isfinite(*v)) fail(line, std::string(key) + " value " + quote_token(word) + " is not a finite number");
      list.values.push_back(*v);
    }
    return list;
  }

  double finite_number(std::string_view key, std::string_view value, std::size_t line) const {
    const auto v = parse_double(value);
    if (!v || !std::isfinite(*v)) fail(line, std::string(key) + " " + quote_token(value) + " is not a finite number");
    return *v;
  }

  bool boolean(std::string_view key, std::string_view value, std::size_t line) const {
    for (std::string_view t : {"True", "T", "1"})
      if (iequals(value, t)) return true;
    for (std::string_view f : {"False", "F", "0"})
      if (iequals(value, f)) return false;
    fail(line, std::string(key) + " is " + quote_token(value) + ", expected True or False");
  }

  // The per-axis lists must have exactly NDims values.
  void check_count(const std::optional<NumberList>& list, const char* key) const {
    if (list && list->values.size() != static_cast<std::size_t>(ndims_))
      fail(list->line, std::string(key) + " has " + std::to_string(list->values.size()) + " values but NDims is " +
                           std::to_string(ndims_));
  }

  Vec3d to_vec3(const NumberList& list, double missing) const {
    Vec3d v{missing, missing, missing};
    for (std::size_t axis = 0; axis < 3 && axis < list.values.size(); ++axis) v[axis] = list.values[axis];
    return v;
  }

  void finish() {
    const std::size_t end_line = header_.data_file_line;
    if (!ndims_) fail(end_line, "NDims is missing before ElementDataFile");
    if (!dim_size_) fail(end_line, "DimSize is missing before ElementDataFile");
    if (!type_known_) fail(end_line, "ElementType is missing before ElementDataFile");
    check_count(dim_size_, "DimSize");
    check_count(spacing_, "ElementSpacing");
    check_count(element_size_, "ElementSize");
    check_count(offset_, "Offset");
    check_count(position_, "Position");
    check_count(origin_, "Origin");
    if (ndims_ == 1)
      fail(ndims_line_, "NDims is 1: one-dimensional data is not a volume");

    sizes_.clear();
    for (int axis = 0; axis < ndims_; ++axis) {
      const double d = dim_size_->values[static_cast<std::size_t>(axis)];
      if (d != std::floor(d) || d < 1.0 || d > 9.0e15)
        fail(dim_size_->line, "DimSize value " + std::to_string(d) + " (axis " + std::to_string(axis) +
                                  ") is not a positive integer");
      sizes_.push_back(static_cast<std::size_t>(d));
    }
    for (int axis = 3; axis < ndims_; ++axis)
      if (sizes_[static_cast<std::size_t>(axis)] != 1)
        fail(dim_size_->line, "this is " + std::to_string(ndims_) + "-D data with DimSize " +
                                  std::to_string(sizes_[static_cast<std::size_t>(axis)]) + " on axis " +
                                  std::to_string(axis) + "; only one 3-D volume (extra sizes of 1) is supported");
    header_.dims = {sizes_[0], sizes_[1], ndims_ >= 3 ? sizes_[2] : 1};
    check_volume_size(header_.dims, header_.type, source_);

    // MetaIO: ElementSize stands in for ElementSpacing when only it is given.
    const std::optional<NumberList>& spacing = spacing_ ? spacing_ : element_size_;
    if (spacing) {
      const Vec3d s = to_vec3(*spacing, 1.0);
      for (std::size_t axis = 0; axis < 3; ++axis)
        if (!(s[axis] > 0.0))
          fail(spacing->line, std::string(spacing_ ? "ElementSpacing" : "ElementSize") + " value " +
                                  std::to_string(s[axis]) + " (axis " + std::to_string(axis) + ") must be positive");
      header_.spacing_mm = s;
    }
    // MetaIO reads Position, then Offset, then Origin, each overriding the one before.
    for (const auto* list : {&position_, &offset_, &origin_})
      if (*list) header_.origin_mm = to_vec3(**list, 0.0);
    if (transform_) header_.axes = metaimage_axes(transform_->values, ndims_, source_, transform_->line);

    header_.msb = msb_.value_or(false);
    if (!header_.binary && header_.compressed)
      fail(end_line, "CompressedData = True with BinaryData = False (compressed text) is not supported");
    if (header_.compressed && header_.header_size == -1)
      fail(seen_.at(Key::HeaderSize),
           "HeaderSize = -1 (data at the end of the file) cannot be combined with CompressedData: the size of "
           "the compressed data is not known");
  }

  std::size_t product(std::size_t from, std::size_t to) const {
    std::size_t n = 1;
    for (std::size_t i = from; i < to; ++i) n *= sizes_[i];
    return n;
  }

  void read_data_file_names(LineReader& lines) {
    const std::string& value = data_file_value_;
    const std::size_t line = header_.data_file_line;
    const std::vector<std::string_view> words = split_words(value);
    const std::size_t total = product(0, sizes_.size());
    const std::size_t n = sizes_.size();

    if (iequals(value, "LOCAL")) {
      header_.layout = MetaDataLayout::Local;
      header_.voxels_per_file = total;
      return;
    }
    if (words[0] == "LIST") {
      // "LIST [ND]": each file holds an N-D block (default NDims - 1: one slice per file).
      std::size_t file_dims = n - 1;
      if (words.size() > 2) fail(line, "expected 'ElementDataFile = LIST' or 'LIST 2D', found " + quote_token(value));
      if (words.size() == 2) {
        std::string_view w = words[1];
        if (!w.empty() && (w.back() == 'D' || w.back() == 'd')) w.remove_suffix(1);
        const auto d = parse_int64(w);
        if (!d || *d < 1 || *d > static_cast<std::int64_t>(n))
          fail(line, "LIST " + std::string(words[1]) + ": the dimension of each file must be 1D.." +
                         std::to_string(n) + "D");
        file_dims = static_cast<std::size_t>(*d);
      }
      header_.layout = MetaDataLayout::List;
      header_.voxels_per_file = product(0, file_dims);
      const std::size_t files = product(file_dims, n);
      check_file_count(files, line);
      std::size_t name_bytes = 0;
      while (auto name_line = lines.next()) {
        const std::string_view name = trim(name_line->text);
        if (name.empty()) continue;
        if (header_.data_files.size() == files)
          fail(name_line->number, "more file names than the " + std::to_string(files) +
                                      " that DimSize and LIST call for: " + quote_token(name));
        check_name_bytes(name_bytes += name.size(), name_line->number);
        header_.data_files.emplace_back(name);
        header_.data_file_lines.push_back(name_line->number);
      }
      if (header_.data_files.size() != files)
        fail(line, "LIST names " + std::to_string(header_.data_files.size()) + " files but DimSize needs " +
                       std::to_string(files) + " (one per " + std::to_string(file_dims) + "-D block)");
      return;
    }

    // Nothing but blank lines may follow ElementDataFile in a detached header.
    auto reject_trailing_fields = [&] {
      while (auto after = lines.next())
        if (!trim(after->text).empty())
          fail(after->number, "ElementDataFile must be the last field, but " + quote_token(trim(after->text)) +
                                  " follows it");
    };

    if (value.find('%') != std::string::npos) {
      // "pattern [min [max [step]]]": one slice (NDims - 1 dimensions) per numbered file.
      if (words.size() > 4) fail(line, "expected 'ElementDataFile = pattern min max step', found " + quote_token(value));
      const std::size_t files = sizes_[n - 1];
      std::int64_t numbers[3] = {1, 0, 1};
      for (std::size_t i = 1; i < words.size(); ++i) {
        const auto v = parse_int64(words[i]);
        if (!v) fail(line, "file number " + quote_token(words[i]) + " in the ElementDataFile pattern is not an integer");
        numbers[i - 1] = *v;
      }
      const std::int64_t first = numbers[0];
      const std::int64_t step = numbers[2];
      if (step == 0) fail(line, "the step of the ElementDataFile pattern is 0");
      std::int64_t last = numbers[1];
      if (words.size() < 3 && (__builtin_mul_overflow(static_cast<std::int64_t>(files) - 1, step, &last) ||
                               __builtin_add_overflow(first, last, &last)))
        fail(line, "the " + std::to_string(files) + " files that DimSize needs, numbered from " + std::to_string(first) +
                       " in steps of " + std::to_string(step) + ", go past the largest file number");
      const std::optional<NumberedRange> range = numbered_range(first, last, step);
      if (!range || !range->ends_at_last || range->count != files)
        fail(line, "the pattern numbers " + std::to_string(first) + " to " + std::to_string(last) + " step " +
                       std::to_string(step) + " do not give the " + std::to_string(files) +
                       " files (one per slice) that DimSize needs");
      const std::string pattern(words[0]);
      check_file_count(files, line);
      std::size_t name_bytes = 0;
      for (std::size_t i = 0; i < files; ++i) {
        header_.data_files.push_back(format_file_number(pattern, numbered_value(first, step, i), line));
        check_name_bytes(name_bytes += header_.data_files.back().size(), line);
        header_.data_file_lines.push_back(line);
      }
      header_.layout = MetaDataLayout::Pattern;
      header_.voxels_per_file = product(0, n - 1);
      reject_trailing_fields();
      return;
    }

    header_.layout = MetaDataLayout::Single;
    header_.data_files.push_back(value);
    header_.data_file_lines.push_back(line);
    header_.voxels_per_file = total;
    reject_trailing_fields();
  }

  // printf-like: exactly one %d (optionally %Nd or %0Nd); "%%" is a literal '%'. Implemented
  // here, not with sprintf, so a file name can never act as a format string.
  // No folder of slices holds a million files, and the names together stay under 64 MiB, so that a
  // small header cannot make millions of long names.
  static constexpr std::size_t kMaxDataFiles = 1'000'000;
  static constexpr std::size_t kMaxDataFileNameBytes = std::size_t{64} << 20;
  void check_file_count(std::size_t files, std::size_t line) const {
    if (files > kMaxDataFiles)
      fail(line, "DimSize calls for " + std::to_string(files) + " data files; this reader accepts at most " +
                     std::to_string(kMaxDataFiles));
  }
  void check_name_bytes(std::size_t bytes, std::size_t line) const {
    if (bytes > kMaxDataFileNameBytes)
      fail(line, "the data file names come to more than " + std::to_string(kMaxDataFileNameBytes >> 20) +
                     " MiB; this reader accepts at most that");
  }

  std::string format_file_number(const std::string& pattern, std::int64_t number, std::size_t line) const {
    std::string out;
    int conversions = 0;
    for (std::size_t i = 0; i < pattern.size(); ++i) {
      if (pattern[i] != '%') {
        out.push_back(pattern[i]);
        continue;
      }
      if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
        out.push_back('%');
        ++i;
        continue;
      }
      std::size_t j = i + 1;
      const bool zero_pad = j < pattern.size() && pattern[j] == '0';
      if (zero_pad) ++j;
      std::size_t width = 0;
      while (j < pattern.size() && pattern[j] >= '0' && pattern[j] <= '9' && width < 100)
        width = width * 10 + static_cast<std::size_t>(pattern[j++] - '0');
      if (j >= pattern.size() || (pattern[j] != 'd' && pattern[j] != 'i') || width > 20)
        fail(line, "unsupported file name pattern " + quote_token(pattern) + ": use %d, %3d or %03d");
      ++conversions;
      const std::string digits = magnitude_digits(number);
      const std::string sign = number < 0 ? "-" : "";
      const std::size_t used = digits.size() + sign.size();
      const std::string pad(width > used ? width - used : 0, zero_pad ? '0' : ' ');
      out += zero_pad ? sign + pad + digits : pad + sign + digits;
      i = j;
    }
    if (conversions != 1)
      fail(line, "file name pattern " + quote_token(pattern) + " must hold exactly one %d");
    return out;
  }

  const std::string& source_;
  MetaImageHeader header_;
  std::map<Key, std::size_t> seen_;
  int ndims_ = 0;
  std::size_t ndims_line_ = 0;
  bool type_known_ = false;
  std::optional<bool> msb_;
  std::optional<NumberList> dim_size_, spacing_, element_size_, offset_, position_, origin_, transform_;
  std::vector<std::size_t> sizes_;
  std::string data_file_value_;
};

}  // namespace

MetaImageHeader parse_metaimage_header(std::span<const std::byte> file, const std::string& source) {
  const std::string_view text(reinterpret_cast<const char*>(file.data()), file.size());
  return HeaderParser(source).parse(text);
}

}  // namespace tfwb
