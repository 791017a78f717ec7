#include "classify/io/nrrd_header.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <functional>

#include "classify/error.h"
#include "classify/io/text_parse.h"

namespace tfwb {
namespace {

constexpr std::size_t kMaxDimension = 16;  // the spec: readers must handle dimension up to 16

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r'; }

// Quoted for a message; bytes that are not printable ASCII (binary data read as a header line)
// show as '?'.
std::string in_quotes(std::string_view text) {
  std::string out(1, '"');
  for (char c : text) out.push_back(c >= 0x20 && c < 0x7f ? c : '?');
  out.push_back('"');
  return out;
}

struct SpaceName {
  std::string_view name, abbreviation;
  std::size_t dimension;
};
constexpr SpaceName kSpaces[] = {
    {"right-anterior-superior", "RAS", 3},
    {"left-anterior-superior", "LAS", 3},
    {"left-posterior-superior", "LPS", 3},
    {"right-anterior-superior-time", "RAST", 4},
    {"left-anterior-superior-time", "LAST", 4},
    {"left-posterior-superior-time", "LPST", 4},
    {"scanner-xyz", "", 3},
    {"scanner-xyz-time", "", 4},
    {"3D-right-handed", "", 3},
    {"3D-left-handed", "", 3},
    {"3D-right-handed-time", "", 4},
    {"3D-left-handed-time", "", 4},
};

// The per-axis kinds of the spec; "???" and "none" mean unknown.
constexpr std::string_view kKinds[] = {
    "domain", "space", "time", "list", "point", "vector", "covariant-vector", "normal", "stub", "scalar",
    "complex", "2-vector", "3-color", "rgb-color", "hsv-color", "xyz-color", "4-color", "rgba-color",
    "3-vector", "3-gradient", "3-normal", "4-vector", "quaternion", "2d-symmetric-matrix",
    "2d-masked-symmetric-matrix", "2d-matrix", "2d-masked-matrix", "3d-symmetric-matrix",
    "3d-masked-symmetric-matrix", "3d-matrix", "3d-masked-matrix", "???", "none", "unknown"};

struct TypeName {
  std::string_view name;
  std::optional<ScalarType> type;  // nullopt: valid NRRD, not supported by tfwb
};
constexpr TypeName kTypes[] = {
    {"signed char", ScalarType::I8}, {"int8", ScalarType::I8}, {"int8_t", ScalarType::I8},
    {"uchar", ScalarType::U8}, {"unsigned char", ScalarType::U8}, {"uint8", ScalarType::U8},
    {"uint8_t", ScalarType::U8},
    {"short", ScalarType::I16}, {"short int", ScalarType::I16}, {"signed short", ScalarType::I16},
    {"signed short int", ScalarType::I16}, {"int16", ScalarType::I16}, {"int16_t", ScalarType::I16},
    {"ushort", ScalarType::U16}, {"unsigned short", ScalarType::U16},
    {"unsigned short int", ScalarType::U16}, {"uint16", ScalarType::U16}, {"uint16_t", ScalarType::U16},
    {"int", ScalarType::I32}, {"signed int", ScalarType::I32}, {"int32", ScalarType::I32},
    {"int32_t", ScalarType::I32},
    {"uint", ScalarType::U32}, {"unsigned int", ScalarType::U32}, {"uint32", ScalarType::U32},
    {"uint32_t", ScalarType::U32},
    {"longlong", std::nullopt}, {"long long", std::nullopt}, {"long long int", std::nullopt},
    {"signed long long", std::nullopt}, {"signed long long int", std::nullopt}, {"int64", std::nullopt},
    {"int64_t", std::nullopt},
    {"ulonglong", std::nullopt}, {"unsigned long long", std::nullopt},
    {"unsigned long long int", std::nullopt}, {"uint64", std::nullopt}, {"uint64_t", std::nullopt},
    {"float", ScalarType::F32}, {"double", ScalarType::F64},
    {"block", std::nullopt},
};

// The fields of the spec, by canonical name. Per-axis fields need "dimension" before them;
// the orientation fields need "space" or "space dimension" before them.
enum class Needs { Nothing, Dimension, Space };
struct FieldSpec {
  std::string_view name;
  Needs needs;
};
constexpr FieldSpec kFields[] = {
    {"content", Needs::Nothing},        {"number", Needs::Nothing},
    {"type", Needs::Nothing},           {"block size", Needs::Nothing},
    {"dimension", Needs::Nothing},      {"space", Needs::Nothing},
    {"space dimension", Needs::Nothing}, {"sizes", Needs::Dimension},
    {"spacings", Needs::Dimension},     {"thicknesses", Needs::Dimension},
    {"axis mins", Needs::Dimension},    {"axis maxs", Needs::Dimension},
    {"space directions", Needs::Space}, {"centers", Needs::Dimension},
    {"kinds", Needs::Dimension},        {"labels", Needs::Dimension},
    {"units", Needs::Dimension},        {"min", Needs::Nothing},
    {"max", Needs::Nothing},            {"old min", Needs::Nothing},
    {"old max", Needs::Nothing},        {"endian", Needs::Nothing},
    {"encoding", Needs::Nothing},       {"line skip", Needs::Nothing},
    {"byte skip", Needs::Nothing},      {"sample units", Needs::Nothing},
    {"space units", Needs::Space},      {"space origin", Needs::Space},
    {"measurement frame", Needs::Space}, {"data file", Needs::Nothing},
};

std::optional<FieldSpec> find_field(std::string_view identifier) {
  const std::string id = lower(identifier);
  if (id == "centerings") return FieldSpec{"centers", Needs::Dimension};
  for (const FieldSpec& field : kFields) {
    if (id == field.name) return field;
    std::string spaceless(field.name);
    std::erase(spaceless, ' ');
    if (id == spaceless) return field;
  }
  return std::nullopt;
}

// A printf-style file name format with exactly one integer conversion (%d, %03d, %i, %u ...).
std::string format_file_name(std::string_view format, long long number, const std::function<void(std::string)>& fail) {
  std::string out;
  bool converted = false;
  for (std::size_t i = 0; i < format.size(); ++i) {
    if (format[i] != '%') {
      out.push_back(format[i]);
      continue;
    }
    if (i + 1 < format.size() && format[i + 1] == '%') {
      out.push_back('%');
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    bool left = false, zero = false, plus = false, space = false;
    for (; j < format.size() && std::string_view("-0+ ").find(format[j]) != std::string_view::npos; ++j) {
      left |= format[j] == '-';
      zero |= format[j] == '0';
      plus |= format[j] == '+';
      space |= format[j] == ' ';
    }
    std::size_t width = 0;
    for (; j < format.size() && std::isdigit(static_cast<unsigned char>(format[j])); ++j)
      width = std::min<std::size_t>(width * 10 + static_cast<std::size_t>(format[j] - '0'), 64);
    std::size_t precision = 0;
    if (j < format.size() && format[j] == '.') {
      for (++j; j < format.size() && std::isdigit(static_cast<unsigned char>(format[j])); ++j)
        precision = std::min<std::size_t>(precision * 10 + static_cast<std::size_t>(format[j] - '0'), 64);
    }
    if (j >= format.size() || std::string_view("diu").find(format[j]) == std::string_view::npos || converted)
      fail("the file name format " + in_quotes(format) +
           " must hold exactly one integer conversion such as %d or %03d (and %% for a literal %)");
    converted = true;
    std::string digits = std::to_string(number < 0 ? -number : number);
    if (digits.size() < precision) digits.insert(0, precision - digits.size(), '0');
    std::string sign = number < 0 ? "-" : (plus ? "+" : (space ? " " : ""));
    std::string field = sign + digits;
    if (field.size() < width) {
      if (left)
        field.append(width - field.size(), ' ');
      else if (zero && precision == 0)
        field.insert(sign.size(), width - field.size(), '0');
      else
        field.insert(0, width - field.size(), ' ');
    }
    out += field;
    i = j;
  }
  if (!converted)
    fail("the file name format " + in_quotes(format) + " holds no integer conversion such as %d");
  return out;
}

class HeaderParser {
 public:
  HeaderParser(std::string_view bytes, const std::string& file) : bytes_(bytes), file_(file) {}

  NrrdHeader parse() {
    read_magic();
    while (next_line()) {
      if (line_.empty()) {
        header_.ended_by_blank_line = true;
        break;
      }
      if (in_data_file_list_) {
        const std::string_view name = trim(line_);
        if (!name.empty()) header_.data_files.emplace_back(name);
        continue;
      }
      if (line_.front() == '#') continue;  // a comment
      parse_line();
    }
    header_.data_offset = position_;
    finish();
    return std::move(header_);
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw Error(file_, line_position(line_number_), message);
  }
  [[noreturn]] void fail_at(std::size_t line, const std::string& message) const {
    throw Error(file_, line ? line_position(line) : std::string(), message);
  }

  // Next line without its "\n" or "\r\n"; false at the end of the bytes.
  bool next_line() {
    if (position_ >= bytes_.size()) return false;
    std::size_t end = bytes_.find('\n', position_);
    const std::size_t next = end == std::string_view::npos ? bytes_.size() : end + 1;
    if (end == std::string_view::npos) end = bytes_.size();
    line_ = bytes_.substr(position_, end - position_);
    if (!line_.empty() && line_.back() == '\r') line_.remove_suffix(1);
    position_ = next;
    ++line_number_;
    return true;
  }

  void read_magic() {
    if (bytes_.size() >= 2 && static_cast<unsigned char>(bytes_[0]) == 0x1f &&
        static_cast<unsigned char>(bytes_[1]) == 0x8b)
      fail_at(1, "not a NRRD file: this is a gzip-compressed file; a NRRD keeps its header as plain text "
                 "and compresses only the data (\"encoding: gzip\"), so gunzip it first");
    if (!next_line()) fail_at(0, "not a NRRD file: the file is empty");
    const std::string_view magic = trim(line_);
    if (magic == "NRRD00.01") {
      header_.version = 1;
      return;
    }
    if (magic.size() == 8 && magic.substr(0, 7) == "NRRD000" && magic[7] >= '1' && magic[7] <= '5') {
      header_.version = magic[7] - '0';
      return;
    }
    if (magic.substr(0, 4) == "NRRD" && magic.size() < 32)
      fail("the NRRD magic " + in_quotes(magic) + " is not one this reader knows (NRRD0001 to NRRD0005)");
    fail("not a NRRD file: the first line must be a NRRD magic such as NRRD0004");
  }

  void parse_line() {
    const std::size_t field_at = line_.find(": ");
    const std::size_t key_at = line_.find(":=");
    if (key_at != std::string_view::npos && (field_at == std::string_view::npos || key_at < field_at)) {
      parse_key_value(line_.substr(0, key_at), line_.substr(key_at + 2));
      return;
    }
    if (field_at == std::string_view::npos)
      fail("malformed line " + in_quotes(line_.substr(0, 80)) +
           ": expected \"<field>: <description>\", \"<key>:=<value>\" or a # comment");
    const std::string_view identifier = line_.substr(0, field_at);
    const auto field = find_field(identifier);
    if (!field) fail("unknown field " + in_quotes(identifier) + " (not a field of the NRRD format)");
    const std::string name(field->name);
    if (const auto seen = header_.field_lines.find(name); seen != header_.field_lines.end())
      fail("field " + in_quotes(name) + " appears twice (first on line " + std::to_string(seen->second) + ")");
    if (field->needs == Needs::Dimension && !header_.field_lines.count("dimension"))
      fail("\"" + name + ":\" must come after \"dimension:\" (the NRRD format needs the dimension first)");
    if (field->needs == Needs::Space && header_.space_dimension == 0)
      fail("\"" + name + ":\" must come after \"space:\" or \"space dimension:\"");
    header_.field_lines[name] = line_number_;
    parse_field(name, trim(line_.substr(field_at + 2)));
  }

  void parse_key_value(std::string_view key, std::string_view value) {
    if (key.empty()) fail("key/value pair with an empty key (\":=\" must follow a key of at least one character)");
    // Keys and values escape newline and backslash as \n and \\ .
    auto unescape = [](std::string_view text) {
      std::string out;
      for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\\' && i + 1 < text.size() && (text[i + 1] == 'n' || text[i + 1] == '\\')) {
          out.push_back(text[i + 1] == 'n' ? '\n' : '\\');
          ++i;
        } else {
          out.push_back(text[i]);
        }
      }
      return out;
    };
    const std::string name = unescape(key);
    header_.key_values[name] = unescape(value);
    header_.key_lines[name] = line_number_;
  }

  std::size_t dimension() const { return header_.axes.size(); }

  std::vector<std::string_view> axis_words(const std::string& field, std::string_view desc) {
    auto words = split_words(desc);
    if (words.size() != dimension())
      fail(field + ": " + std::to_string(words.size()) + " values but the dimension is " +
           std::to_string(dimension()) + " (one value per axis)");
    return words;
  }

  double number(const std::string& field, std::string_view word) {
    const auto value = parse_double(word);
    if (!value) fail(field + ": " + in_quotes(word) + " is not a number");
    return *value;
  }

  long long integer(const std::string& field, std::string_view word) {
    const auto value = parse_int64(word);
    if (!value) fail(field + ": " + in_quotes(word) + " is not an integer");
    return *value;
  }

  // "(a,b,c)" with optional whitespace; advances `text`.
  std::vector<double> vector(const std::string& field, std::string_view& text) {
    text = trim(text);
    if (text.empty() || text.front() != '(') fail(field + ": expected a vector such as (1,0,0) or none");
    const std::size_t close = text.find(')');
    if (close == std::string_view::npos) fail(field + ": vector " + in_quotes(text) + " has no closing parenthesis");
    std::string_view inside = text.substr(1, close - 1);
    text.remove_prefix(close + 1);
    std::vector<double> values;
    while (true) {
      const std::size_t comma = inside.find(',');
      const std::string_view part = trim(inside.substr(0, comma));
      values.push_back(number(field, part));
      if (comma == std::string_view::npos) break;
      inside.remove_prefix(comma + 1);
    }
    if (values.size() != header_.space_dimension)
      fail(field + ": vector has " + std::to_string(values.size()) + " components but the space dimension is " +
           std::to_string(header_.space_dimension));
    return values;
  }

  // "(..) (..) none ..." : one entry per `count`, "none" allowed when `allow_none`.
  std::vector<std::optional<std::vector<double>>> vectors(const std::string& field, std::string_view desc,
                                                          std::size_t count, bool allow_none) {
    std::vector<std::optional<std::vector<double>>> out;
    std::string_view rest = trim(desc);
    while (!rest.empty()) {
      if (lower(rest.substr(0, 4)) == "none" && (rest.size() == 4 || is_space(rest[4]))) {
        if (!allow_none) fail(field + ": \"none\" is not allowed here");
        out.emplace_back(std::nullopt);
        rest = trim(rest.substr(4));
        continue;
      }
      out.emplace_back(vector(field, rest));
      rest = trim(rest);
    }
    if (out.size() != count)
      fail(field + ": " + std::to_string(out.size()) + " vectors but " + std::to_string(count) + " are needed");
    return out;
  }

  // "a" "b c" "" : exactly `count` quoted strings (\" escapes a quote).
  std::vector<std::string> quoted_strings(const std::string& field, std::string_view desc, std::size_t count) {
    std::vector<std::string> out;
    std::size_t i = 0;
    while (true) {
      while (i < desc.size() && is_space(desc[i])) ++i;
      if (i >= desc.size()) break;
      if (desc[i] != '"') fail(field + ": expected a quoted string such as \"mm\"");
      std::string text;
      for (++i; i < desc.size() && desc[i] != '"'; ++i) {
        if (desc[i] == '\\' && i + 1 < desc.size() && (desc[i + 1] == '"' || desc[i + 1] == '\\')) ++i;
        text.push_back(desc[i]);
      }
      if (i >= desc.size()) fail(field + ": a quoted string has no closing quote");
      ++i;
      out.push_back(std::move(text));
    }
    if (out.size() != count)
      fail(field + ": " + std::to_string(out.size()) + " strings but " + std::to_string(count) + " are needed");
    return out;
  }

  void parse_field(const std::string& name, std::string_view desc) {
    if (name == "content" || name == "number" || name == "sample units") return;  // free text
    if (name == "type") return parse_type(desc);
    if (name == "block size") {
      if (integer(name, desc) <= 0) fail("block size: must be positive");
      return;
    }
    if (name == "dimension") {
      const long long d = integer(name, desc);
      if (d < 1 || d > static_cast<long long>(kMaxDimension))
        fail("dimension: " + std::string(desc) + " is outside 1.." + std::to_string(kMaxDimension));
      header_.axes.resize(static_cast<std::size_t>(d));
      return;
    }
    if (name == "space") return parse_space(desc);
    if (name == "space dimension") {
      if (header_.field_lines.count("space"))
        fail("\"space dimension:\" and \"space:\" are both given; use one (a named space fixes its dimension)");
      const long long d = integer(name, desc);
      if (d < 1 || d > static_cast<long long>(kMaxDimension))
        fail("space dimension: " + std::string(desc) + " is outside 1.." + std::to_string(kMaxDimension));
      header_.space_dimension = static_cast<std::size_t>(d);
      return;
    }
    if (name == "sizes") {
      const auto words = axis_words(name, desc);
      for (std::size_t a = 0; a < words.size(); ++a) {
        const auto size = parse_int64(words[a]);
        if (!size) fail("sizes: " + in_quotes(words[a]) + " is not an integer (or is too large)");
        if (*size <= 0) fail("sizes: axis " + std::to_string(a) + " has size " + std::string(words[a]) + "; sizes must be positive");
        header_.axes[a].size = static_cast<std::size_t>(*size);
      }
      return;
    }
    if (name == "spacings" || name == "thicknesses" || name == "axis mins" || name == "axis maxs") {
      const auto words = axis_words(name, desc);
      double NrrdAxis::*member = name == "spacings"      ? &NrrdAxis::spacing
                                 : name == "thicknesses" ? &NrrdAxis::thickness
                                 : name == "axis mins"   ? &NrrdAxis::min
                                                         : &NrrdAxis::max;
      for (std::size_t a = 0; a < words.size(); ++a) header_.axes[a].*member = number(name, words[a]);
      return;
    }
    if (name == "space directions") {
      auto dirs = vectors(name, desc, dimension(), true);
      for (std::size_t a = 0; a < dirs.size(); ++a) {
        if (dirs[a])
          for (double c : *dirs[a])
            if (!std::isfinite(c)) fail("space directions: axis " + std::to_string(a) + " has a non-finite component");
        header_.axes[a].space_direction = std::move(dirs[a]);
      }
      return;
    }
    if (name == "centers") {
      const auto words = axis_words(name, desc);
      for (std::size_t a = 0; a < words.size(); ++a) {
        const std::string c = lower(words[a]);
        if (c != "cell" && c != "node" && c != "???" && c != "none" && c != "unknown")
          fail("centers: " + in_quotes(words[a]) + " is not a centering (cell, node or none)");
        header_.axes[a].center = (c == "cell" || c == "node") ? c : std::string();
      }
      return;
    }
    if (name == "kinds") {
      const auto words = axis_words(name, desc);
      for (std::size_t a = 0; a < words.size(); ++a) {
        const std::string k = lower(words[a]);
        if (std::find(std::begin(kKinds), std::end(kKinds), k) == std::end(kKinds))
          fail("kinds: " + in_quotes(words[a]) + " is not a kind of the NRRD format (domain, space, time, list, 3-color, ...)");
        header_.axes[a].kind = (k == "???" || k == "none" || k == "unknown") ? std::string() : k;
      }
      return;
    }
    if (name == "labels" || name == "units") {
      auto strings = quoted_strings(name, desc, dimension());
      for (std::size_t a = 0; a < strings.size(); ++a)
        (name == "labels" ? header_.axes[a].label : header_.axes[a].unit) = std::move(strings[a]);
      return;
    }
    if (name == "min" || name == "max" || name == "old min" || name == "old max") {
      number(name, desc);
      return;
    }
    if (name == "endian") {
      const std::string e = lower(desc);
      if (e == "little") header_.endian = Endian::Little;
      else if (e == "big") header_.endian = Endian::Big;
      else fail("endian: " + in_quotes(desc) + " is not little or big");
      return;
    }
    if (name == "encoding") return parse_encoding(desc);
    if (name == "line skip") {
      const long long n = integer(name, desc);
      if (n < 0) fail("line skip: must be zero or positive");
      header_.line_skip = static_cast<std::size_t>(n);
      return;
    }
    if (name == "byte skip") {
      const long long n = integer(name, desc);
      if (n < -1) fail("byte skip: must be -1 (data at the end) or zero or positive");
      header_.byte_skip = n;
      return;
    }
    if (name == "space units") {
      quoted_strings(name, desc, header_.space_dimension);
      return;
    }
    if (name == "space origin") {
      std::string_view rest = desc;
      header_.space_origin = vector(name, rest);
      if (!trim(rest).empty()) fail("space origin: unexpected text after the vector");
      return;
    }
    if (name == "measurement frame") {
      vectors(name, desc, header_.space_dimension, false);
      return;
    }
    if (name == "data file") return parse_data_file(desc);
  }

  void parse_type(std::string_view desc) {
    const std::string t = lower(desc);
    for (const TypeName& entry : kTypes) {
      if (t != entry.name) continue;
      if (!entry.type)
        fail("type: " + in_quotes(desc) + " is valid NRRD but not supported by tfwb (64-bit integer and block "
             "types cannot be rendered; convert with e.g. \"unu convert -t float\")");
      header_.type = *entry.type;
      return;
    }
    fail("type: " + in_quotes(desc) + " is not a NRRD type (e.g. uchar, short, ushort, int, float, double)");
  }

  void parse_space(std::string_view desc) {
    if (header_.field_lines.count("space dimension"))
      fail("\"space:\" and \"space dimension:\" are both given; use one (a named space fixes its dimension)");
    const std::string s = lower(desc);
    for (const SpaceName& space : kSpaces) {
      if (s == lower(space.name) || (!space.abbreviation.empty() && s == lower(space.abbreviation))) {
        header_.space = std::string(space.name);
        header_.space_dimension = space.dimension;
        return;
      }
    }
    fail("space: " + in_quotes(desc) + " is not a space of the NRRD format (e.g. left-posterior-superior, RAS, "
         "scanner-xyz, 3D-right-handed)");
  }

  void parse_encoding(std::string_view desc) {
    const std::string e = lower(desc);
    if (e == "raw") header_.encoding = NrrdEncoding::Raw;
    else if (e == "txt" || e == "text" || e == "ascii") header_.encoding = NrrdEncoding::Ascii;
    else if (e == "hex") header_.encoding = NrrdEncoding::Hex;
    else if (e == "gz" || e == "gzip") header_.encoding = NrrdEncoding::Gzip;
    else if (e == "bz2" || e == "bzip2")
      fail("encoding: bzip2 is valid NRRD but not supported by tfwb; re-encode with \"unu save -e gzip\"");
    else
      fail("encoding: " + in_quotes(desc) + " is not a NRRD encoding (raw, ascii/text/txt, hex, gzip/gz, bzip2/bz2)");
  }

  void parse_data_file(std::string_view desc) {
    const auto words = split_words(desc);
    if (words.empty()) fail("data file: no file name given");
    if (words[0] == "LIST") {
      if (words.size() > 2) fail("data file: expected \"LIST\" or \"LIST <subdim>\"");
      if (words.size() == 2) header_.data_file_dimension = subdimension(words[1]);
      in_data_file_list_ = true;  // the remaining lines of the header are the file names
      return;
    }
    const bool numbered = (words.size() == 4 || words.size() == 5) && words[0].find('%') != std::string_view::npos &&
                          parse_int64(words[1]) && parse_int64(words[2]) && parse_int64(words[3]);
    if (!numbered) {
      header_.data_files.emplace_back(desc);
      single_data_file_ = true;
      return;
    }
    const long long first = *parse_int64(words[1]), last = *parse_int64(words[2]), step = *parse_int64(words[3]);
    if (words.size() == 5) header_.data_file_dimension = subdimension(words[4]);
    if (step == 0) fail("data file: the file number step must not be zero");
    if ((last - first) != 0 && ((last - first) > 0) != (step > 0))
      fail("data file: the last file number " + std::to_string(last) + " cannot be reached from " +
           std::to_string(first) + " in steps of " + std::to_string(step));
    const long long count = (last - first) / step + 1;
    if (count > (1 << 24)) fail("data file: " + std::to_string(count) + " data files is more than this reader accepts");
    for (long long i = 0, n = first; i < count; ++i, n += step)
      header_.data_files.push_back(format_file_name(words[0], n, [this](std::string m) { fail("data file: " + m); }));
  }

  std::size_t subdimension(std::string_view word) {
    const auto d = parse_int64(word);
    if (!d || *d < 1 || *d > static_cast<long long>(dimension()))
      fail("data file: the dimension of each file's piece, " + in_quotes(word) + ", must be between 1 and the dimension " +
           std::to_string(dimension()));
    return static_cast<std::size_t>(*d);
  }

  // Checks that need the whole header.
  void finish() {
    for (const char* required : {"type", "dimension", "sizes", "encoding"})
      if (!header_.field_lines.count(required))
        fail_at(0, "the header has no \"" + std::string(required) + ":\" field, which the NRRD format requires");
    if (!header_.endian && scalar_size(header_.type) > 1 && header_.encoding != NrrdEncoding::Ascii)
      fail_at(header_.line_of("type"), "type " + std::string(nrrd_type_name(header_.type)) +
                                           " with this encoding needs an \"endian:\" field (little or big)");
    for (std::size_t a = 0; a < dimension(); ++a) {
      const NrrdAxis& axis = header_.axes[a];
      if (axis.space_direction && !std::isnan(axis.spacing))
        fail_at(header_.line_of("spacings"), "spacings: axis " + std::to_string(a) +
                                                 " has both a spacing and a space direction; the direction "
                                                 "already holds the spacing (write nan in spacings)");
    }
    std::size_t elements = 1;
    for (const NrrdAxis& axis : header_.axes) {
      if (elements > std::numeric_limits<std::size_t>::max() / axis.size)
        fail_at(header_.line_of("sizes"), "sizes: the number of samples overflows the addressable size");
      elements *= axis.size;
    }
    if (in_data_file_list_ && header_.data_files.empty())
      fail_at(header_.line_of("data file"), "data file: LIST is followed by no file names");
    check_data_file_count();
  }

  void check_data_file_count() {
    const std::size_t files = header_.data_files.size();
    if (files == 0) return;
    const std::size_t dim = dimension();
    // One named file holds everything; a LIST or a numbered range holds (dimension-1)-D slices
    // unless the header gives the piece dimension.
    std::size_t& sub = header_.data_file_dimension;
    if (single_data_file_) sub = dim;
    else if (sub == 0) sub = std::max<std::size_t>(dim - 1, 1);
    const std::size_t line = header_.line_of("data file");
    if (sub < dim) {
      std::size_t pieces = 1;
      for (std::size_t a = sub; a < dim; ++a) pieces *= header_.axes[a].size;
      if (pieces != files)
        fail_at(line, "data file: " + std::to_string(files) + " data files given but the sizes call for " +
                          std::to_string(pieces) + " (one " + std::to_string(sub) + "-D piece per file)");
    } else {
      const std::size_t slow = header_.axes[dim - 1].size;
      if (files > slow || slow % files != 0)
        fail_at(line, "data file: " + std::to_string(files) + " data files cannot split axis " +
                          std::to_string(dim - 1) + " (size " + std::to_string(slow) + ") into equal pieces");
    }
  }

  std::string_view bytes_;
  const std::string& file_;
  std::size_t position_ = 0;
  std::size_t line_number_ = 0;
  std::string_view line_;
  bool in_data_file_list_ = false;
  bool single_data_file_ = false;
  NrrdHeader header_;
};

}  // namespace

std::size_t NrrdHeader::line_of(const std::string& field) const {
  const auto it = field_lines.find(field);
  return it == field_lines.end() ? 0 : it->second;
}

NrrdHeader parse_nrrd_header(std::string_view bytes, const std::string& file) {
  return HeaderParser(bytes, file).parse();
}

std::string_view nrrd_type_name(ScalarType type) {
  switch (type) {
    case ScalarType::U8: return "unsigned char";
    case ScalarType::I8: return "signed char";
    case ScalarType::U16: return "unsigned short";
    case ScalarType::I16: return "short";
    case ScalarType::U32: return "unsigned int";
    case ScalarType::I32: return "int";
    case ScalarType::F32: return "float";
    case ScalarType::F64: break;
  }
  return "double";
}

}  // namespace tfwb
