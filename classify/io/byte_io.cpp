#include "classify/io/byte_io.h"

#include <unistd.h>
#include <zlib.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <limits>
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

namespace {

struct ZlibStream {
  z_stream zs{};
  bool open = false;
  ~ZlibStream() {
    if (open) inflateEnd(&zs);
  }
};

// Inflates `compressed` in chunks, handing each to `sink` until it returns false (it has all it
// needs) or the data end. `needed` (for the message) is how many bytes the caller wants; data
// that stop without their end marker before the sink is satisfied are an error.
void inflate_stream(std::span<const std::byte> compressed, const std::string& source, std::uint64_t needed,
                    const std::function<bool(std::span<const std::byte>)>& sink) {
  ZlibStream stream;
  z_stream& zs = stream.zs;
  // 15 + 32: zlib or gzip header, detected automatically.
  if (inflateInit2(&zs, 15 + 32) != Z_OK) throw Error(source, "", "cannot initialise zlib");
  stream.open = true;
  std::vector<std::byte> chunk(std::size_t{1} << 18);
  const std::byte* next = compressed.data();
  std::size_t in_left = compressed.size();
  std::uint64_t seen = 0;
  while (true) {
    const uInt in_chunk = static_cast<uInt>(std::min<std::size_t>(in_left, 1u << 30));
    zs.next_in = reinterpret_cast<Bytef*>(const_cast<std::byte*>(next));
    zs.avail_in = in_chunk;
    zs.next_out = reinterpret_cast<Bytef*>(chunk.data());
    zs.avail_out = static_cast<uInt>(chunk.size());
    const int rc = inflate(&zs, Z_NO_FLUSH);
    const std::size_t consumed = in_chunk - zs.avail_in;
    next += consumed;
    in_left -= consumed;
    const std::size_t produced = chunk.size() - zs.avail_out;
    seen += produced;
    if (produced > 0 && !sink(std::span<const std::byte>(chunk.data(), produced))) return;
    if (rc == Z_STREAM_END) {
      // Another gzip member may follow (gzip allows concatenation).
      if (in_left == 0 || inflateReset(&zs) != Z_OK) return;
      continue;
    }
    if (rc == Z_BUF_ERROR && in_left == 0)  // the input ended without a stream end
      throw Error(source, "",
                  "compressed data ends before its end marker: they hold " + std::to_string(seen) + " bytes" +
                      (needed ? " but " + std::to_string(needed) + " are needed" : std::string()));
    if (rc != Z_OK && rc != Z_BUF_ERROR)
      throw Error(source, "", std::string("compressed data is corrupt (") + (zs.msg ? zs.msg : "corrupt data") + ")");
  }
}

}  // namespace

std::uint64_t inflate_into(std::span<const std::byte> compressed, std::uint64_t skip, std::span<std::byte> out,
                           const std::string& source) {
  const std::uint64_t skipped = skip;
  std::size_t filled = 0;
  if (out.empty() && skip == 0) return 0;
  inflate_stream(compressed, source, skip + out.size(), [&](std::span<const std::byte> chunk) {
    if (skip >= chunk.size()) {
      skip -= chunk.size();
      return true;
    }
    chunk = chunk.subspan(static_cast<std::size_t>(skip));
    skip = 0;
    const std::size_t n = std::min(chunk.size(), out.size() - filled);
    std::memcpy(out.data() + filled, chunk.data(), n);
    filled += n;
    return filled < out.size();
  });
  return skipped - skip + filled;
}

std::uint64_t inflate_tail(std::span<const std::byte> compressed, std::span<std::byte> out, const std::string& source) {
  std::uint64_t seen = 0;
  std::size_t at = 0;  // where the next byte goes in the ring
  inflate_stream(compressed, source, out.size(), [&](std::span<const std::byte> chunk) {
    seen += chunk.size();
    if (out.empty()) return true;
    if (chunk.size() > out.size()) {  // only the chunk's last out.size() bytes can survive
      at = (at + chunk.size() - out.size()) % out.size();
      chunk = chunk.last(out.size());
    }
    while (!chunk.empty()) {
      const std::size_t n = std::min(chunk.size(), out.size() - at);
      std::memcpy(out.data() + at, chunk.data(), n);
      chunk = chunk.subspan(n);
      at = (at + n) % out.size();
    }
    return true;
  });
  // The oldest byte is at `at` once the ring has filled.
  if (seen >= out.size()) std::rotate(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(at), out.end());
  return seen;
}

std::uint64_t max_inflated_bytes(std::uint64_t compressed_bytes) {
  constexpr std::uint64_t kRatio = 1032;
  if (compressed_bytes > std::numeric_limits<std::uint64_t>::max() / kRatio) return std::numeric_limits<std::uint64_t>::max();
  return compressed_bytes * kRatio;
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
