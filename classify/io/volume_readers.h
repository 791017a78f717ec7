#pragma once
// The volume readers that load_volume (classify/io/volume_io.h) chooses from by a file's name:
// one table, classify/io/volume_readers.cpp, where a reader is registered with one entry (its
// name, the file-name endings it reads, its function). The unknown-format message comes from
// the same table.
#include <string>
#include <string_view>
#include <vector>

#include "classify/volume.h"

namespace tfwb {

struct VolumeReader {
  std::string_view name;                   // "NRRD": what the format is called
  std::vector<std::string_view> suffixes;  // lower-case file-name endings, ".nii.gz"
  Volume (*read)(const std::string& path);
};

// Every registered reader, in the order they are asked.
const std::vector<VolumeReader>& volume_readers();

// The reader whose suffix ends `path` (compared case-insensitively), or null.
const VolumeReader* reader_for(std::string_view path);

// ".nrrd, .nhdr, .nii, ..., or .mha": every registered suffix, for messages.
std::string known_suffixes();

}  // namespace tfwb
