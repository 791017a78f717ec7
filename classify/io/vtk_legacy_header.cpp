// The legacy VTK header (vtk_legacy_header.h): magic line, title, ASCII/BINARY, the
// STRUCTURED_POINTS geometry and POINT_DATA, then the walk over the point-data sections, each
// skipped by the size its line declares.
#include <cctype>
#include <cmath>
#include <string>
#include <limits>

#include "classify/error.h"
#include "classify/io/text_parse.h"
#include "classify/io/vtk_legacy_header.h"

namespace tfwb::vtk_legacy {
namespace {

constexpr std::string_view kMagic = "# vtk DataFile Version";

std::string at_line(const Token& t) { return line_position(t.at.line); }

// a * b, or nothing when it overflows size_t.
std::optional<std::size_t> times(std::size_t a, std::size_t b) {
  if (a != 0 && b > std::numeric_limits<std::size_t>::max() / a) return std::nullopt;
  return a * b;
}

std::size_t positive_count(const Token& t, const std::string& file, const std::string& what) {
  const auto v = parse_int64(t.text);
  if (!v || *v < 1)
    throw Error(file, at_line(t), what + " must be a whole number of at least 1, not " + quote_token(t.text));
  return static_cast<std::size_t>(*v);
}

double finite_number(const Token& t, const std::string& file, const std::string& what) {
  const auto v = parse_double(t.text);
  if (!v || !std::isfinite(*v)) throw Error(file, at_line(t), what + " must be a finite number, not " + quote_token(t.text));
  return *v;
}

// VTK writes a space in an array's name as %20 (any byte as %XX).
std::string decoded_name(std::string_view name) {
  std::string out;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const auto hex = [&](std::size_t at) { return at < name.size() && std::isxdigit(static_cast<unsigned char>(name[at])); };
    if (name[i] == '%' && hex(i + 1) && hex(i + 2)) {
      out += static_cast<char>(std::stoi(std::string(name.substr(i + 1, 2)), nullptr, 16));
      i += 2;
      continue;
    }
    out += name[i];
  }
  return out;
}

// Moves past an array's values (count of them), checking that the file holds them.
void skip_values(TextCursor& text, const Header& header, const PointArray& array) {
  const std::string what = array.kind + " " + quote_token(array.name) + " (" + line_position(array.line) + ")";
  const auto count = times(array.components, array.tuples);
  if (!count) throw Error(text.file(), line_position(array.line), what + " declares more values than can be counted");
  if (header.binary) {
    std::optional<std::size_t> bytes;
    if (array.type.name == "bit") bytes = *count / 8 + (*count % 8 != 0);
    else if (array.type.binary_size == 0)
      throw Error(text.file(), line_position(array.line),
                  "cannot step over " + what + ": its values are " + array.type.refusal +
                      ", whose size in a BINARY file is not known");
    else bytes = times(*count, array.type.binary_size);
    const std::size_t left = text.size() - text.at().offset;
    if (!bytes || *bytes > left)
      throw Error(text.file(), "byte " + std::to_string(text.at().offset),
                  "the file is truncated: " + what + " needs " + (bytes ? std::to_string(*bytes) : "too many") +
                      " bytes of data here, the file has " + std::to_string(left) + " left");
    text.skip_bytes(*bytes);
    return;
  }
  if (array.type.name.find("string") != std::string::npos || array.type.name == "variant")
    throw Error(text.file(), line_position(array.line), "cannot step over " + what + ": its values are " + array.type.refusal);
  for (std::size_t i = 0; i < *count; ++i)
    if (!text.next())
      throw Error(text.file(), line_position(text.at().line),
                  "the file is truncated: " + what + " ends after " + std::to_string(i) + " of its " +
                      std::to_string(*count) + " values");
}

// The METADATA block VTK may write after an array (COMPONENT_NAMES, INFORMATION), up to an
// empty line.
void skip_metadata(TextCursor& text) {
  const auto word = text.peek();
  if (!word || !iequals(word->text, "METADATA")) return;
  text.next();
  text.rest_of_line();
  while (text.at().offset < text.size() && !text.rest_of_line().empty()) {
  }
}

// "FIELD name n" and its arrays; `visit` gets each (when given). Returns true when visit did.
bool read_field(TextCursor& text, const Header& header, const Token& keyword,
                const std::function<bool(const PointArray&)>& visit) {
  const std::vector<Token> words = text.rest_of_line();
  if (words.size() < 2) throw Error(text.file(), at_line(keyword), "FIELD needs a name and a number of arrays");
  const std::size_t arrays = positive_count(words[1], text.file(), "FIELD's number of arrays");
  for (std::size_t i = 0; i < arrays; ++i) {
    const Token name = text.expect("FIELD array " + std::to_string(i + 1) + "'s name");
    if (iequals(name.text, "NULL_ARRAY")) continue;
    PointArray a;
    a.name = decoded_name(name.text);
    a.kind = "FIELD";
    a.line = name.at.line;
    a.components = positive_count(text.expect("the number of components of " + quote_token(name.text)), text.file(),
                                  "the number of components of FIELD array " + quote_token(name.text));
    const Token tuples = text.expect("the number of tuples of " + quote_token(name.text));
    const auto n = parse_int64(tuples.text);
    if (!n || *n < 0)
      throw Error(text.file(), at_line(tuples), "the number of tuples of FIELD array " + quote_token(name.text) +
                                                    " must be a whole number, not " + quote_token(tuples.text));
    a.tuples = static_cast<std::size_t>(*n);
    a.type = data_type(text.expect("the data type of " + quote_token(name.text)), text.file());
    text.rest_of_line();
    a.data = text.at();  // BINARY data starts after the line end; ASCII values at the next word
    if (visit && visit(a)) return true;
    skip_values(text, header, a);
    skip_metadata(text);
  }
  return false;
}

// One attribute section of POINT_DATA (not FIELD): its line gives its name, type and width.
PointArray read_attribute(TextCursor& text, const Header& header, const Token& keyword) {
  const std::vector<Token> words = text.rest_of_line();
  const std::string kind = [&] {
    std::string k(keyword.text);
    for (char& c : k) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    return k;
  }();
  PointArray a;
  a.kind = kind;
  a.line = keyword.at.line;
  a.tuples = header.point_count;
  const auto need = [&](std::size_t n, const char* what) {
    if (words.size() < n) throw Error(text.file(), at_line(keyword), kind + " needs " + what);
  };
  if (kind == "COLOR_SCALARS") {
    need(2, "a name and a number of values");
    a.components = positive_count(words[1], text.file(), "COLOR_SCALARS' number of values");
    a.type = data_type({header.binary ? "unsigned_char" : "float", words[1].at}, text.file());
  } else if (kind == "TEXTURE_COORDINATES") {
    need(3, "a name, a dimension and a data type");
    a.components = positive_count(words[1], text.file(), "TEXTURE_COORDINATES' dimension");
    a.type = data_type(words[2], text.file());
  } else {
    need(2, "a name and a data type");
    a.type = data_type(words[1], text.file());
    if (kind == "VECTORS" || kind == "NORMALS") a.components = 3;
    if (kind == "TENSORS") a.components = 9;
    if (kind == "TENSORS6") a.components = 6;
    if (kind == "SCALARS" && words.size() > 2)
      a.components = positive_count(words[2], text.file(), "SCALARS' number of components");
  }
  a.name = decoded_name(words[0].text);
  if (kind == "SCALARS") {
    // LOOKUP_TABLE name: required by the format, missing in some files in the wild.
    if (const auto next = text.peek(); next && iequals(next->text, "LOOKUP_TABLE")) {
      text.next();
      text.rest_of_line();
    }
  }
  a.data = text.at();  // BINARY data starts after the line end; ASCII values at the next word
  return a;
}

bool is_attribute(std::string_view word) {
  for (std::string_view k : {"SCALARS", "COLOR_SCALARS", "VECTORS", "NORMALS", "TEXTURE_COORDINATES", "TENSORS",
                             "TENSORS6", "GLOBAL_IDS", "PEDIGREE_IDS", "EDGE_FLAGS"})
    if (iequals(word, k)) return true;
  return false;
}

void read_triple(TextCursor& text, const Token& keyword, Vec3d& out, bool positive) {
  const std::string key(keyword.text);
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const Token t = text.expect(key + "'s " + "xyz"[axis] + " value");
    out[axis] = finite_number(t, text.file(), key + "'s " + "xyz"[axis] + " value");
    if (positive && out[axis] <= 0.0)
      throw Error(text.file(), at_line(t), key + "'s " + "xyz"[axis] + " value must be greater than 0, not " +
                                               quote_token(t.text) + " (tfwb does not flip axes)");
  }
}

void read_first_lines(TextCursor& text, Header& h) {
  const std::string_view bytes = text.bytes();
  const std::size_t end1 = bytes.find('\n');
  const std::string_view line1 = trim(bytes.substr(0, end1));
  if (line1.size() < kMagic.size() || !iequals(line1.substr(0, kMagic.size()), kMagic))
    throw Error(text.file(), "line 1",
                "not a legacy VTK file: the first line must be '# vtk DataFile Version x.y', not " + quote_token(line1));
  if (end1 == std::string_view::npos)
    throw Error(text.file(), "line 1", "the file ends after its first line; the title line and ASCII or BINARY follow it");
  text.skip_line_end();  // line 1
  text.skip_line_end();  // line 2, the title
  const Token mode = text.expect("ASCII or BINARY");
  if (iequals(mode.text, "BINARY")) h.binary = true;
  else if (!iequals(mode.text, "ASCII"))
    throw Error(text.file(), at_line(mode), "the line after the title must say ASCII or BINARY, not " + quote_token(mode.text));
  const Token dataset = text.expect("DATASET");
  if (!iequals(dataset.text, "DATASET"))
    throw Error(text.file(), at_line(dataset),
                "expected DATASET STRUCTURED_POINTS after " + std::string(h.binary ? "BINARY" : "ASCII") + ", found " +
                    quote_token(dataset.text));
  const Token kind = text.expect("the DATASET type");
  if (iequals(kind.text, "STRUCTURED_POINTS")) return;
  for (std::string_view other : {"STRUCTURED_GRID", "RECTILINEAR_GRID", "POLYDATA", "UNSTRUCTURED_GRID"})
    if (iequals(kind.text, other))
      throw Error(text.file(), at_line(kind),
                  "tfwb reads STRUCTURED_POINTS (image data); this file holds a " + std::string(other));
  throw Error(text.file(), at_line(kind),
              "unknown DATASET type " + quote_token(kind.text) + "; tfwb reads STRUCTURED_POINTS (image data)");
}

}  // namespace

Header parse_header(TextCursor& text) {
  Header h;
  read_first_lines(text, h);
  std::optional<std::size_t> dims_line, spacing_line, origin_line;
  const auto once = [&](std::optional<std::size_t>& seen, const Token& t) {
    if (seen)
      throw Error(text.file(), at_line(t), std::string(t.text) + " is given twice (first on line " +
                                               std::to_string(*seen) + ")");
    seen = t.at.line;
  };
  for (;;) {
    const auto word = text.next();
    if (!word)
      throw Error(text.file(), line_position(text.at().line),
                  "the file ends before POINT_DATA: it holds no values at the grid points");
    const Token t = *word;
    if (iequals(t.text, "DIMENSIONS")) {
      once(dims_line, t);
      for (std::size_t axis = 0; axis < 3; ++axis)
        h.dims[axis] = positive_count(text.expect("DIMENSIONS' values"), text.file(),
                                      std::string("DIMENSIONS' ") + "xyz"[axis] + " value");
    } else if (iequals(t.text, "SPACING") || iequals(t.text, "ASPECT_RATIO")) {
      once(spacing_line, t);
      read_triple(text, t, h.spacing, true);
    } else if (iequals(t.text, "ORIGIN")) {
      once(origin_line, t);
      read_triple(text, t, h.origin, false);
    } else if (iequals(t.text, "FIELD")) {
      read_field(text, h, t, nullptr);  // the dataset's own field data: not values at the points
    } else if (iequals(t.text, "CELL_DATA")) {
      throw Error(text.file(), at_line(t),
                  "the data is CELL_DATA (one value per cell); tfwb reads POINT_DATA (values at the grid points)");
    } else if (iequals(t.text, "POINT_DATA")) {
      if (!dims_line) throw Error(text.file(), at_line(t), "DIMENSIONS must come before POINT_DATA");
      const Token n = text.expect("POINT_DATA's number of points");
      h.point_count = positive_count(n, text.file(), "POINT_DATA's number of points");
      const auto plane = times(h.dims[0], h.dims[1]);
      const auto points = plane ? times(*plane, h.dims[2]) : std::nullopt;
      if (!points || *points != h.point_count)
        throw Error(text.file(), at_line(t),
                    "POINT_DATA " + std::to_string(h.point_count) + " does not match DIMENSIONS " +
                        std::to_string(h.dims[0]) + " " + std::to_string(h.dims[1]) + " " + std::to_string(h.dims[2]) +
                        (points ? " (" + std::to_string(*points) + " points)" : std::string(" (too many points)")));
      text.rest_of_line();
      h.point_data = text.at();
      return h;
    } else {
      throw Error(text.file(), at_line(t),
                  "unknown keyword " + quote_token(t.text) +
                      " in STRUCTURED_POINTS; expected DIMENSIONS, SPACING, ORIGIN or POINT_DATA");
    }
  }
}

bool scan_point_arrays(TextCursor& text, const Header& header, const std::function<bool(const PointArray&)>& visit) {
  text.seek(header.point_data);
  for (;;) {
    const auto word = text.next();
    if (!word) return false;
    const Token t = *word;
    if (iequals(t.text, "CELL_DATA")) return true;
    if (iequals(t.text, "FIELD")) {
      if (read_field(text, header, t, visit)) return false;
      continue;
    }
    if (iequals(t.text, "LOOKUP_TABLE")) {  // a colour table of its own: name, size, 4 values each
      const std::vector<Token> words = text.rest_of_line();
      if (words.size() < 2) throw Error(text.file(), at_line(t), "LOOKUP_TABLE needs a name and a size");
      PointArray table;
      table.name = decoded_name(words[0].text);
      table.kind = "LOOKUP_TABLE";
      table.line = t.at.line;
      table.components = 4;
      table.tuples = positive_count(words[1], text.file(), "LOOKUP_TABLE's size");
      table.type = data_type({header.binary ? "unsigned_char" : "float", words[1].at}, text.file());
      skip_values(text, header, table);
      continue;
    }
    if (!is_attribute(t.text))
      throw Error(text.file(), at_line(t),
                  "unknown point-data section " + quote_token(t.text) +
                      "; expected SCALARS, FIELD, VECTORS, NORMALS, TENSORS, TEXTURE_COORDINATES, COLOR_SCALARS, "
                      "LOOKUP_TABLE or CELL_DATA");
    const PointArray a = read_attribute(text, header, t);
    if (visit(a)) return false;
    skip_values(text, header, a);
    skip_metadata(text);
  }
}

}  // namespace tfwb::vtk_legacy
