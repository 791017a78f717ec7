#pragma once
// The VOLUME argument shared by every command, with the options a raw file needs.
#include <CLI/CLI.hpp>

#include <string>

#include "classify/volume.h"

namespace tfwb::app {

struct VolumeArgs {
  std::string spec = "synthetic:phantom";
  std::string dims;     // "X,Y,Z", raw only
  std::string type;     // u8 i8 u16 i16 u32 i32 f32 f64, raw only
  std::string spacing;  // "a,b,c" in mm, raw only
  std::string endian = "little";
  std::size_t header_bytes = 0;
  std::string series;  // DICOM folders with several series: number or UID
  std::string array;   // VTK files with several point-data arrays: the array's name

  // Adds VOLUME (positional; `required` or defaulting to the built-in phantom) and the raw options.
  void add_to(CLI::App& command, bool required = true);
  // Loads the volume, with a progress line when it takes long, and prints the reader's notes
  // (skipped files, resampling) to stderr when `print_notes`. Throws tfwb::Error.
  Volume load(bool print_notes = true) const;
};

}  // namespace tfwb::app
