#include "classify/io/byte_io.h"

#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>

#include "classify/error.h"

namespace tfwb {

void require_regular_file(const std::filesystem::path& path, const std::string& context) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw Error(path.string(), "", "file does not exist" + context);
  if (std::filesystem::is_directory(status)) throw Error(path.string(), "", "is a folder, not a file" + context);
  if (!std::filesystem::is_regular_file(status))
    throw Error(path.string(), "",
                "is not a regular file (a FIFO, socket or device" + context + "); tfwb reads volumes and presets from files");
}

std::vector<std::byte> read_file_bytes(const std::filesystem::path& path) {
  require_regular_file(path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path.string(), "", std::string("cannot open file: ") + std::strerror(errno));
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw Error(path.string(), "", "cannot determine the file size");
  in.seekg(0, std::ios::beg);
  std::vector<std::byte> bytes(static_cast<std::size_t>(size));
  if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), size))
    throw Error(path.string(), "", "read failed before the end of the file");
  return bytes;
}

std::vector<std::byte> inflate_bytes(std::span<const std::byte> compressed, const std::string& source,
                                     std::size_t expected_size) {
  std::vector<std::byte> out(expected_size ? expected_size : std::max<std::size_t>(compressed.size() * 4, 1024));
  z_stream zs{};
  // 15 + 32: zlib or gzip header, detected automatically.
  if (inflateInit2(&zs, 15 + 32) != Z_OK) throw Error(source, "", "cannot initialise zlib");
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<std::byte*>(compressed.data()));
  std::size_t in_left = compressed.size();
  std::size_t produced = 0;
  int rc = Z_OK;
  while (true) {
    if (produced == out.size()) {
      if (expected_size) break;  // have all the caller needs
      out.resize(out.size() * 2);
    }
    const uInt in_chunk = static_cast<uInt>(std::min<std::size_t>(in_left, 1u << 30));
    const uInt out_chunk = static_cast<uInt>(std::min<std::size_t>(out.size() - produced, 1u << 30));
    zs.avail_in = in_chunk;
    zs.next_out = reinterpret_cast<Bytef*>(out.data() + produced);
    zs.avail_out = out_chunk;
    rc = inflate(&zs, Z_NO_FLUSH);
    in_left -= in_chunk - zs.avail_in;
    produced += out_chunk - zs.avail_out;
    if (rc == Z_STREAM_END) {
      // Another gzip member may follow (gzip allows concatenation).
      if (in_left == 0) break;
      if (inflateReset(&zs) != Z_OK) break;
      continue;
    }
    if (rc == Z_BUF_ERROR && in_left == 0) break;  // input ended without a stream end
    if (rc != Z_OK && rc != Z_BUF_ERROR) {
      const std::string why = zs.msg ? zs.msg : "corrupt data";
      inflateEnd(&zs);
      throw Error(source, "", "compressed data is corrupt (" + why + ")");
    }
  }
  inflateEnd(&zs);
  if (expected_size && produced < expected_size)
    throw Error(source, "",
                "compressed data holds " + std::to_string(produced) + " bytes but " +
                    std::to_string(expected_size) + " are needed");
  if (!expected_size && rc != Z_STREAM_END)
    throw Error(source, "", "compressed data ends before its end marker");
  out.resize(produced);
  return out;
}

std::vector<std::byte> gzip_bytes(std::span<const std::byte> data) {
  z_stream zs{};
  if (deflateInit2(&zs, 6, Z_DEFLATED, 15 + 16, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw Error("", "", "cannot initialise zlib");
  std::vector<std::byte> out(deflateBound(&zs, static_cast<uLong>(data.size())) + 64);
  zs.next_in = reinterpret_cast<Bytef*>(const_cast<std::byte*>(data.data()));
  zs.avail_in = static_cast<uInt>(data.size());
  zs.next_out = reinterpret_cast<Bytef*>(out.data());
  zs.avail_out = static_cast<uInt>(out.size());
  const int rc = deflate(&zs, Z_FINISH);
  const std::size_t produced = out.size() - zs.avail_out;
  deflateEnd(&zs);
  if (rc != Z_STREAM_END) throw Error("", "", "gzip compression failed");
  out.resize(produced);
  return out;
}

void swap_byte_order(std::span<std::byte> data, std::size_t element_size) {
  if (element_size <= 1) return;
  for (std::size_t i = 0; i + element_size <= data.size(); i += element_size)
    std::reverse(data.begin() + static_cast<std::ptrdiff_t>(i),
                 data.begin() + static_cast<std::ptrdiff_t>(i + element_size));
}

void write_file_atomic(const std::filesystem::path& path, std::span<const std::byte> data) {
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : ".";
  std::random_device rd;
  std::string temp_name(".");  // appended, not concatenated: GCC 12 warns falsely on "." + string
  temp_name.append(path.filename().string()).append(".tmp").append(std::to_string(rd()));
  const std::filesystem::path temp = folder / temp_name;
  {
    std::FILE* f = std::fopen(temp.c_str(), "wb");
    if (!f) throw Error(path.string(), "", std::string("cannot write: ") + std::strerror(errno));
    const bool ok = std::fwrite(data.data(), 1, data.size(), f) == data.size();
    const bool closed = std::fclose(f) == 0;
    if (!ok || !closed) {
      const std::string why = std::strerror(errno);
      std::remove(temp.c_str());
      throw Error(path.string(), "", "write failed: " + why);
    }
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::remove(temp.c_str());
    throw Error(path.string(), "", "cannot replace the file: " + ec.message());
  }
}

void write_file_atomic(const std::filesystem::path& path, const std::string& text) {
  write_file_atomic(path, std::span(reinterpret_cast<const std::byte*>(text.data()), text.size()));
}

void check_output_paths(const std::vector<OutputPath>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const OutputPath& out = outputs[i];
    const std::string name = out.path.string();
    if (name.empty()) throw Error("", out.option, out.option + " names no file (an empty path)");
    std::error_code ec;
    if (std::filesystem::is_directory(out.path, ec))
      throw Error(name, out.option, "is a folder; " + out.option + " needs a file name");
    const std::filesystem::path folder = out.path.has_parent_path() ? out.path.parent_path() : ".";
    if (!std::filesystem::is_directory(folder, ec))
      throw Error(name, out.option, "cannot write: the folder " + folder.string() + " does not exist; nothing was written");
    if (::access(folder.c_str(), W_OK) != 0)
      throw Error(name, out.option, "cannot write into " + folder.string() + ": " + std::strerror(errno) +
                                        "; nothing was written");
    for (std::size_t j = 0; j < i; ++j)
      if (std::filesystem::weakly_canonical(outputs[j].path, ec) == std::filesystem::weakly_canonical(out.path, ec))
        throw Error(name, out.option, out.option + " and " + outputs[j].option + " name the same file");
  }
}

}  // namespace tfwb
