#pragma once
// The volume readers that load_volume (classify/io/volume_io.h) chooses from: one table,
// classify/io/volume_readers.cpp, where a reader is registered with one entry (its name, the
// file-name endings it reads, what else it recognises, its function). A path is matched by its
// ending first; a path with no known ending (a DICOM folder, a file named I10) is offered to each
// reader's `recognises`. The unknown-format message comes from the same table.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "classify/volume.h"

namespace tfwb {

// What a user may choose about a file that holds more than one volume, and how long it takes.
struct ReadOptions {
  std::string series;  // DICOM: a series number (1-based, as `tfwb info` lists them) or UID
  std::string array;   // VTK: the point-data array's name (default: the active scalars, else the first)
  std::function<void(double)> progress;  // fraction done, for readers of many files
};

struct VolumeReader {
  std::string_view name;                   // "NRRD": what the format is called
  std::vector<std::string_view> suffixes;  // lower-case file-name endings, ".nii.gz"
  Volume (*read)(const std::string& path, const ReadOptions& options);
  // For paths without a registered ending: true when this reader reads `path` (a folder, magic
  // bytes). Null: suffixes only. Must not throw; reads at most a file's first kilobytes.
  bool (*recognises)(const std::string& path) = nullptr;
};

// Every registered reader, in the order they are asked.
const std::vector<VolumeReader>& volume_readers();

// The reader whose suffix ends `path` (compared case-insensitively), or null.
const VolumeReader* reader_for(std::string_view path);

// reader_for(path), else the first reader that recognises `path`, else null.
const VolumeReader* reader_recognising(const std::string& path);

// ".nrrd, .nhdr, .nii, ..., or .mha": every registered suffix, for messages.
std::string known_suffixes();

}  // namespace tfwb
