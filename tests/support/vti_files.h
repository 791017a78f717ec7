#pragma once
// Hand-made .vti files for the reader's tests: the XML around one piece, arrays in each
// encoding, and the bytes VTK puts in them (size headers, base64, zlib, LZ4 and LZMA blocks).
#include <lz4.h>
#include <lzma.h>
#include <zlib.h>

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace tfwb::test {

using Bytes = std::vector<std::byte>;

inline Bytes bytes_of(const std::string& text) {
  Bytes out(text.size());
  if (!text.empty()) std::memcpy(out.data(), text.data(), text.size());
  return out;
}

inline Bytes operator+(Bytes a, const Bytes& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// Little-endian words of `size` bytes (4: UInt32, 8: UInt64).
inline Bytes words(std::size_t size, const std::vector<std::uint64_t>& values) {
  Bytes out;
  for (std::uint64_t v : values)
    for (std::size_t i = 0; i < size; ++i) out.push_back(std::byte((v >> (8 * i)) & 0xff));
  return out;
}

template <class T>
Bytes values_bytes(const std::vector<T>& values) {
  Bytes out(values.size() * sizeof(T));
  std::memcpy(out.data(), values.data(), out.size());
  return out;
}

inline std::string base64(const Bytes& data) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < data.size(); i += 3) {
    std::uint32_t bits = std::uint32_t(data[i]) << 16;
    if (i + 1 < data.size()) bits |= std::uint32_t(data[i + 1]) << 8;
    if (i + 2 < data.size()) bits |= std::uint32_t(data[i + 2]);
    out += digits[(bits >> 18) & 63];
    out += digits[(bits >> 12) & 63];
    out += i + 1 < data.size() ? digits[(bits >> 6) & 63] : '=';
    out += i + 2 < data.size() ? digits[bits & 63] : '=';
  }
  return out;
}

inline Bytes zlib_block(const Bytes& data) {
  uLongf size = compressBound(static_cast<uLong>(data.size()));
  Bytes out(size);
  compress2(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(data.data()),
            static_cast<uLong>(data.size()), 6);
  out.resize(size);
  return out;
}

inline Bytes lz4_block(const Bytes& data) {
  Bytes out(static_cast<std::size_t>(LZ4_compressBound(static_cast<int>(data.size()))));
  const int n = LZ4_compress_default(reinterpret_cast<const char*>(data.data()), reinterpret_cast<char*>(out.data()),
                                     static_cast<int>(data.size()), static_cast<int>(out.size()));
  out.resize(static_cast<std::size_t>(n));
  return out;
}

inline Bytes xz_block(const Bytes& data) {
  Bytes out(lzma_stream_buffer_bound(data.size()));
  std::size_t n = 0;
  lzma_easy_buffer_encode(6, LZMA_CHECK_CRC32, nullptr, reinterpret_cast<const std::uint8_t*>(data.data()), data.size(),
                          reinterpret_cast<std::uint8_t*>(out.data()), &n, out.size());
  out.resize(n);
  return out;
}

// One compressed stream of `data` as VTK writes it: [1 block, size, size, compressed size] + block.
inline Bytes one_block(std::size_t header, const Bytes& data, const Bytes& block) {
  return words(header, {1, data.size(), data.size(), block.size()}) + block;
}

// <VTKFile type="ImageData" ATTRS> with one piece of extent WHOLE holding BODY (PointData etc.).
inline std::string vti_xml(const std::string& file_attrs, const std::string& body,
                           const std::string& whole = "0 1 0 1 0 0", const std::string& image_attrs = "") {
  return "<?xml version=\"1.0\"?>\n<VTKFile type=\"ImageData\" version=\"1.0\" " + file_attrs + ">\n" +
         "  <ImageData WholeExtent=\"" + whole + "\"" + image_attrs + ">\n    <Piece Extent=\"" + whole + "\">\n" +
         body + "    </Piece>\n  </ImageData>\n";
}

inline std::string point_data(const std::string& arrays, const std::string& scalars = "") {
  return "      <PointData" + (scalars.empty() ? std::string() : " Scalars=\"" + scalars + "\"") + ">\n" + arrays +
         "      </PointData>\n";
}

inline std::string data_array(const std::string& type, const std::string& name, const std::string& format,
                              const std::string& content, const std::string& extra = "") {
  return "        <DataArray type=\"" + type + "\" Name=\"" + name + "\" format=\"" + format + "\"" + extra + ">" +
         content + "</DataArray>\n";
}

// The XML (without </VTKFile>) and then <AppendedData encoding=ENCODING> _DATA.
inline Bytes with_appended(const std::string& xml, const Bytes& data, const std::string& encoding = "raw") {
  return bytes_of(xml + "  <AppendedData encoding=\"" + encoding + "\">\n   _") + data +
         bytes_of("\n  </AppendedData>\n</VTKFile>\n");
}

inline Bytes closed(const std::string& xml) { return bytes_of(xml + "</VTKFile>\n"); }

}  // namespace tfwb::test
