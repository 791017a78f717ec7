// VTK XML image data writer: the XML header, then the values in <AppendedData encoding="raw">,
// uncompressed or in 32 KiB zlib blocks, as vtkXMLImageDataWriter writes them.
#include "classify/io/vti_writer.h"

#include <zlib.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "classify/error.h"
#include "classify/io/byte_io.h"

namespace tfwb {
namespace {

constexpr std::size_t kBlockSize = 32768;  // VTK's default block size

std::string number_text(double value) {
  char text[64];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

std::string_view vtk_type_name(ScalarType type) {
  switch (type) {
    case ScalarType::U8: return "UInt8";
    case ScalarType::I8: return "Int8";
    case ScalarType::U16: return "UInt16";
    case ScalarType::I16: return "Int16";
    case ScalarType::U32: return "UInt32";
    case ScalarType::I32: return "Int32";
    case ScalarType::F32: return "Float32";
    case ScalarType::F64: break;
  }
  return "Float64";
}

// The values to write, little-endian, and their type: the stored voxels, or the data values
// when the volume has a value mapping.
std::vector<std::byte> value_bytes(const Volume& volume, ScalarType& type) {
  type = volume.type();
  std::vector<std::byte> out;
  if (volume.scale() == 1.0 && volume.offset() == 0.0) {
    out.assign(volume.bytes().begin(), volume.bytes().end());
  } else {
    bool exact_in_float = true;
    for (std::size_t i = 0; i < volume.voxel_count() && exact_in_float; ++i) {
      const double v = volume.value(i);
      exact_in_float = std::isnan(v) || static_cast<double>(static_cast<float>(v)) == v;
    }
    type = exact_in_float ? ScalarType::F32 : ScalarType::F64;
    out.resize(volume.voxel_count() * scalar_size(type));
    for (std::size_t i = 0; i < volume.voxel_count(); ++i) {
      const double v = volume.value(i);
      const float f = static_cast<float>(v);
      if (exact_in_float)
        std::memcpy(out.data() + i * 4, &f, 4);
      else
        std::memcpy(out.data() + i * 8, &v, 8);
    }
  }
  if (host_endian() == Endian::Big) swap_byte_order(out, scalar_size(type));
  return out;
}

void append_word(std::vector<std::byte>& out, std::uint64_t word) {
  std::byte bytes[8];
  std::memcpy(bytes, &word, 8);
  if (host_endian() == Endian::Big) swap_byte_order(bytes, 8);
  out.insert(out.end(), bytes, bytes + 8);
}

// [nblocks, blocksize, lastblocksize, compressed sizes...] then the zlib blocks.
std::vector<std::byte> compressed_data(std::span<const std::byte> data, const std::string& path) {
  const std::size_t blocks = (data.size() + kBlockSize - 1) / kBlockSize;
  std::vector<std::vector<std::byte>> compressed(blocks);
  for (std::size_t i = 0; i < blocks; ++i) {
    const auto block = data.subspan(i * kBlockSize, std::min(kBlockSize, data.size() - i * kBlockSize));
    uLongf size = compressBound(static_cast<uLong>(block.size()));
    compressed[i].resize(size);
    if (compress2(reinterpret_cast<Bytef*>(compressed[i].data()), &size, reinterpret_cast<const Bytef*>(block.data()),
                  static_cast<uLong>(block.size()), 6) != Z_OK)
      throw Error(path, "", "zlib compression failed");
    compressed[i].resize(size);
  }
  std::vector<std::byte> out;
  append_word(out, blocks);
  append_word(out, kBlockSize);
  append_word(out, data.size() % kBlockSize);
  for (const auto& c : compressed) append_word(out, c.size());
  for (const auto& c : compressed) out.insert(out.end(), c.begin(), c.end());
  return out;
}

// Three numbers separated by spaces.
std::string triple(const Vec3d& v) {
  std::string text = number_text(v[0]);
  text.append(" ").append(number_text(v[1])).append(" ").append(number_text(v[2]));
  return text;
}

std::string header_text(const Volume& volume, ScalarType type, bool compress) {
  const Dims& d = volume.dims();
  const auto& axes = volume.metadata().axes;
  std::string extent = "0 ";
  extent.append(std::to_string(d[0] - 1)).append(" 0 ").append(std::to_string(d[1] - 1)).append(" 0 ");
  extent.append(std::to_string(d[2] - 1));
  std::string direction;  // row-major, index axis i in column i
  for (int row = 0; row < 3; ++row)
    for (int i = 0; i < 3; ++i) direction.append(direction.empty() ? "" : " ").append(number_text(axes[i][row]));
  // Appended, not concatenated: GCC 12 warns falsely on "literal" + string.
  std::string h = "<?xml version=\"1.0\"?>\n";
  h.append("<VTKFile type=\"ImageData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\"");
  h.append(compress ? " compressor=\"vtkZLibDataCompressor\">\n" : ">\n");
  h.append("  <ImageData WholeExtent=\"").append(extent).append("\" Origin=\"").append(triple(volume.origin_mm()));
  h.append("\" Spacing=\"").append(triple(volume.spacing_mm()));
  h.append("\" Direction=\"").append(direction).append("\">\n");
  h.append("    <Piece Extent=\"").append(extent).append("\">\n");
  h.append("      <PointData Scalars=\"scalars\">\n");
  h.append("        <DataArray type=\"").append(vtk_type_name(type));
  h.append("\" Name=\"scalars\" format=\"appended\" offset=\"0\"/>\n");
  h.append("      </PointData>\n      <CellData>\n      </CellData>\n    </Piece>\n  </ImageData>\n");
  h.append("  <AppendedData encoding=\"raw\">\n   _");
  return h;
}

}  // namespace

void write_vti(const Volume& volume, const std::string& path, const WriteOptions& options) {
  ScalarType type;
  const std::vector<std::byte> values = value_bytes(volume, type);
  std::vector<std::byte> data;
  if (options.compress) {
    data = compressed_data(values, path);
  } else {
    append_word(data, values.size());
    data.insert(data.end(), values.begin(), values.end());
  }
  const std::string header = header_text(volume, type, options.compress);
  const std::string footer = "\n  </AppendedData>\n</VTKFile>\n";
  std::vector<std::byte> file(header.size() + data.size() + footer.size());
  std::memcpy(file.data(), header.data(), header.size());
  std::memcpy(file.data() + header.size(), data.data(), data.size());
  std::memcpy(file.data() + header.size() + data.size(), footer.data(), footer.size());
  write_file_atomic(path, file);
}

}  // namespace tfwb
