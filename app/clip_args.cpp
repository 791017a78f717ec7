// tfwb render's clipping options (app/clip_args.h).
#include "app/clip_args.h"

#include <cmath>

#include "app/cli_parse.h"
#include "classify/error.h"
#include "classify/io/text_parse.h"
#include "render/clip.h"

namespace tfwb::app {

void add_clip_options(CLI::App& cmd, ClipArgs& args) {
  cmd.add_option("--crop", args.crop,
                 "Draw only the voxels X0:X1,Y0:Y1,Z0:Z1 (index ranges, half-open, as tfwb convert --crop): the "
                 "rest of the volume is left out, by the slicer and the reference alike");
  cmd.add_option("--clip-plane", args.plane,
                 "Leave out what lies beyond the plane nx,ny,nz,d: keeps the points p with n . p <= d, p in mm from "
                 "the volume's centre along its index axes (n need not be unit)");
}

VoxelBox checked_crop(const std::string& text, const Dims& dims, const std::string& option) {
  const VoxelBox box = parse_crop(text, option);
  for (int a = 0; a < 3; ++a)
    if (box.begin[a] >= box.end[a] || box.end[a] > dims[a])
      throw Error("", option, "the box " + text + " must keep at least one voxel along each axis and end within the "
                              "volume's " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" +
                              std::to_string(dims[2]) + " voxels");
  return box;
}

glm::dvec4 parse_clip_plane(const std::string& text, const std::string& option) {
  const std::vector<std::string> items = split_list(text, option);
  glm::dvec4 plane(0.0);
  bool ok = items.size() == 4;
  for (std::size_t i = 0; ok && i < 4; ++i) {
    const auto x = parse_double(items[i]);
    ok = x && std::isfinite(*x);
    if (ok) plane[static_cast<int>(i)] = *x;
  }
  if (!ok || !(glm::length(glm::dvec3(plane)) > 0.0))
    throw Error("", option, "expects nx,ny,nz,d (finite numbers, a non-zero normal), got '" + text + "'");
  return plane;
}

ClipSettings clip_settings(const ClipArgs& args, const Volume& volume) {
  ClipSettings clip;
  if (!args.crop.empty()) {
    const VoxelBox box = checked_crop(args.crop, volume.dims(), "--crop");
    const auto& sp = volume.spacing_mm();
    set_crop_voxels(clip, box.begin, box.end, volume.dims(), {sp[0], sp[1], sp[2]});
  }
  if (!args.plane.empty()) {
    const glm::dvec4 plane = parse_clip_plane(args.plane, "--clip-plane");
    set_clip_plane(clip, glm::dvec3(plane), plane.w);
  }
  return clip;
}

}  // namespace tfwb::app
