// Cropping and block-averaging volumes (volume_crop.h).
#include "classify/io/volume_crop.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>

#include "classify/error.h"

namespace tfwb {
namespace {

const char* const kAxisNames[] = {"x", "y", "z"};

// A volume of `dims` like `like` (type, value mapping, metadata, source), at `spacing` and `origin`.
Volume shaped_like(const Volume& like, const Dims& dims, const Vec3d& spacing, const Vec3d& origin) {
  Volume out(dims, like.type(), spacing, origin, like.source());
  out.set_value_mapping(like.scale(), like.offset());
  out.mutable_metadata() = like.metadata();
  return out;
}

// The world position `steps[i]` voxels along each of the volume's axes from its origin.
Vec3d moved_origin(const Volume& volume, const Vec3d& steps) {
  Vec3d origin = volume.origin_mm();
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t c = 0; c < 3; ++c)
      origin[c] += volume.metadata().axes[i][c] * volume.spacing_mm()[i] * steps[i];
  return origin;
}

template <class T>
T block_mean(const Volume& in, const Dims& from, const Dims& to) {
  const std::span<const T> v = in.voxels<T>();
  const std::size_t count = (to[0] - from[0]) * (to[1] - from[1]) * (to[2] - from[2]);
  if constexpr (std::is_floating_point_v<T>) {
    double sum = 0.0;
    for (std::size_t z = from[2]; z < to[2]; ++z)
      for (std::size_t y = from[1]; y < to[1]; ++y)
        for (std::size_t x = from[0]; x < to[0]; ++x) sum += static_cast<double>(v[in.index(x, y, z)]);
    return static_cast<T>(sum / static_cast<double>(count));
  } else {
    std::int64_t sum = 0;  // exact for blocks up to 2^31 voxels of any 32-bit type
    for (std::size_t z = from[2]; z < to[2]; ++z)
      for (std::size_t y = from[1]; y < to[1]; ++y)
        for (std::size_t x = from[0]; x < to[0]; ++x) sum += static_cast<std::int64_t>(v[in.index(x, y, z)]);
    return static_cast<T>(std::llround(static_cast<long double>(sum) / static_cast<long double>(count)));
  }
}

}  // namespace

Volume crop_volume(const Volume& volume, const VoxelBox& box) {
  const Dims& d = volume.dims();
  Dims dims;
  for (std::size_t i = 0; i < 3; ++i) {
    const std::string range = std::to_string(box.begin[i]) + ":" + std::to_string(box.end[i]);
    if (box.begin[i] >= box.end[i])
      throw Error(volume.source(), "", "the crop box " + range + " along " + kAxisNames[i] +
                                           " is empty (it needs first < last, half-open: first:last keeps last - first voxels)");
    if (box.end[i] > d[i])
      throw Error(volume.source(), "", "the crop box " + range + " along " + kAxisNames[i] + " reaches past the volume's " +
                                           std::to_string(d[i]) + " voxels (0:" + std::to_string(d[i]) + " keeps them all)");
    dims[i] = box.end[i] - box.begin[i];
  }
  const Vec3d steps{static_cast<double>(box.begin[0]), static_cast<double>(box.begin[1]),
                    static_cast<double>(box.begin[2])};
  Volume out = shaped_like(volume, dims, volume.spacing_mm(), moved_origin(volume, steps));
  const std::size_t voxel = scalar_size(volume.type());
  const std::size_t row = dims[0] * voxel;
  const std::span<const std::byte> from = volume.bytes();
  const std::span<std::byte> to = out.mutable_bytes();
  for (std::size_t z = 0; z < dims[2]; ++z)
    for (std::size_t y = 0; y < dims[1]; ++y)
      std::memcpy(to.data() + out.index(0, y, z) * voxel,
                  from.data() + volume.index(box.begin[0], box.begin[1] + y, box.begin[2] + z) * voxel, row);
  return out;
}

Volume downsample_volume(const Volume& volume, std::size_t factor) {
  if (factor == 0) throw Error(volume.source(), "", "a downsampling factor must be at least 1, got 0");
  if (factor == 1) return volume;
  const Dims& d = volume.dims();
  Dims dims;
  Vec3d spacing, first_centre;
  for (std::size_t i = 0; i < 3; ++i) {
    dims[i] = (d[i] + factor - 1) / factor;
    spacing[i] = volume.spacing_mm()[i] * static_cast<double>(factor);
    first_centre[i] = 0.5 * static_cast<double>(std::min(factor, d[i]) - 1);
  }
  Volume out = shaped_like(volume, dims, spacing, moved_origin(volume, first_centre));
  visit_scalar(volume.type(), [&](auto tag) {
    using T = decltype(tag);
    const std::span<T> result = out.mutable_voxels<T>();
    for (std::size_t z = 0; z < dims[2]; ++z)
      for (std::size_t y = 0; y < dims[1]; ++y)
        for (std::size_t x = 0; x < dims[0]; ++x) {
          const Dims from{x * factor, y * factor, z * factor};
          const Dims to{std::min(from[0] + factor, d[0]), std::min(from[1] + factor, d[1]),
                        std::min(from[2] + factor, d[2])};
          result[out.index(x, y, z)] = block_mean<T>(volume, from, to);
        }
  });
  return out;
}

}  // namespace tfwb
