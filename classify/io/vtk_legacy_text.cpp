// The legacy VTK file read as text (vtk_legacy_header.h): words with their line numbers, lines,
// skipped binary blocks, and the format's data type words.
#include <array>

#include "classify/error.h"
#include "classify/io/text_parse.h"
#include "classify/io/vtk_legacy_header.h"

namespace tfwb::vtk_legacy {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

}  // namespace

std::optional<Token> TextCursor::next() {
  std::size_t i = at_.offset;
  while (i < bytes_.size() && is_space(bytes_[i])) {
    if (bytes_[i] == '\n') ++at_.line;
    ++i;
  }
  at_.offset = i;
  if (i == bytes_.size()) return std::nullopt;
  const Cursor start = at_;
  while (i < bytes_.size() && !is_space(bytes_[i])) ++i;
  at_.offset = i;
  return Token{bytes_.substr(start.offset, i - start.offset), start};
}

Token TextCursor::expect(const std::string& what) {
  if (auto token = next()) return *token;
  throw Error(file_, line_position(at_.line), "the file ends where " + what + " should follow");
}

std::vector<Token> TextCursor::rest_of_line() {
  std::vector<Token> words;
  std::size_t i = at_.offset;
  while (i < bytes_.size() && bytes_[i] != '\n') {
    if (is_space(bytes_[i])) {
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < bytes_.size() && !is_space(bytes_[i])) ++i;
    words.push_back({bytes_.substr(start, i - start), {start, at_.line}});
  }
  if (i < bytes_.size()) {
    ++i;
    ++at_.line;
  }
  at_.offset = i;
  return words;
}

std::optional<Token> TextCursor::peek() {
  const Cursor saved = at_;
  auto token = next();
  at_ = saved;
  return token;
}

void TextCursor::skip_bytes(std::size_t count) {
  const std::size_t end = at_.offset + count;
  for (std::size_t i = at_.offset; i < end; ++i)
    if (bytes_[i] == '\n') ++at_.line;
  at_.offset = end;
}

void TextCursor::skip_line_end() {
  while (at_.offset < bytes_.size() && bytes_[at_.offset] != '\n') ++at_.offset;
  if (at_.offset < bytes_.size()) {
    ++at_.offset;
    ++at_.line;
  }
}

DataType data_type(const Token& word, const std::string& file) {
  static const std::array<DataType, 19> types{{
      {"unsigned_char", ScalarType::U8, 1, ""},
      {"char", ScalarType::I8, 1, ""},
      {"signed_char", ScalarType::I8, 1, ""},
      {"unsigned_short", ScalarType::U16, 2, ""},
      {"short", ScalarType::I16, 2, ""},
      {"unsigned_int", ScalarType::U32, 4, ""},
      {"int", ScalarType::I32, 4, ""},
      {"float", ScalarType::F32, 4, ""},
      {"double", ScalarType::F64, 8, ""},
      {"bit", std::nullopt, 0, "bit values (eight to a byte); tfwb reads 8- to 64-bit voxels"},
      {"long", std::nullopt, 0,
       "'long' values, whose size the legacy format leaves to the machine that wrote the file; tfwb holds no "
       "64-bit integer voxels (write the array as int or double)"},
      {"unsigned_long", std::nullopt, 0,
       "'unsigned_long' values, whose size the legacy format leaves to the machine that wrote the file; tfwb "
       "holds no 64-bit integer voxels (write the array as unsigned_int or double)"},
      {"vtktypeint64", std::nullopt, 8, "64-bit integers; tfwb holds no 64-bit integer voxels (use int or double)"},
      {"vtktypeuint64", std::nullopt, 8,
       "64-bit unsigned integers; tfwb holds no 64-bit integer voxels (use unsigned_int or double)"},
      {"vtkidtype", std::nullopt, 4, "ids (vtkIdType), not values to render"},
      {"string", std::nullopt, 0, "text, not numbers"},
      {"utf8_string", std::nullopt, 0, "text, not numbers"},
      {"unicode_string", std::nullopt, 0, "text, not numbers"},
      {"variant", std::nullopt, 0, "variants, not numbers"},
  }};
  for (const DataType& t : types)
    if (iequals(word.text, t.name)) return t;
  throw Error(file, line_position(word.at.line),
              "unknown data type " + quote_token(word.text) +
                  "; the legacy format's types are bit, unsigned_char, char, unsigned_short, short, unsigned_int, "
                  "int, unsigned_long, long, float and double");
}

std::string list_arrays(const std::vector<PointArray>& arrays) {
  std::string out;
  for (const PointArray& a : arrays) {
    if (!out.empty()) out += ", ";
    out += quote_token(a.name) + " (" + a.kind + ")";
  }
  return out.empty() ? "none" : out;
}

}  // namespace tfwb::vtk_legacy
