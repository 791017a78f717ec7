#pragma once
// What one SliceRenderer::set_transfer_function or set_preintegration call sent to the GL, so
// that tests and benchmarks can see that an edit uploads only what it changed.
#include <cstddef>

namespace tfwb {

struct TableUpload {
  std::size_t texels = 0;    // RGBA texels uploaded, summed over the call's textures (0: no GL call)
  bool reallocated = false;  // new texture storage: the first upload, or another size or kind
};

}  // namespace tfwb
