// Legacy VTK reader: finds the array to read with vtk_legacy_header.h, checks that tfwb can hold
// it and that the file holds all of its values, then decodes BINARY (big-endian) or ASCII data.
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/text_parse.h"
#include "classify/io/vtk_legacy_header.h"
#include "classify/io/vtk_legacy_reader.h"

namespace tfwb {
namespace {

using vtk_legacy::Header;
using vtk_legacy::PointArray;
using vtk_legacy::TextCursor;

std::string named(const PointArray& a) { return a.kind + " " + quote_token(a.name); }

// Throws unless `a` is one value per point of a type tfwb holds.
void check_readable(const PointArray& a, const Header& h, const std::string& path) {
  const std::string at = line_position(a.line);
  if (a.kind != "SCALARS" && a.kind != "FIELD" && a.kind != "COLOR_SCALARS")
    throw Error(path, at,
                "array " + quote_token(a.name) + " is " + a.kind + " (" + std::to_string(a.components) +
                    " components per point); tfwb reads one value per point from a SCALARS, COLOR_SCALARS or FIELD "
                    "array");
  if (a.components != 1)
    throw Error(path, at,
                named(a) + " has " + std::to_string(a.components) +
                    " components; tfwb reads one value per point (choose a one-component array with --array)");
  if (a.tuples != h.point_count)
    throw Error(path, at,
                named(a) + " has " + std::to_string(a.tuples) + " values, but POINT_DATA has " +
                    std::to_string(h.point_count) + " points");
  if (!a.type.type) throw Error(path, at, named(a) + " holds " + a.type.refusal);
}

void decode_binary(TextCursor& text, const PointArray& a, Volume& volume) {
  const std::size_t size = scalar_size(volume.type());
  const auto out = volume.mutable_bytes();
  std::memcpy(out.data(), text.bytes().data() + a.data.offset, out.size());
  if (host_endian() == Endian::Little) swap_byte_order(out, size);
}

// Whitespace-separated numbers, each a valid value of the array's type.
void decode_ascii(TextCursor& text, const PointArray& a, Volume& volume) {
  text.seek(a.data);
  const bool colour = a.kind == "COLOR_SCALARS";
  visit_scalar(volume.type(), [&](auto tag) {
    using T = decltype(tag);
    const auto out = volume.mutable_voxels<T>();
    for (std::size_t i = 0; i < out.size(); ++i) {
      const auto word = text.next();
      if (!word)
        throw Error(text.file(), line_position(text.at().line),
                    "the file is truncated: " + named(a) + " ends after " + std::to_string(i) + " of its " +
                        std::to_string(out.size()) + " values");
      const auto v = parse_double(word->text);
      if (colour) {  // as VTK reads them: a float in [0, 1], times 255, rounded
        const float f = v ? static_cast<float>(*v) : -1.0f;
        if (!(f >= 0.0f && f <= 1.0f))
          throw Error(text.file(), line_position(word->at.line),
                      "value " + std::to_string(i) + " of " + named(a) + ", " + quote_token(word->text) +
                          ", is not a colour value between 0 and 1");
        out[i] = static_cast<T>(static_cast<unsigned char>(255.0 * f + 0.5));
        continue;
      }
      bool ok = v.has_value();
      if (ok && std::is_integral_v<T>)
        ok = std::isfinite(*v) && *v == std::floor(*v) && *v >= static_cast<double>(std::numeric_limits<T>::lowest()) &&
             *v <= static_cast<double>(std::numeric_limits<T>::max());
      if (ok && std::is_same_v<T, float> && std::isfinite(*v)) ok = std::fabs(*v) <= std::numeric_limits<float>::max();
      if (!ok)
        throw Error(text.file(), line_position(word->at.line),
                    "value " + std::to_string(i) + " of " + named(a) + ", " + quote_token(word->text) + ", is not a " +
                        a.type.name + " (" + std::string(scalar_name(volume.type())) + ")" +
                        (v && std::is_integral_v<T> ? ": out of its range or not whole" : ""));
      out[i] = static_cast<T>(*v);
    }
  });
}

// The array the options ask for, among those the file holds.
PointArray choose_array(TextCursor& text, const Header& h, const ReadOptions& options) {
  const std::string& path = text.file();
  std::vector<PointArray> seen;
  std::optional<PointArray> chosen;
  const bool cell_data = vtk_legacy::scan_point_arrays(text, h, [&](const PointArray& a) {
    seen.push_back(a);
    // VTK's active scalars: the first SCALARS or COLOR_SCALARS section.
    const bool wanted =
        options.array.empty() ? a.kind == "SCALARS" || a.kind == "COLOR_SCALARS" : a.name == options.array;
    if (wanted) chosen = a;
    return wanted;
  });
  if (chosen) return *chosen;
  const std::string cells = cell_data ? " (its CELL_DATA, values per cell, is not read)" : "";
  if (!options.array.empty())
    throw Error(path, "", "no point-data array named " + quote_token(options.array) + " (--array); the file holds " +
                              vtk_legacy::list_arrays(seen) + cells);
  for (const PointArray& a : seen)
    if (a.kind == "FIELD" && a.components == 1 && a.tuples == h.point_count) return a;
  for (const PointArray& a : seen)
    if (a.kind == "FIELD") return a;
  if (seen.empty() && cell_data)
    throw Error(path, "",
                "POINT_DATA holds no arrays and the data is CELL_DATA (one value per cell); tfwb reads values at the "
                "grid points");
  throw Error(path, line_position(h.point_data.line - 1),
              "POINT_DATA holds no SCALARS, COLOR_SCALARS or FIELD array to read; it holds " + vtk_legacy::list_arrays(seen) + cells);
}

}  // namespace

Volume read_vtk_legacy(const std::string& path, const ReadOptions& options) {
  const std::vector<std::byte> file = read_file_bytes(path);
  TextCursor text(std::string_view(reinterpret_cast<const char*>(file.data()), file.size()), path);
  const Header h = vtk_legacy::parse_header(text);
  const PointArray a = choose_array(text, h, options);
  check_readable(a, h, path);

  // COLOR_SCALARS are bytes, written in ASCII files as fractions of 255.
  const ScalarType type = a.kind == "COLOR_SCALARS" ? ScalarType::U8 : *a.type.type;
  if (h.point_count > std::numeric_limits<std::size_t>::max() / scalar_size(type)) check_volume_size(h.dims, type, path);
  // The file must hold every value before the volume is allocated: a short file declaring
  // a huge grid fails here.
  const std::size_t left = file.size() - a.data.offset;
  const std::size_t need = h.binary ? h.point_count * scalar_size(type) : h.point_count;
  if (left < need)
    throw Error(path, "byte " + std::to_string(a.data.offset),
                "the file is truncated: " + named(a) + " needs " +
                    (h.binary ? std::to_string(need) + " bytes" : "at least " + std::to_string(need) + " characters") +
                    " of data here (" + std::to_string(h.point_count) + " values), the file has " +
                    std::to_string(left) + " left");
  check_volume_size(h.dims, type, path);

  Volume volume(h.dims, type, h.spacing, h.origin, path);
  if (h.binary) decode_binary(text, a, volume);
  else decode_ascii(text, a, volume);
  if (options.array.empty() && a.kind == "FIELD")
    volume.mutable_metadata().notes.push_back("POINT_DATA has no SCALARS or COLOR_SCALARS: read FIELD array " + quote_token(a.name) +
                                              " (" + line_position(a.line) + "); --array chooses another");
  return volume;
}

}  // namespace tfwb
