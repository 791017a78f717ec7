#pragma once
// The MetaImage (.mhd, .mha; docs/formats.md) reader. Throws tfwb::Error naming the file, the place in it and what is wrong.
#include <string>

#include "classify/volume.h"

namespace tfwb {

Volume read_metaimage(const std::string& path);

}  // namespace tfwb
