#pragma once
// Writing a Volume as NRRD (NRRD0004), readable by teem and every NRRD reader: dimension 3, the
// space directions as the metadata's axes times the spacing, in the metadata's space
// (right-anterior-superior for RAS, else left-posterior-superior), the origin as the space origin,
// and a non-identity value mapping as tfwb's key/value pairs (nrrd_value_mapping.h).
#include <string>

#include "classify/volume.h"

namespace tfwb {

struct NrrdWriteOptions {
  enum class Encoding { Raw, Gzip, Ascii };
  Encoding encoding = Encoding::Raw;
  // Header and data in two files: `path` holds the header, and the data go beside it under the
  // same name with .raw, .raw.gz or .txt in place of .nhdr/.nrrd. A path ending in .nhdr is
  // always written detached.
  bool detached = false;
};

// Throws Error naming the file on failure; existing files are left untouched then.
void write_nrrd(const Volume& volume, const std::string& path, const NrrdWriteOptions& options = {});

}  // namespace tfwb
