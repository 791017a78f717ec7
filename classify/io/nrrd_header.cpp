// The NRRD header's lines: the magic, "<field>: <description>" lines checked for name, order and
// repetition, "<key>:=<value>" pairs, comments, the blank line that ends the header; and the checks
// that need the whole header. Field descriptions are read in nrrd_header_fields.cpp, the data
// file lists in nrrd_data_files.cpp.
#include "classify/io/nrrd_header.h"

#include <algorithm>
#include <cmath>

#include "classify/error.h"
#include "classify/io/nrrd_header_parser.h"
#include "classify/io/text_parse.h"

namespace tfwb {
namespace nrrd_detail {

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::tolower(c); });
  return out;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f' || c == '\r'; }

std::string in_quotes(std::string_view text) {
  std::string out(1, '"');
  for (char c : text) out.push_back(c >= 0x20 && c < 0x7f ? c : '?');
  out.push_back('"');
  return out;
}

namespace {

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

}  // namespace

NrrdHeader NrrdHeaderParser::parse() {
  read_magic();
  while (next_line()) {
    if (line_.empty()) {
      header_.ended_by_blank_line = true;
      break;
    }
    if (in_data_file_list_) {
      const std::string_view name = trim(line_);
      if (!name.empty()) add_data_file(std::string(name));
      continue;
    }
    if (line_.front() == '#') continue;  // a comment
    parse_line();
  }
  header_.data_offset = position_;
  finish();
  return std::move(header_);
}

// Next line without its "\n" or "\r\n"; false at the end of the bytes.
bool NrrdHeaderParser::next_line() {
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

void NrrdHeaderParser::read_magic() {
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

void NrrdHeaderParser::parse_line() {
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

void NrrdHeaderParser::parse_key_value(std::string_view key, std::string_view value) {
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

// Checks that need the whole header.
void NrrdHeaderParser::finish() {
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

}  // namespace nrrd_detail

std::size_t NrrdHeader::line_of(const std::string& field) const {
  const auto it = field_lines.find(field);
  return it == field_lines.end() ? 0 : it->second;
}

NrrdHeader parse_nrrd_header(std::string_view bytes, const std::string& file) {
  return nrrd_detail::NrrdHeaderParser(bytes, file).parse();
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
