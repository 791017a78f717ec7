// The NRRD header's "data file" field: one file name, a printf-style numbered pattern with its
// first, last and step numbers, or LIST followed by one name a line; and the check that the
// files' count matches the pieces the sizes call for.
#include <algorithm>
#include <cctype>
#include <functional>

#include "classify/io/nrrd_header_parser.h"
#include "classify/io/text_parse.h"

namespace tfwb::nrrd_detail {
namespace {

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
    std::string digits = magnitude_digits(number);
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

}  // namespace

void NrrdHeaderParser::parse_data_file(std::string_view desc) {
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
  const std::optional<NumberedRange> range = numbered_range(first, last, step);
  if (!range)
    fail("data file: the last file number " + std::to_string(last) + " cannot be reached from " +
         std::to_string(first) + " in steps of " + std::to_string(step));
  if (range->count > kMaxDataFiles)
    fail("data file: " + std::to_string(range->count) + " data files is more than this reader accepts (at most " +
         std::to_string(kMaxDataFiles) + ")");
  for (std::uint64_t i = 0; i < range->count; ++i)
    add_data_file(format_file_name(words[0], numbered_value(first, step, i),
                                   [this](std::string m) { fail("data file: " + m); }));
}

void NrrdHeaderParser::add_data_file(std::string name) {
  if (header_.data_files.size() == kMaxDataFiles)
    fail("data file: the LIST names more than " + std::to_string(kMaxDataFiles) + " data files, more than this reader accepts");
  data_file_name_bytes_ += name.size();
  if (data_file_name_bytes_ > kMaxDataFileNameBytes)
    fail("data file: the " + std::to_string(header_.data_files.size() + 1) + " data file names come to more than " +
         std::to_string(kMaxDataFileNameBytes >> 20) + " MiB; this reader accepts at most that");
  header_.data_files.push_back(std::move(name));
}

std::size_t NrrdHeaderParser::subdimension(std::string_view word) {
  const auto d = parse_int64(word);
  if (!d || *d < 1 || *d > static_cast<long long>(dimension()))
    fail("data file: the dimension of each file's piece, " + in_quotes(word) + ", must be between 1 and the dimension " +
         std::to_string(dimension()));
  return static_cast<std::size_t>(*d);
}

void NrrdHeaderParser::check_data_file_count() {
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

}  // namespace tfwb::nrrd_detail
