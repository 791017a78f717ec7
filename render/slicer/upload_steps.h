#pragma once
// A volume texture sent in steps (render/slicer/steps.h): the texture is made, then filled one
// slab of slices per step (`co_yield SlabSent{}`), so that a view can send a large volume over
// several UI frames. What the upload sets takes effect with its last step; dropped before that,
// the renderer keeps what it held. A slab's texels are computed on the CPU (on both cores) and
// sent in one call that needs no GL state but the unpack alignment, which each slab sets.
#include <cstddef>

#include "render/slicer/steps.h"

namespace tfwb {

struct SlabSent {};
using UploadSteps = Steps<SlabSent>;

// Slabs of at most this many bytes of texels, unless asked for others: what is staged on the CPU
// is one slab (with its samples as floats where they are converted), never the whole volume.
inline constexpr std::size_t kUploadSlabBytes = std::size_t{16} << 20;

}  // namespace tfwb
