#pragma once
// Making a volume smaller before it is written elsewhere (`tfwb convert`): a box of its voxels,
// or averages over blocks of them. Both keep the voxel type, the value mapping and the metadata,
// and place the result where its voxels were in the world (along the volume's axes).
#include <cstddef>

#include "classify/volume.h"

namespace tfwb {

// The voxels [begin[i], end[i]) along each axis, in index units.
struct VoxelBox {
  Dims begin{0, 0, 0};
  Dims end{0, 0, 0};
};

// The voxels inside `box`; the origin moves to the first kept voxel. Throws Error naming the
// volume's source when the box is empty along an axis or reaches past the volume.
Volume crop_volume(const Volume& volume, const VoxelBox& box);

// Each output voxel is the mean of an N x N x N block (the last block along an axis, when N does
// not divide the size, is the mean of the voxels it has), rounded to the nearest value for integer
// types (halves away from zero). Dims become ceil(dims / N), the spacing N times the spacing, and
// the origin the centre of the first block. Throws Error naming the source when N is 0.
Volume downsample_volume(const Volume& volume, std::size_t factor);

}  // namespace tfwb
