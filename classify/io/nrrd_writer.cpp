#include "classify/io/nrrd_writer.h"

#include <charconv>
#include <filesystem>
#include <random>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/nrrd_header.h"
#include "classify/io/nrrd_orientation.h"
#include "classify/io/nrrd_value_mapping.h"
#include "classify/io/text_parse.h"

namespace tfwb {
namespace {

namespace fs = std::filesystem;
using Encoding = NrrdWriteOptions::Encoding;

// Shortest text that reads back as the same double.
std::string number_text(double value) {
  char text[64];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

std::string header_text(const Volume& volume, Encoding encoding, const std::string& data_file_name) {
  const Dims& d = volume.dims();
  const Vec3d& s = volume.spacing_mm();
  const Vec3d& o = volume.origin_mm();
  std::string h = "NRRD0004\n";
  h += "# Complete NRRD file format specification at:\n";
  h += "# http://teem.sourceforge.net/nrrd/format.html\n";
  h += "type: " + std::string(nrrd_type_name(volume.type())) + "\n";
  h += "dimension: 3\n";
  h += "space: " + std::string(nrrd_space_of(volume.metadata().space)) + "\n";
  h += "sizes: " + std::to_string(d[0]) + " " + std::to_string(d[1]) + " " + std::to_string(d[2]) + "\n";
  h += "space directions:";
  for (std::size_t i = 0; i < 3; ++i) {
    const Vec3d& axis = volume.metadata().axes[i];
    h += " (" + number_text(axis[0] * s[i]) + "," + number_text(axis[1] * s[i]) + "," + number_text(axis[2] * s[i]) + ")";
  }
  h += "\n";
  h += "kinds: domain domain domain\n";
  if (scalar_size(volume.type()) > 1 && encoding != Encoding::Ascii)
    h += std::string("endian: ") + (host_endian() == Endian::Little ? "little" : "big") + "\n";
  h += std::string("encoding: ") +
       (encoding == Encoding::Raw ? "raw" : encoding == Encoding::Gzip ? "gzip" : "ascii") + "\n";
  h += "space origin: (" + number_text(o[0]) + "," + number_text(o[1]) + "," + number_text(o[2]) + ")\n";
  if (volume.scale() != 1.0 || volume.offset() != 0.0) {
    h += std::string(kNrrdValueScaleKey) + ":=" + number_text(volume.scale()) + "\n";
    h += std::string(kNrrdValueOffsetKey) + ":=" + number_text(volume.offset()) + "\n";
  }
  if (!data_file_name.empty()) h += "data file: " + data_file_name + "\n";
  return h;
}

// The stored values as text, one x row per line (as teem writes ascii data).
std::string ascii_text(const Volume& volume) {
  std::string text;
  text.reserve(volume.voxel_count() * (is_floating(volume.type()) ? 14 : 6));
  const std::size_t row = volume.dims()[0];
  visit_scalar(volume.type(), [&](auto tag) {
    using T = decltype(tag);
    const std::span<const T> values = volume.voxels<T>();
    char buffer[64];
    for (std::size_t i = 0; i < values.size(); ++i) {
      std::to_chars_result r;
      if constexpr (sizeof(T) == 1)
        r = std::to_chars(buffer, buffer + sizeof buffer, static_cast<int>(values[i]));
      else
        r = std::to_chars(buffer, buffer + sizeof buffer, values[i]);
      text.append(buffer, r.ptr);
      text.push_back((i + 1) % row == 0 ? '\n' : ' ');
    }
  });
  return text;
}

std::vector<std::byte> data_bytes(const Volume& volume, Encoding encoding) {
  switch (encoding) {
    case Encoding::Raw: return {volume.bytes().begin(), volume.bytes().end()};
    case Encoding::Gzip: return gzip_bytes(volume.bytes());
    case Encoding::Ascii: break;
  }
  const std::string text = ascii_text(volume);
  const auto* begin = reinterpret_cast<const std::byte*>(text.data());
  return {begin, begin + text.size()};
}

std::string data_file_name(const fs::path& header_path, Encoding encoding) {
  std::string stem = header_path.filename().string();
  for (std::string_view extension : {".nhdr", ".nrrd"})
    if (iends_with(stem, extension)) {  // as the reader matches it: OUT.NHDR too
      stem.resize(stem.size() - extension.size());
      break;
    }
  return stem + (encoding == Encoding::Raw ? ".raw" : encoding == Encoding::Gzip ? ".raw.gz" : ".txt");
}

}  // namespace

void write_nrrd(const Volume& volume, const std::string& path, const NrrdWriteOptions& options) {
  const fs::path header_path(path);
  const bool detached = options.detached || iends_with(path, ".nhdr");
  // Everything is encoded in memory first, so an encoding failure touches no file.
  const std::vector<std::byte> data = data_bytes(volume, options.encoding);
  if (!detached) {
    std::vector<std::byte> file;
    const std::string header = header_text(volume, options.encoding, "") + "\n";
    file.reserve(header.size() + data.size());
    const auto* h = reinterpret_cast<const std::byte*>(header.data());
    file.insert(file.end(), h, h + header.size());
    file.insert(file.end(), data.begin(), data.end());
    write_file_atomic(header_path, file);
    return;
  }
  const std::string data_name = data_file_name(header_path, options.encoding);
  const fs::path data_path = header_path.parent_path() / data_name;
  if (data_path.filename() == header_path.filename())
    throw Error(path, "", "a detached NRRD header needs a name other than its data file's (use .nhdr)");
  // Header to a temporary name first, then the data, then the header into place: a failure
  // on either file leaves the existing header and data untouched.
  std::random_device rd;
  std::string temp_name(".");
  temp_name.append(header_path.filename().string()).append(".part").append(std::to_string(rd()));
  const fs::path temp_header = header_path.parent_path() / temp_name;
  write_file_atomic(temp_header, header_text(volume, options.encoding, data_name));
  try {
    write_file_atomic(data_path, data);
  } catch (...) {
    std::error_code ec;
    fs::remove(temp_header, ec);
    throw;
  }
  std::error_code ec;
  fs::rename(temp_header, header_path, ec);
  if (ec) {
    fs::remove(temp_header, ec);
    throw Error(path, "", "cannot put the header in place: " + ec.message());
  }
}

}  // namespace tfwb
