#pragma once
// The legacy VTK (.vtk) file's structure as vtk_legacy_reader.cpp needs it: the header lines
// (magic, title, ASCII or BINARY, DATASET STRUCTURED_POINTS and its geometry, POINT_DATA n) and
// the point-data arrays that follow, each with where its data starts. Arrays that are not wanted
// are skipped by their sizes, so only the chosen one is decoded. Not part of the interface.
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "classify/scalar_type.h"
#include "classify/volume.h"

namespace tfwb::vtk_legacy {

// A place in the file: the byte offset of the next character and its 1-based line.
struct Cursor {
  std::size_t offset = 0;
  std::size_t line = 1;
};

// A word of the file's text and where it starts.
struct Token {
  std::string_view text;
  Cursor at;
};

// The file's bytes read as text: words, lines and skipped binary blocks, with line numbers.
class TextCursor {
 public:
  TextCursor(std::string_view bytes, const std::string& file) : bytes_(bytes), file_(file) {}

  // The next word, skipping spaces, tabs and line ends; nothing at the end of the file.
  std::optional<Token> next();
  // The next word, which must be there: throws naming `what` at the end of the file.
  Token expect(const std::string& what);
  // The words on the rest of the current line, and moves past its line end.
  std::vector<Token> rest_of_line();
  // The first word of the next line that has one, without moving.
  std::optional<Token> peek();
  // Moves `count` bytes on (binary data), counting the line ends in them.
  void skip_bytes(std::size_t count);
  // Moves past the line end after the last word read (where BINARY data starts).
  void skip_line_end();

  Cursor at() const { return at_; }
  void seek(Cursor at) { at_ = at; }
  std::size_t size() const { return bytes_.size(); }
  std::string_view bytes() const { return bytes_; }
  const std::string& file() const { return file_; }

 private:
  std::string_view bytes_;
  const std::string& file_;
  Cursor at_;
};

// A data type word of the format ("unsigned_short") and what tfwb makes of it.
struct DataType {
  std::string name;                // as written in the file, lower case
  std::optional<ScalarType> type;  // tfwb's voxel type; empty when tfwb cannot hold it
  std::size_t binary_size = 0;     // bytes per value in BINARY files; 0: bits ("bit") or unknown
  std::string refusal;             // why tfwb cannot hold it, for messages
};
// Throws Error at `word` when the word names no data type of the format.
DataType data_type(const Token& word, const std::string& file);

// One point-data array: a SCALARS section or an array of a FIELD, or another attribute
// (VECTORS, NORMALS, ...), which is listed but never read.
struct PointArray {
  std::string name;  // %XX escapes (VTK writes a space as %20) decoded
  std::string kind;  // "SCALARS", "FIELD", "VECTORS", ...
  DataType type;
  std::size_t components = 1;
  std::size_t tuples = 0;
  std::size_t line = 0;  // of its section's (or FIELD array's) first line
  Cursor data;           // where its values start
};

struct Header {
  bool binary = false;
  Dims dims{0, 0, 0};
  Vec3d spacing{1.0, 1.0, 1.0};
  Vec3d origin{0.0, 0.0, 0.0};
  std::size_t point_count = 0;  // POINT_DATA n, equal to the product of the dims
  Cursor point_data;            // just after the POINT_DATA line
};

// Reads the header up to and including POINT_DATA n. Throws Error naming the line.
Header parse_header(TextCursor& text);

// Walks the point-data arrays in order, skipping each one's data, and calls `visit` with each;
// stops when `visit` returns true (the array wanted is found), at CELL_DATA or at the end of the
// file. Returns whether CELL_DATA followed. Throws Error naming the line or byte on a malformed or
// truncated section.
bool scan_point_arrays(TextCursor& text, const Header& header, const std::function<bool(const PointArray&)>& visit);

// "'a' (SCALARS), 'b' (FIELD)" for messages.
std::string list_arrays(const std::vector<PointArray>& arrays);

}  // namespace tfwb::vtk_legacy
