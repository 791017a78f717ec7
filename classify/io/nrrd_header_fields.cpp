// The descriptions of the NRRD header's fields, each read to the letter of the specification:
// per-axis values, vectors, quoted strings, and the names of types, spaces, kinds, centerings,
// endians and encodings. The "data file" field is read in nrrd_data_files.cpp.
#include <algorithm>
#include <cmath>
#include <iterator>

#include "classify/io/nrrd_header_parser.h"
#include "classify/io/text_parse.h"

namespace tfwb::nrrd_detail {
namespace {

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

}  // namespace

std::vector<std::string_view> NrrdHeaderParser::axis_words(const std::string& field, std::string_view desc) {
  auto words = split_words(desc);
  if (words.size() != dimension())
    fail(field + ": " + std::to_string(words.size()) + " values but the dimension is " +
         std::to_string(dimension()) + " (one value per axis)");
  return words;
}

double NrrdHeaderParser::number(const std::string& field, std::string_view word) {
  const auto value = parse_double(word);
  if (!value) fail(field + ": " + in_quotes(word) + " is not a number");
  return *value;
}

long long NrrdHeaderParser::integer(const std::string& field, std::string_view word) {
  const auto value = parse_int64(word);
  if (!value) fail(field + ": " + in_quotes(word) + " is not an integer");
  return *value;
}

// "(a,b,c)" with optional whitespace; advances `text`.
std::vector<double> NrrdHeaderParser::vector(const std::string& field, std::string_view& text) {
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
std::vector<std::optional<std::vector<double>>> NrrdHeaderParser::vectors(const std::string& field,
                                                                          std::string_view desc,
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
std::vector<std::string> NrrdHeaderParser::quoted_strings(const std::string& field, std::string_view desc, std::size_t count) {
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

void NrrdHeaderParser::parse_field(const std::string& name, std::string_view desc) {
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

void NrrdHeaderParser::parse_type(std::string_view desc) {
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

void NrrdHeaderParser::parse_space(std::string_view desc) {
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

void NrrdHeaderParser::parse_encoding(std::string_view desc) {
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

}  // namespace tfwb::nrrd_detail
