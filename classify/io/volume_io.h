#pragma once
// Opening a volume by name: a file path (format from its extension) or synthetic:NAME[:N].
#include <optional>
#include <string>

#include "classify/io/byte_io.h"
#include "classify/volume.h"

namespace tfwb {

// How to read a headerless raw file (all fields come from the user).
struct RawOptions {
  Dims dims{0, 0, 0};
  ScalarType type = ScalarType::U8;
  Vec3d spacing_mm{1.0, 1.0, 1.0};
  Endian endian = Endian::Little;
  std::size_t header_bytes = 0;  // bytes to skip at the start of the file
};

struct LoadOptions {
  std::optional<RawOptions> raw;  // set: read `spec` as raw whatever its extension
};

// .nrrd .nhdr -> NRRD, .nii .nii.gz .hdr .img (optionally .gz) -> NIfTI-1, .mhd .mha -> MetaImage, .raw -> raw (needs
// options.raw), synthetic:NAME[:N] -> a synthetic volume. Throws Error naming the file.
Volume load_volume(const std::string& spec, const LoadOptions& options = {});

// Readers of the individual formats (each in its own file).
Volume read_nrrd(const std::string& path);
Volume read_nifti(const std::string& path);
Volume read_metaimage(const std::string& path);
Volume read_raw(const std::string& path, const RawOptions& options);

}  // namespace tfwb
