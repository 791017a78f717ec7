// Reading NRRD files into a Volume: the header (nrrd_header.h), then the data, attached or in one or
// more detached files, raw / gzip / ascii / hex, byte order and the geometry of the axes.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/nrrd_header.h"
#include "classify/io/nrrd_orientation.h"
#include "classify/io/nrrd_reader.h"
#include "classify/io/nrrd_value_mapping.h"

namespace tfwb {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kHeaderLimitBytes = std::size_t{64} << 20;

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using FilePtr = std::unique_ptr<std::FILE, FileCloser>;

FilePtr open_file(const fs::path& path, const std::string& missing_context) {
  require_regular_file(path, missing_context);
  FilePtr file(std::fopen(path.c_str(), "rb"));
  if (!file) throw Error(path.string(), "", std::string("cannot open file: ") + std::strerror(errno) + missing_context);
  return file;
}

std::uint64_t file_size(std::FILE* file) {
  const off_t here = ftello(file);
  fseeko(file, 0, SEEK_END);
  const off_t size = ftello(file);
  fseeko(file, here, SEEK_SET);
  return size < 0 ? 0 : static_cast<std::uint64_t>(size);
}

// The header of an attached or detached file: bytes up to and including the blank line that ends
// it, or the whole file when there is none.
std::string read_header_bytes(std::FILE* file, const std::string& path) {
  std::string bytes;
  std::size_t scanned = 0, line_start = 0;
  char chunk[1 << 16];
  while (true) {
    const std::size_t n = std::fread(chunk, 1, sizeof chunk, file);
    bytes.append(chunk, n);
    if (bytes.compare(0, 4, "NRRD") != 0) return bytes;  // not a NRRD: the magic check says so
    for (; scanned < bytes.size(); ++scanned) {
      if (bytes[scanned] != '\n') continue;
      std::size_t length = scanned - line_start;
      if (length > 0 && bytes[scanned - 1] == '\r') --length;
      if (length == 0 && line_start > 0) {  // a blank line (not the first) ends the header
        bytes.resize(scanned + 1);
        return bytes;
      }
      line_start = scanned + 1;
    }
    if (n < sizeof chunk) {
      if (std::ferror(file)) throw Error(path, "", "read failed: " + std::string(std::strerror(errno)));
      return bytes;  // the header runs to the end of the file (a detached header)
    }
    if (bytes.size() > kHeaderLimitBytes)
      throw Error(path, "", "no blank line ends the header within the first 64 MiB: not a NRRD header");
  }
}

std::string describe(const NrrdHeader& header) {
  std::string text = "sizes";
  for (const NrrdAxis& axis : header.axes) text += " " + std::to_string(axis.size);
  return text + " of " + std::string(nrrd_type_name(header.type));
}

// Which header axis becomes each volume axis (x, y, z); -1: a size-1 axis the file does not have.
using AxisMap = std::array<int, 3>;

bool is_domain_kind(const std::string& kind) {
  return kind.empty() || kind == "domain" || kind == "space" || kind == "time";
}

AxisMap map_axes(const NrrdHeader& header, const std::string& path) {
  const std::size_t dim = header.dimension();
  const std::size_t line = header.line_of("dimension");
  std::vector<int> kept;
  if (dim == 2 || dim == 3) {
    for (std::size_t a = 0; a < dim; ++a) kept.push_back(static_cast<int>(a));
  } else if (dim == 4) {
    // A 4-D file holds a volume when one axis has size 1: prefer one the kinds call non-spatial,
    // then the leading (fastest) axis, then any other.
    int drop = -1;
    for (std::size_t a = 0; a < dim && drop < 0; ++a)
      if (header.axes[a].size == 1 && !header.axes[a].kind.empty() &&
          (!is_domain_kind(header.axes[a].kind) || header.axes[a].kind == "time"))
        drop = static_cast<int>(a);
    for (std::size_t a = 0; a < dim && drop < 0; ++a)
      if (header.axes[a].size == 1) drop = static_cast<int>(a);
    if (drop < 0)
      throw Error(path, line_position(line),
                  "dimension 4 (" + describe(header) +
                      "): tfwb reads 3-D scalar volumes, and no axis has size 1 to drop");
    for (std::size_t a = 0; a < dim; ++a)
      if (static_cast<int>(a) != drop) kept.push_back(static_cast<int>(a));
  } else {
    throw Error(path, line_position(line),
                "dimension " + std::to_string(dim) +
                    ": tfwb reads 3-D volumes (dimension 3), single slices (dimension 2) and 4-D files with "
                    "an axis of size 1");
  }
  for (int a : kept) {
    const NrrdAxis& axis = header.axes[static_cast<std::size_t>(a)];
    if (axis.size > 1 && !is_domain_kind(axis.kind))
      throw Error(path, line_position(header.line_of("kinds")),
                  "axis " + std::to_string(a) + " has kind " + axis.kind +
                      ": tfwb reads scalar volumes, whose kept axes must be domain axes (domain, space, time)");
  }
  AxisMap map{-1, -1, -1};
  for (std::size_t i = 0; i < kept.size(); ++i) map[i] = kept[i];
  return map;
}

// Spacing = length of the space direction, else |spacings|, else 1 (spec: unknown spacing).
double axis_spacing(const NrrdHeader& header, int a, const std::string& path) {
  if (a < 0) return 1.0;
  const NrrdAxis& axis = header.axes[static_cast<std::size_t>(a)];
  if (axis.space_direction) {
    double sum = 0.0;
    for (double c : *axis.space_direction) sum += c * c;
    const double length = std::sqrt(sum);
    if (!(length > 0.0))
      throw Error(path, line_position(header.line_of("space directions")),
                  "space directions: axis " + std::to_string(a) + " has a zero-length direction");
    if (!std::isfinite(length))
      throw Error(path, line_position(header.line_of("space directions")),
                  "space directions: the length of axis " + std::to_string(a) +
                      "'s direction overflows (its components are too large for a spacing)");
    return length;
  }
  if (std::isnan(axis.spacing)) return 1.0;
  const double spacing = std::fabs(axis.spacing);
  if (!(spacing > 0.0) || !std::isfinite(spacing))
    throw Error(path, line_position(header.line_of("spacings")),
                "spacings: axis " + std::to_string(a) + " has spacing " + std::to_string(axis.spacing) +
                    "; a spacing must be non-zero and finite (nan when unknown)");
  return spacing;
}

// Origin = space origin, else the axis mins (moved to the first sample's centre when cell-centred).
Vec3d volume_origin(const NrrdHeader& header, const AxisMap& map, const Vec3d& spacing) {
  Vec3d origin{0.0, 0.0, 0.0};
  if (header.space_origin) {
    for (std::size_t i = 0; i < 3 && i < header.space_origin->size(); ++i)
      origin[i] = std::isfinite((*header.space_origin)[i]) ? (*header.space_origin)[i] : 0.0;
    return origin;
  }
  for (std::size_t i = 0; i < 3; ++i) {
    if (map[i] < 0) continue;
    const NrrdAxis& axis = header.axes[static_cast<std::size_t>(map[i])];
    if (!std::isfinite(axis.min)) continue;
    origin[i] = axis.min + (axis.center == "cell" ? 0.5 * spacing[i] : 0.0);
  }
  return origin;
}

// ----- the data -----

struct DataSource {
  fs::path path;
  std::uint64_t offset = 0;   // where this file's data part starts (after an attached header)
  std::size_t first_line = 1;  // line number of that point, for ascii errors
};

void skip_lines(std::FILE* file, std::size_t lines, const std::string& path) {
  for (std::size_t done = 0; done < lines; ++done) {
    int c;
    while ((c = std::getc(file)) != EOF && c != '\n') {
    }
    if (c == EOF)
      throw Error(path, "", "line skip: " + std::to_string(lines) + " lines to skip, but the file ends after " +
                                std::to_string(done) + " lines");
  }
}

std::vector<char> read_rest(std::FILE* file, const std::string& path) {
  std::vector<char> bytes;
  const std::uint64_t size = file_size(file);
  const std::uint64_t here = static_cast<std::uint64_t>(std::max<off_t>(ftello(file), 0));
  bytes.resize(size > here ? static_cast<std::size_t>(size - here) : 0);
  const std::size_t got = bytes.empty() ? 0 : std::fread(bytes.data(), 1, bytes.size(), file);
  if (got != bytes.size()) throw Error(path, "", "read failed before the end of the file");
  return bytes;
}

std::string size_text(std::size_t bytes) { return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes"); }

void read_raw(std::FILE* file, const NrrdHeader& header, std::span<std::byte> out, const std::string& path) {
  const std::uint64_t size = file_size(file);
  const std::uint64_t here = static_cast<std::uint64_t>(std::max<off_t>(ftello(file), 0));
  std::uint64_t start = here + static_cast<std::uint64_t>(std::max<long long>(header.byte_skip, 0));
  if (header.byte_skip == -1) {
    if (size < here + out.size())
      throw Error(path, "",
                  "data too short: expected " + size_text(out.size()) + " at the end of the file (byte skip: -1) "
                      "but found " + size_text(size > here ? static_cast<std::size_t>(size - here) : 0) + " (" +
                      describe(header) + ")");
    start = size - out.size();
  }
  const std::size_t available = size > start ? static_cast<std::size_t>(size - start) : 0;
  if (available < out.size())
    throw Error(path, "",
                "data too short: expected " + size_text(out.size()) + " but found " + size_text(available) +
                    (header.byte_skip > 0 ? " after skipping " + size_text(static_cast<std::size_t>(header.byte_skip)) : "") +
                    " (" + describe(header) + ")");
  if (fseeko(file, static_cast<off_t>(start), SEEK_SET) != 0 ||
      std::fread(out.data(), 1, out.size(), file) != out.size())
    throw Error(path, "", "read failed: " + std::string(std::strerror(errno)));
}

void read_gzip(std::FILE* file, const NrrdHeader& header, std::span<std::byte> out, const std::string& path) {
  const std::vector<char> compressed = read_rest(file, path);
  const std::span<const std::byte> in(reinterpret_cast<const std::byte*>(compressed.data()), compressed.size());
  // The byte skip counts bytes of the decompressed stream; -1 takes its last bytes. Inflating goes
  // straight into the volume and stops once it is full: gzip data beyond it are not read.
  const std::uint64_t skip = header.byte_skip > 0 ? static_cast<std::uint64_t>(header.byte_skip) : 0;
  const std::uint64_t seen = header.byte_skip == -1 ? inflate_tail(in, out, path) : inflate_into(in, skip, out, path);
  if (seen < skip + out.size())
    throw Error(path, "",
                "data too short: expected " + size_text(out.size()) +
                    (skip ? " after skipping " + size_text(static_cast<std::size_t>(skip)) : std::string()) +
                    " but the gzip data hold " + size_text(static_cast<std::size_t>(seen)) + " (" + describe(header) + ")");
}

std::size_t line_at(const std::vector<char>& text, std::size_t offset, std::size_t first_line) {
  return first_line + static_cast<std::size_t>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

bool is_separator(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f' || c == ','; }

template <class T>
std::optional<T> parse_ascii_value(std::string_view word) {
  if (!word.empty() && word.front() == '+') word.remove_prefix(1);
  const char* end = word.data() + word.size();
  if constexpr (std::is_floating_point_v<T>) {
    T value{};
    const auto r = std::from_chars(word.data(), end, value);
    if (r.ptr != end || word.empty()) return std::nullopt;
    if (r.ec == std::errc::result_out_of_range) {
      // Too small for T rounds to a denormal or zero (as strtod does); too large is an error.
      double wide = 0.0;
      const auto d = std::from_chars(word.data(), end, wide);
      if (d.ec == std::errc() && std::fabs(wide) <= static_cast<double>(std::numeric_limits<T>::max()))
        return static_cast<T>(wide);
      const bool tiny_exponent = word.find("e-") != std::string_view::npos || word.find("E-") != std::string_view::npos;
      if (d.ec == std::errc::result_out_of_range && tiny_exponent) return word.front() == '-' ? T(-0.0) : T(0.0);
      return std::nullopt;
    }
    if (r.ec != std::errc()) return std::nullopt;
    return value;
  } else {
    long long value = 0;
    auto r = std::from_chars(word.data(), end, value);
    if (r.ec != std::errc() || r.ptr != end || word.empty()) {
      // An integral value written as a float ("3.0", "1e3") is accepted; "2.7" is not.
      double real = 0.0;
      const auto d = std::from_chars(word.data(), end, real);
      if (d.ec != std::errc() || d.ptr != end || word.empty() || real != std::floor(real) ||
          !(std::fabs(real) < 9.2e18))
        return std::nullopt;
      value = static_cast<long long>(real);
    }
    if (value < static_cast<long long>(std::numeric_limits<T>::min()) ||
        value > static_cast<long long>(std::numeric_limits<T>::max()))
      return std::nullopt;
    return static_cast<T>(value);
  }
}

void read_ascii(std::FILE* file, const NrrdHeader& header, std::span<std::byte> out, const DataSource& source,
                std::size_t skipped_lines) {
  const std::string path = source.path.string();
  if (header.byte_skip == -1)
    throw Error(path, "", "byte skip: -1 (data at the end of the file) works only with raw and gzip data, not ascii");
  const std::vector<char> text = read_rest(file, path);
  const std::size_t first_line = source.first_line + skipped_lines;
  std::size_t i = static_cast<std::size_t>(header.byte_skip);
  if (i > text.size())
    throw Error(path, "", "byte skip: " + std::to_string(header.byte_skip) + " is beyond the end of the data");
  visit_scalar(header.type, [&](auto tag) {
    using T = decltype(tag);
    T* values = reinterpret_cast<T*>(out.data());
    const std::size_t count = out.size() / sizeof(T);
    for (std::size_t n = 0; n < count; ++n) {
      while (i < text.size() && is_separator(text[i])) ++i;
      if (i >= text.size())
        throw Error(path, line_position(line_at(text, i, first_line)),
                    "data too short: expected " + std::to_string(count) + " ascii values but found " +
                        std::to_string(n) + " (" + describe(header) + ")");
      const std::size_t start = i;
      while (i < text.size() && !is_separator(text[i])) ++i;
      const std::string_view word(text.data() + start, i - start);
      const auto value = parse_ascii_value<T>(word);
      if (!value)
        throw Error(path, line_position(line_at(text, start, first_line)),
                    "ascii value " + std::to_string(n + 1) + " of " + std::to_string(count) + ", \"" +
                        std::string(word.substr(0, 40)) + "\", is not a value of type " +
                        std::string(nrrd_type_name(header.type)));
      std::memcpy(values + n, &*value, sizeof(T));
    }
  });
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

void read_hex(std::FILE* file, const NrrdHeader& header, std::span<std::byte> out, const DataSource& source,
              std::size_t skipped_lines) {
  const std::string path = source.path.string();
  if (header.byte_skip == -1)
    throw Error(path, "", "byte skip: -1 (data at the end of the file) works only with raw and gzip data, not hex");
  const std::vector<char> text = read_rest(file, path);
  const std::size_t first_line = source.first_line + skipped_lines;
  std::size_t i = static_cast<std::size_t>(header.byte_skip);
  if (i > text.size())
    throw Error(path, "", "byte skip: " + std::to_string(header.byte_skip) + " is beyond the end of the data");
  for (std::size_t n = 0; n < out.size(); ++n) {
    int digits[2];
    for (int& digit : digits) {
      while (i < text.size() && is_separator(text[i]) && text[i] != ',') ++i;
      if (i >= text.size())
        throw Error(path, line_position(line_at(text, i, first_line)),
                    "data too short: expected " + size_text(out.size()) + " of hex data but found " +
                        size_text(n) + " (" + describe(header) + ")");
      digit = hex_digit(text[i]);
      if (digit < 0)
        throw Error(path, line_position(line_at(text, i, first_line)),
                    std::string("hex data: '") + text[i] + "' is not a hexadecimal digit");
      ++i;
    }
    out[n] = static_cast<std::byte>(digits[0] * 16 + digits[1]);
  }
}

std::string piece_context(const DataSource& source, const std::string& header_path) {
  return source.path == fs::path(header_path) ? std::string() : " (data file named by " + header_path + ")";
}

void read_piece(const DataSource& source, const NrrdHeader& header, std::span<std::byte> out,
                const std::string& header_path) {
  const std::string path = source.path.string();
  FilePtr file = open_file(source.path, piece_context(source, header_path));
  if (fseeko(file.get(), static_cast<off_t>(source.offset), SEEK_SET) != 0)
    throw Error(path, "", "cannot seek to the data");
  skip_lines(file.get(), header.line_skip, path);
  switch (header.encoding) {
    case NrrdEncoding::Raw: return read_raw(file.get(), header, out, path);
    case NrrdEncoding::Gzip: return read_gzip(file.get(), header, out, path);
    case NrrdEncoding::Ascii: return read_ascii(file.get(), header, out, source, header.line_skip);
    case NrrdEncoding::Hex: return read_hex(file.get(), header, out, source, header.line_skip);
  }
}

// The message for ascii or hex data certainly shorter than the piece (fewer bytes than values or
// digits): the values found, counted without decoding them.
[[noreturn]] void too_few_values(const DataSource& source, const NrrdHeader& header, std::size_t piece) {
  const std::string path = source.path.string();
  const bool hex = header.encoding == NrrdEncoding::Hex;
  if (header.byte_skip == -1)
    throw Error(path, "", std::string("byte skip: -1 (data at the end of the file) works only with raw and gzip data, not ") +
                              (hex ? "hex" : "ascii"));
  FilePtr file = open_file(source.path, "");
  fseeko(file.get(), static_cast<off_t>(source.offset), SEEK_SET);
  skip_lines(file.get(), header.line_skip, path);
  const std::vector<char> text = read_rest(file.get(), path);
  std::size_t found = 0;
  for (std::size_t i = std::min(text.size(), static_cast<std::size_t>(header.byte_skip)); i < text.size(); ++i)
    found += hex ? !is_separator(text[i]) : !is_separator(text[i]) && (i == 0 || is_separator(text[i - 1]));
  const std::string position = line_position(line_at(text, text.size(), source.first_line + header.line_skip));
  if (hex)
    throw Error(path, position, "data too short: expected " + size_text(piece) + " of hex data but found " +
                                    size_text(found / 2) + " (" + describe(header) + ")");
  throw Error(path, position, "data too short: expected " + std::to_string(piece / scalar_size(header.type)) +
                                  " ascii values but found " + std::to_string(found) + " (" + describe(header) + ")");
}

// Before the volume is allocated: each data file must be able to hold its piece, as far as its size
// tells (raw: the bytes after the skip; gzip: what deflate's 1032:1 can inflate to; ascii and hex:
// a byte per value or per hex digit), so that a small file declaring gigabytes costs nothing.
void check_piece_length(const DataSource& source, const NrrdHeader& header, std::size_t piece,
                        const std::string& header_path) {
  const std::string path = source.path.string();
  require_regular_file(source.path, piece_context(source, header_path));
  std::error_code ec;
  const std::uint64_t size = fs::file_size(source.path, ec);
  if (ec) return;  // reading says why
  const std::uint64_t have = size > source.offset ? size - source.offset : 0;
  const std::uint64_t skip = header.byte_skip > 0 ? static_cast<std::uint64_t>(header.byte_skip) : 0;
  const std::string lines =
      header.line_skip ? " before the line skip of " + std::to_string(header.line_skip) + " lines" : std::string();
  if (header.encoding == NrrdEncoding::Raw && have < skip + piece)
    throw Error(path, "",
                "data too short: expected " + size_text(piece) + " but found " +
                    size_text(static_cast<std::size_t>(have > skip ? have - skip : 0)) +
                    (skip ? " after skipping " + size_text(static_cast<std::size_t>(skip)) : std::string()) + lines +
                    " (" + describe(header) + ")");
  if (header.encoding == NrrdEncoding::Gzip && max_inflated_bytes(have) < skip + piece)
    throw Error(path, "",
                "data too short: expected " + size_text(piece) +
                    (skip ? " after skipping " + std::to_string(skip) + " bytes" : std::string()) + ", but the " +
                    size_text(static_cast<std::size_t>(have)) + " of gzip data can hold at most " +
                    std::to_string(max_inflated_bytes(have)) + " once decompressed (deflate's limit is 1032:1) (" +
                    describe(header) + ")");
  const std::uint64_t least = header.encoding == NrrdEncoding::Ascii ? piece / scalar_size(header.type)
                              : header.encoding == NrrdEncoding::Hex ? std::uint64_t{2} * piece
                                                                     : 0;
  if (least > 0 && have < skip + least) too_few_values(source, header, piece);
}

std::vector<DataSource> data_sources(const NrrdHeader& header, const std::string& path, const std::string& header_bytes) {
  if (header.data_files.empty()) {
    if (!header.ended_by_blank_line)
      throw Error(path, "",
                  "the header names no data file (\"data file:\") and no blank line ends it, so the file holds "
                  "no data");
    const std::size_t lines = static_cast<std::size_t>(std::count(header_bytes.begin(), header_bytes.end(), '\n'));
    return {DataSource{fs::path(path), header.data_offset, lines + 1}};
  }
  const fs::path folder = fs::path(path).parent_path();
  std::vector<DataSource> sources;
  for (const std::string& name : header.data_files) {
    if (name == "-")
      throw Error(path, line_position(header.line_of("data file")),
                  "data file: - (standard input) is not supported; name the data file");
    const fs::path file(name);
    sources.push_back(DataSource{file.is_absolute() ? file : folder / file, 0, 1});
  }
  return sources;
}

}  // namespace

Volume read_nrrd(const std::string& path) {
  std::string header_bytes;
  {
    FilePtr file = open_file(path, "");
    header_bytes = read_header_bytes(file.get(), path);
  }
  const NrrdHeader header = parse_nrrd_header(header_bytes, path);

  const AxisMap map = map_axes(header, path);
  Dims dims{1, 1, 1};
  Vec3d spacing{1.0, 1.0, 1.0};
  for (std::size_t i = 0; i < 3; ++i) {
    if (map[i] >= 0) dims[i] = header.axes[static_cast<std::size_t>(map[i])].size;
    spacing[i] = axis_spacing(header, map[i], path);
  }
  try {
    check_volume_size(dims, header.type, path);
  } catch (const Error& e) {
    throw Error(e.file(), line_position(header.line_of("sizes")), e.message());
  }
  const ValueMapping mapping = nrrd_value_mapping(header, path);

  const std::vector<DataSource> sources = data_sources(header, path, header_bytes);
  const std::size_t piece = dims[0] * dims[1] * dims[2] * scalar_size(header.type) / sources.size();  // checked to divide
  for (const DataSource& source : sources) check_piece_length(source, header, piece, path);

  Volume volume(dims, header.type, spacing, volume_origin(header, map, spacing), path);
  read_nrrd_orientation(header, map, volume);
  std::span<std::byte> bytes = volume.mutable_bytes();
  for (std::size_t i = 0; i < sources.size(); ++i)
    read_piece(sources[i], header, bytes.subspan(i * piece, piece), path);

  const std::size_t element = scalar_size(header.type);
  if (element > 1 && header.encoding != NrrdEncoding::Ascii && header.endian && *header.endian != host_endian())
    swap_byte_order(bytes, element);
  volume.set_value_mapping(mapping.scale, mapping.offset);
  return volume;
}

}  // namespace tfwb
