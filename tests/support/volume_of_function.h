#pragma once
// A test volume of type T whose voxel (x, y, z) holds f(x, y, z), for the derivative tests.
#include "classify/volume.h"

namespace tfwb::test {

template <class T, class F>
Volume make_volume(Dims dims, Vec3d spacing, F&& f) {
  Volume v(dims, scalar_type_of<T>(), spacing);
  auto voxels = v.mutable_voxels<T>();
  for (std::size_t z = 0; z < dims[2]; ++z)
    for (std::size_t y = 0; y < dims[1]; ++y)
      for (std::size_t x = 0; x < dims[0]; ++x) voxels[v.index(x, y, z)] = static_cast<T>(f(x, y, z));
  return v;
}

}  // namespace tfwb::test
