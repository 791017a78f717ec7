#pragma once
// The volume writers that `tfwb convert` chooses from by the output's name: one table,
// classify/io/volume_writers.cpp, one entry per format (its name, the endings it writes, its
// function), like the readers' table. Every writer writes atomically: on failure the
// destination is untouched.
#include <string>
#include <string_view>
#include <vector>

#include "classify/volume.h"

namespace tfwb {

struct WriteOptions {
  bool compress = false;  // gzip (NRRD), zlib blocks (VTI); .nii.gz compresses by its name
};

struct VolumeWriter {
  std::string_view name;                   // "NRRD"
  std::vector<std::string_view> suffixes;  // lower-case endings, ".nii.gz"
  void (*write)(const Volume& volume, const std::string& path, const WriteOptions& options);
};

const std::vector<VolumeWriter>& volume_writers();

// The writer whose suffix ends `path` (any case), or null.
const VolumeWriter* writer_for(std::string_view path);

// Every registered suffix, for messages.
std::string known_output_suffixes();

}  // namespace tfwb
