#pragma once
// The NRRD (.nrrd, .nhdr: attached or detached data; docs/nrrd.md) reader. Throws tfwb::Error naming the file, the place in it and what is wrong.
#include <string>

#include "classify/volume.h"

namespace tfwb {

Volume read_nrrd(const std::string& path);

}  // namespace tfwb
