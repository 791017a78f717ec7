// Headerless raw volumes: everything about the layout comes from the user (RawOptions).
// The file must hold exactly header_bytes + the voxel bytes; any other size almost always
// means the dims or the type are wrong, so both a short and a long file are refused.
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "classify/error.h"
#include "classify/io/volume_io.h"

namespace tfwb {

Volume read_raw(const std::string& path, const RawOptions& options) {
  for (std::size_t axis = 0; axis < 3; ++axis)
    if (!(std::isfinite(options.spacing_mm[axis]) && options.spacing_mm[axis] > 0.0))
      throw Error(path, "", "--spacing must be three positive, finite numbers (axis " + std::to_string(axis) +
                                " is " + std::to_string(options.spacing_mm[axis]) + ")");
  check_volume_size(options.dims, options.type, path);
  const std::size_t voxel_bytes = options.dims[0] * options.dims[1] * options.dims[2] * scalar_size(options.type);
  if (options.header_bytes > std::numeric_limits<std::size_t>::max() - voxel_bytes)
    throw Error(path, "", "--header-bytes " + std::to_string(options.header_bytes) + " overflows the file size");
  const std::size_t expected = options.header_bytes + voxel_bytes;

  require_regular_file(path);
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) throw Error(path, "", "cannot determine the file size: " + ec.message());
  const std::string layout = std::to_string(options.dims[0]) + " x " + std::to_string(options.dims[1]) + " x " +
                             std::to_string(options.dims[2]) + " " + std::string(scalar_name(options.type));
  if (size != expected)
    throw Error(path, "",
                "file is " + std::to_string(size) + " bytes but " + std::to_string(options.header_bytes) +
                    " header bytes + " + layout + " (" + std::to_string(voxel_bytes) + " bytes) need exactly " +
                    std::to_string(expected) + (size < expected ? "; the file is too short" :
                                                                  "; the file is too long: check --dims, --type and --header-bytes"));

  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path, "", std::string("cannot open file: ") + std::strerror(errno));
  Volume volume(options.dims, options.type, options.spacing_mm, {0.0, 0.0, 0.0}, path);
  const auto out = volume.mutable_bytes();
  in.seekg(static_cast<std::streamoff>(options.header_bytes));
  if (!in.read(reinterpret_cast<char*>(out.data()), static_cast<std::streamsize>(out.size())))
    throw Error(path, "byte " + std::to_string(options.header_bytes), "read failed before the end of the voxel data");
  if (options.endian != host_endian()) swap_byte_order(out, scalar_size(options.type));
  return volume;
}

}  // namespace tfwb
