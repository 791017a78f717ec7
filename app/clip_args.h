#pragma once
// The clipping options of `tfwb render` (--crop, --clip-plane) and the frame's ClipSettings
// from them (render/frame_settings.h), in the box frame of the volume they apply to.
#include <string>

#include <CLI/CLI.hpp>

#include "classify/volume.h"
#include "render/frame_settings.h"

namespace tfwb::app {

struct ClipArgs {
  std::string crop;   // "X0:X1,Y0:Y1,Z0:Z1" voxel ranges, half-open
  std::string plane;  // "nx,ny,nz,d"
};

void add_clip_options(CLI::App& cmd, ClipArgs& args);

// Throws tfwb::Error naming the option: a malformed value, a crop box empty along an axis or
// reaching past the volume, a zero normal or a non-finite number.
ClipSettings clip_settings(const ClipArgs& args, const Volume& volume);

}  // namespace tfwb::app
