#pragma once
// The clipping options of `tfwb render` (--crop, --clip-plane) and the frame's ClipSettings
// from them (render/frame_settings.h), in the box frame of the volume they apply to.
#include <string>

#include <CLI/CLI.hpp>

#include "classify/io/volume_crop.h"
#include "classify/volume.h"
#include "render/frame_settings.h"

namespace tfwb::app {

struct ClipArgs {
  std::string crop;   // "X0:X1,Y0:Y1,Z0:Z1" voxel ranges, half-open
  std::string plane;  // "nx,ny,nz,d"
};

void add_clip_options(CLI::App& cmd, ClipArgs& args);

// "X0:X1,Y0:Y1,Z0:Z1" keeping at least one voxel of `dims` along each axis, and "nx,ny,nz,d"
// (finite, a non-zero normal) as (n, d): what --crop and --clip-plane (and the workbench's crop and
// clip_plane) take. Throw tfwb::Error naming `option` and what is wrong.
VoxelBox checked_crop(const std::string& text, const Dims& dims, const std::string& option);
glm::dvec4 parse_clip_plane(const std::string& text, const std::string& option);

// Throws tfwb::Error naming the option: a malformed value, a crop box empty along an axis or
// reaching past the volume, a zero normal or a non-finite number.
ClipSettings clip_settings(const ClipArgs& args, const Volume& volume);

}  // namespace tfwb::app
