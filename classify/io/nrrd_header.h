#pragma once
// The header of a NRRD file (teem's format, magics NRRD0001..NRRD0005), parsed to the letter of the
// specification (teem.sourceforge.net/nrrd/format.html): every field it defines is recognised and
// checked for form, its ordering rules are enforced, and anything else is an Error naming the file
// and the line. Field identifiers and descriptors are matched without regard to case, and the
// spaceless spellings teem accepts ("datafile", "lineskip", ...) are accepted too.
#include <cstddef>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "classify/io/byte_io.h"
#include "classify/scalar_type.h"

namespace tfwb {

enum class NrrdEncoding { Raw, Ascii, Hex, Gzip };

// One axis, from the per-axis fields. Absent values: NaN for numbers, "" for strings.
struct NrrdAxis {
  std::size_t size = 0;
  double spacing = std::numeric_limits<double>::quiet_NaN();
  double thickness = std::numeric_limits<double>::quiet_NaN();
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
  std::optional<std::vector<double>> space_direction;  // nullopt: "none" or not given
  std::string kind;    // as written, lower case ("domain", "space", "3-color", ...)
  std::string center;  // "cell", "node" or ""
  std::string label, unit;
};

struct NrrdHeader {
  int version = 0;  // the X of NRRD000X; NRRD00.01 counts as 1
  ScalarType type = ScalarType::U8;
  NrrdEncoding encoding = NrrdEncoding::Raw;
  std::optional<Endian> endian;
  std::vector<NrrdAxis> axes;  // dimension = axes.size(), fastest axis first
  std::string space;           // canonical name ("left-posterior-superior"), "" when not given
  std::size_t space_dimension = 0;  // from "space" or "space dimension"; 0 when neither
  std::optional<std::vector<double>> space_origin;
  std::size_t line_skip = 0;
  long long byte_skip = 0;  // -1: the data are the last bytes (of the file, or of the decompressed stream)
  // Detached data: file names as written (relative names are relative to the header's folder),
  // and the dimension of the piece each file holds. Empty: the data follow the header.
  std::vector<std::string> data_files;
  std::size_t data_file_dimension = 0;
  std::map<std::string, std::string> key_values;   // "key:=value" lines (last one wins)
  std::map<std::string, std::size_t> key_lines;     // key -> its line number
  std::map<std::string, std::size_t> field_lines;  // canonical field name -> its line number

  // Where the data start in the header's file: just after the blank line that ends the header.
  std::size_t data_offset = 0;
  bool ended_by_blank_line = false;  // false: the header ran to the end of the file

  std::size_t dimension() const { return axes.size(); }
  std::size_t line_of(const std::string& field) const;  // 0 when the field is absent
};

// Parses the header at the start of `bytes` (a whole detached header, or at least the header part
// of an attached one). `file` names the file in errors. Throws Error(file, "line N", ...).
NrrdHeader parse_nrrd_header(std::string_view bytes, const std::string& file);

// teem's names for tfwb's voxel types ("unsigned char", "short", ...), as NRRD writers use them.
std::string_view nrrd_type_name(ScalarType type);

}  // namespace tfwb
