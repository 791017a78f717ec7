#pragma once
// The NRRD header parser behind parse_nrrd_header (nrrd_header.h), shared by the files that define
// it: nrrd_header.cpp reads the lines, the magic and the key/value pairs and checks the whole
// header, nrrd_header_fields.cpp reads each field's description and nrrd_data_files.cpp the
// "data file" field (one name, a numbered pattern or a LIST). Not part of the interface.
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "classify/error.h"
#include "classify/io/nrrd_header.h"

namespace tfwb::nrrd_detail {

constexpr std::size_t kMaxDimension = 16;  // the spec: readers must handle dimension up to 16
// Bounds on the "data file" names, whatever the header asks for: no folder of slices holds a
// million files, and the names together stay under what a header itself may be (64 MiB), so
// that a small header cannot make millions of long names.
constexpr std::size_t kMaxDataFiles = 1'000'000;
constexpr std::size_t kMaxDataFileNameBytes = std::size_t{64} << 20;

std::string lower(std::string_view text);
bool is_space(char c);
// Quoted for a message; bytes that are not printable ASCII (binary data read as a header line)
// show as '?'.
std::string in_quotes(std::string_view text);

class NrrdHeaderParser {
 public:
  NrrdHeaderParser(std::string_view bytes, const std::string& file) : bytes_(bytes), file_(file) {}

  NrrdHeader parse();

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw Error(file_, line_position(line_number_), message);
  }
  [[noreturn]] void fail_at(std::size_t line, const std::string& message) const {
    throw Error(file_, line ? line_position(line) : std::string(), message);
  }

  // The lines (nrrd_header.cpp).
  bool next_line();
  void read_magic();
  void parse_line();
  void parse_key_value(std::string_view key, std::string_view value);
  void finish();

  // The fields' descriptions (nrrd_header_fields.cpp).
  std::size_t dimension() const { return header_.axes.size(); }
  std::vector<std::string_view> axis_words(const std::string& field, std::string_view desc);
  double number(const std::string& field, std::string_view word);
  long long integer(const std::string& field, std::string_view word);
  std::vector<double> vector(const std::string& field, std::string_view& text);
  std::vector<std::optional<std::vector<double>>> vectors(const std::string& field, std::string_view desc,
                                                          std::size_t count, bool allow_none);
  std::vector<std::string> quoted_strings(const std::string& field, std::string_view desc, std::size_t count);
  void parse_field(const std::string& name, std::string_view desc);
  void parse_type(std::string_view desc);
  void parse_space(std::string_view desc);
  void parse_encoding(std::string_view desc);

  // The data files (nrrd_data_files.cpp).
  void parse_data_file(std::string_view desc);
  std::size_t subdimension(std::string_view word);
  void check_data_file_count();
  void add_data_file(std::string name);

  std::string_view bytes_;
  const std::string& file_;
  std::size_t position_ = 0;
  std::size_t line_number_ = 0;
  std::string_view line_;
  bool in_data_file_list_ = false;
  bool single_data_file_ = false;
  std::size_t data_file_name_bytes_ = 0;
  NrrdHeader header_;
};

}  // namespace tfwb::nrrd_detail
