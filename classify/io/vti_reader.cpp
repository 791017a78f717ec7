// VTK XML image data reader: the VTKFile, ImageData, Piece, PointData and DataArray elements
// as VTK's file-format specification defines them; several pieces are put together into the
// whole extent. The data itself is decoded by classify/io/vti_data.h.
#include "classify/io/vti_reader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/text_parse.h"
#include "classify/io/vti_data.h"
#include "classify/io/vti_xml.h"

namespace tfwb {
namespace {

using Extent = std::array<std::int64_t, 6>;

std::string attribute_text(pugi::xml_node node, const char* name) {
  return "attribute " + std::string(name) + "=\"" + node.attribute(name).value() + "\"";
}

std::vector<double> numbers(const VtiXml& xml, pugi::xml_node node, const char* name, std::size_t count) {
  std::vector<double> values;
  for (std::string_view word : split_words(node.attribute(name).value())) {
    const auto v = parse_double(word);
    if (!v || !std::isfinite(*v))
      throw Error(xml.path(), xml.at(node),
                  attribute_text(node, name) + " holds " + quote_token(word) + ", not a finite number");
    values.push_back(*v);
  }
  if (values.size() != count)
    throw Error(xml.path(), xml.at(node),
                attribute_text(node, name) + " has " + std::to_string(values.size()) + " numbers, not " +
                    std::to_string(count));
  return values;
}

Extent extent(const VtiXml& xml, pugi::xml_node node, const char* name) {
  if (!node.attribute(name)) throw Error(xml.path(), xml.at(node), "has no " + std::string(name) + " attribute");
  Extent e{};
  const auto words = split_words(node.attribute(name).value());
  for (std::size_t i = 0; i < words.size() && i < 6; ++i) {
    const auto v = parse_int64(words[i]);
    if (!v || *v < -(std::int64_t(1) << 40) || *v > (std::int64_t(1) << 40))
      throw Error(xml.path(), xml.at(node),
                  attribute_text(node, name) + " holds " + quote_token(words[i]) + ", not an index");
    e[i] = *v;
  }
  if (words.size() != 6)
    throw Error(xml.path(), xml.at(node), attribute_text(node, name) + " needs 6 integers (x0 x1 y0 y1 z0 z1)");
  for (int a = 0; a < 3; ++a)
    if (e[2 * a + 1] < e[2 * a])
      throw Error(xml.path(), xml.at(node), attribute_text(node, name) + " is empty along axis " + "xyz"[a]);
  return e;
}

Dims extent_dims(const Extent& e) {
  return {static_cast<std::size_t>(e[1] - e[0] + 1), static_cast<std::size_t>(e[3] - e[2] + 1),
          static_cast<std::size_t>(e[5] - e[4] + 1)};
}

VtiLayout layout_of(const VtiXml& xml, pugi::xml_node file) {
  VtiLayout layout;
  const std::string order = file.attribute("byte_order").value();
  if (order == "BigEndian")
    layout.big_endian = true;
  else if (!order.empty() && order != "LittleEndian")
    throw Error(xml.path(), xml.at(file),
                attribute_text(file, "byte_order") + " is neither LittleEndian nor BigEndian");
  const std::string header = file.attribute("header_type").value();
  if (header == "UInt64")
    layout.header_size = 8;
  else if (!header.empty() && header != "UInt32")
    throw Error(xml.path(), xml.at(file), attribute_text(file, "header_type") + " is neither UInt32 nor UInt64");
  const std::string compressor = file.attribute("compressor").value();
  if (compressor == "vtkZLibDataCompressor")
    layout.compressor = VtiCompressor::ZLib;
  else if (compressor == "vtkLZ4DataCompressor")
    layout.compressor = VtiCompressor::LZ4;
  else if (compressor == "vtkLZMADataCompressor")
    layout.compressor = VtiCompressor::LZMA;
  else if (!compressor.empty())
    throw Error(xml.path(), xml.at(file),
                "unknown " + attribute_text(file, "compressor") +
                    "; tfwb reads vtkZLibDataCompressor, vtkLZ4DataCompressor and vtkLZMADataCompressor");
  return layout;
}

ScalarType array_type(const VtiXml& xml, pugi::xml_node array) {
  static const std::pair<const char*, ScalarType> types[] = {
      {"UInt8", ScalarType::U8},    {"Int8", ScalarType::I8},    {"UInt16", ScalarType::U16},
      {"Int16", ScalarType::I16},   {"UInt32", ScalarType::U32}, {"Int32", ScalarType::I32},
      {"Float32", ScalarType::F32}, {"Float64", ScalarType::F64}};
  const std::string type = array.attribute("type").value();
  for (const auto& [name, scalar] : types)
    if (type == name) return scalar;
  const bool wide = type == "Int64" || type == "UInt64";
  throw Error(xml.path(), xml.at(array),
              (wide ? attribute_text(array, "type") + " is not supported: tfwb keeps no 64-bit integer voxels"
                    : "unknown " + attribute_text(array, "type")) +
                  "; tfwb reads UInt8, Int8, UInt16, Int16, UInt32, Int32, Float32 and Float64");
}

// The point-data array to read: by name, else PointData's Scalars, else the first.
pugi::xml_node choose_array(const VtiXml& xml, pugi::xml_node piece, const std::string& wanted) {
  const pugi::xml_node point_data = piece.child("PointData");
  std::vector<std::string_view> names;
  for (pugi::xml_node a : point_data.children("DataArray")) names.push_back(a.attribute("Name").value());
  if (names.empty()) {
    const bool cells = piece.child("CellData").child("DataArray");
    throw Error(xml.path(), xml.at(point_data ? point_data : piece),
                cells ? "has only cell data; tfwb reads point data (values at the grid points)"
                      : "has no point-data array (no <DataArray> in <PointData>)");
  }
  std::string name = wanted.empty() ? point_data.attribute("Scalars").value() : wanted;
  if (name.empty()) return point_data.child("DataArray");
  for (pugi::xml_node a : point_data.children("DataArray"))
    if (name == a.attribute("Name").value()) return a;
  throw Error(xml.path(), xml.at(point_data),
              (wanted.empty() ? "the Scalars array " : "no point-data array named ") + quote_token(name) +
                  (wanted.empty() ? " is not among the arrays" : "") + "; the file has " +
                  join_list(names, ", ", " and "));
}

VtiArrayData array_data(const VtiXml& xml, pugi::xml_node array) {
  VtiArrayData data;
  const std::string format = array.attribute("format").value();
  if (format == "ascii" || format == "binary") {
    data.format = format == "ascii" ? VtiArrayData::Format::Ascii : VtiArrayData::Format::Binary;
    data.text = array.text().get();
    return data;
  }
  if (format != "appended")
    throw Error(xml.path(), xml.at(array),
                "unknown " + attribute_text(array, "format") + "; VTK writes ascii, binary or appended");
  const pugi::xml_node appended = xml.appended();
  if (!appended) throw Error(xml.path(), xml.at(array), "format=\"appended\" but the file has no <AppendedData>");
  const std::string encoding = appended.attribute("encoding").value();
  if (encoding != "raw" && encoding != "base64")
    throw Error(xml.path(), xml.at(appended),
                "unknown " + attribute_text(appended, "encoding") + "; VTK writes raw or base64");
  data.format = encoding == "raw" ? VtiArrayData::Format::AppendedRaw : VtiArrayData::Format::AppendedBase64;
  data.text = xml.appended_data();
  const auto offset = parse_int64(array.attribute("offset").value());
  if (!offset || *offset < 0)
    throw Error(xml.path(), xml.at(array),
                attribute_text(array, "offset") + " is not a byte offset into the appended data");
  data.offset = static_cast<std::size_t>(*offset);
  return data;
}

// One piece: its extent and where the chosen array's values are.
struct VtiPiece {
  Extent extent{};
  pugi::xml_node array;
  VtiArrayData data;
};

// The piece's extent (inside the whole) and array (of the type of the first piece's, one
// component, with data that can hold the extent's values): all checked before the volume
// is allocated, so that a small file declaring a huge extent is refused without it.
VtiPiece check_piece(const VtiXml& xml, const VtiLayout& layout, const Extent& whole, pugi::xml_node piece,
                     const std::string& name, ScalarType type) {
  VtiPiece p{extent(xml, piece, "Extent"), choose_array(xml, piece, name), {}};
  for (int a = 0; a < 3; ++a)
    if (p.extent[2 * a] < whole[2 * a] || p.extent[2 * a + 1] > whole[2 * a + 1])
      throw Error(xml.path(), xml.at(piece),
                  attribute_text(piece, "Extent") + " reaches outside the WholeExtent along " + "xyz"[a]);
  if (array_type(xml, p.array) != type)
    throw Error(xml.path(), xml.at(p.array),
                "array " + quote_token(name) + " has another type than in the first piece");
  const auto components = parse_int64(p.array.attribute("NumberOfComponents").as_string("1"));
  if (!components || *components != 1)
    throw Error(xml.path(), xml.at(p.array),
                attribute_text(p.array, "NumberOfComponents") + ": tfwb reads scalar arrays (one component) only");
  p.data = array_data(xml, p.array);
  const Dims dims = extent_dims(p.extent);
  check_vti_array_size(layout, p.data, type, dims[0] * dims[1] * dims[2] * scalar_size(type), xml.path(),
                       xml.at(p.array));
  return p;
}

// Origin of index (0,0,0) moved to the extent's first point; negative spacing flips its axis.
void set_geometry(const VtiXml& xml, pugi::xml_node image, const Extent& whole, Volume& volume) {
  Vec3d origin{0, 0, 0}, spacing{1, 1, 1};
  std::array<Vec3d, 3> axes = volume.metadata().axes;
  if (image.attribute("Origin")) {
    const auto o = numbers(xml, image, "Origin", 3);
    origin = {o[0], o[1], o[2]};
  }
  if (image.attribute("Spacing")) {
    const auto s = numbers(xml, image, "Spacing", 3);
    spacing = {s[0], s[1], s[2]};
  }
  bool set_axes = image.attribute("Direction");
  if (set_axes) {
    const auto d = numbers(xml, image, "Direction", 9);  // row-major: index axis i is column i
    for (int i = 0; i < 3; ++i) axes[i] = {d[i], d[3 + i], d[6 + i]};
  }
  for (int i = 0; i < 3; ++i) {
    if (spacing[i] == 0.0)
      throw Error(xml.path(), xml.at(image), attribute_text(image, "Spacing") + " is 0 along " + "xyz"[i]);
    for (int k = 0; k < 3; ++k) origin[k] += axes[i][k] * spacing[i] * static_cast<double>(whole[2 * i]);
    if (spacing[i] < 0.0) {
      set_axes = true;
      spacing[i] = -spacing[i];
      for (double& c : axes[i]) c = -c;
    }
  }
  volume.set_spacing_mm(spacing);
  volume.set_origin_mm(origin);
  if (set_axes) volume.mutable_metadata().axes = axes;
}

void copy_piece(std::span<const std::byte> piece, const Dims& piece_dims, const Extent& e, const Extent& whole,
                Volume& volume, std::vector<bool>& covered) {
  const std::size_t size = scalar_size(volume.type());
  const auto out = volume.mutable_bytes();
  const std::size_t row = piece_dims[0] * size;
  for (std::size_t z = 0; z < piece_dims[2]; ++z)
    for (std::size_t y = 0; y < piece_dims[1]; ++y) {
      const std::size_t to =
          volume.index(static_cast<std::size_t>(e[0] - whole[0]), static_cast<std::size_t>(e[2] - whole[2]) + y,
                       static_cast<std::size_t>(e[4] - whole[4]) + z);
      std::memcpy(out.data() + to * size, piece.data() + (y + piece_dims[1] * z) * row, row);
      for (std::size_t x = 0; x < piece_dims[0]; ++x) covered[to + x] = true;
    }
}

}  // namespace

Volume read_vti(const std::string& path, const ReadOptions& options) {
  std::vector<std::byte> bytes = read_file_bytes(path);
  const VtiXml xml(bytes, path);
  const pugi::xml_node file = xml.root();
  if (std::string(file.name()) != "VTKFile")
    throw Error(path, xml.at(file),
                "is not a VTK XML file: its root element is <" + std::string(file.name()) + ">, not <VTKFile>");
  if (std::string(file.attribute("type").value()) != "ImageData")
    throw Error(path, xml.at(file),
                attribute_text(file, "type") + ": tfwb reads VTK XML image data (type=\"ImageData\") only");
  const VtiLayout layout = layout_of(xml, file);
  const pugi::xml_node image = file.child("ImageData");
  if (!image) throw Error(path, xml.at(file), "has no <ImageData> element");
  const Extent whole = extent(xml, image, "WholeExtent");
  const pugi::xml_node first = image.child("Piece");
  if (!first) throw Error(path, xml.at(image), "has no <Piece>");

  const pugi::xml_node chosen = choose_array(xml, first, options.array);
  const std::string name = chosen.attribute("Name").value();
  const ScalarType type = array_type(xml, chosen);
  const Dims dims = extent_dims(whole);
  check_volume_size(dims, type, path);
  std::vector<VtiPiece> pieces;
  std::size_t piece_points = 0;
  for (pugi::xml_node p = first; p; p = p.next_sibling("Piece")) {
    pieces.push_back(check_piece(xml, layout, whole, p, name, type));
    const Dims d = extent_dims(pieces.back().extent);
    piece_points += d[0] * d[1] * d[2];
  }
  const std::size_t points = dims[0] * dims[1] * dims[2];
  if (piece_points < points)
    throw Error(path, xml.at(image),
                "its " + std::to_string(pieces.size()) + " pieces hold " + std::to_string(piece_points) +
                    " points, fewer than the WholeExtent's " + std::to_string(points));

  Volume volume(dims, type, {1, 1, 1}, {0, 0, 0}, path);
  set_geometry(xml, image, whole, volume);
  if (pieces.size() == 1 && pieces[0].extent == whole) {
    decode_vti_array(layout, pieces[0].data, type, volume.mutable_bytes(), path, xml.at(pieces[0].array));
    return volume;
  }
  std::vector<bool> covered(volume.voxel_count());
  for (const VtiPiece& p : pieces) {
    const Dims piece_dims = extent_dims(p.extent);
    std::vector<std::byte> values(piece_dims[0] * piece_dims[1] * piece_dims[2] * scalar_size(type));
    decode_vti_array(layout, p.data, type, values, path, xml.at(p.array));
    copy_piece(values, piece_dims, p.extent, whole, volume, covered);
  }
  const auto missing = static_cast<std::size_t>(std::count(covered.begin(), covered.end(), false));
  if (missing)
    throw Error(path, xml.at(image),
                "its " + std::to_string(pieces.size()) + " pieces give no value to " + std::to_string(missing) +
                    " of the WholeExtent's " + std::to_string(volume.voxel_count()) + " points");
  return volume;
}

}  // namespace tfwb
