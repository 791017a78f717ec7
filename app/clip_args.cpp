// tfwb render's clipping options (app/clip_args.h).
#include "app/clip_args.h"

#include <cmath>

#include "app/cli_parse.h"
#include "classify/error.h"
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

ClipSettings clip_settings(const ClipArgs& args, const Volume& volume) {
  ClipSettings clip;
  const auto& dims = volume.dims();
  const auto& sp = volume.spacing_mm();
  if (!args.crop.empty()) {
    const VoxelBox box = parse_crop(args.crop, "--crop");
    for (int a = 0; a < 3; ++a)
      if (box.begin[a] >= box.end[a] || box.end[a] > dims[a])
        throw Error("", "--crop", "the box " + args.crop + " must keep at least one voxel along each axis and end "
                                  "within the volume's " + std::to_string(dims[0]) + "x" + std::to_string(dims[1]) +
                                  "x" + std::to_string(dims[2]) + " voxels");
    set_crop_voxels(clip, box.begin, box.end, dims, {sp[0], sp[1], sp[2]});
  }
  if (!args.plane.empty()) {
    const std::vector<std::string> items = split_list(args.plane, "--clip-plane");
    std::vector<double> v;
    for (const std::string& item : items) {
      char* end = nullptr;
      const double x = std::strtod(item.c_str(), &end);
      if (end == item.c_str() || *end != '\0' || !std::isfinite(x)) v.clear(), v.resize(5);
      else v.push_back(x);
    }
    const glm::dvec3 n = v.size() == 4 ? glm::dvec3(v[0], v[1], v[2]) : glm::dvec3(0.0);
    if (v.size() != 4 || !(glm::length(n) > 0.0))
      throw Error("", "--clip-plane", "expects nx,ny,nz,d (finite numbers, a non-zero normal), got '" + args.plane + "'");
    set_clip_plane(clip, n, v[3]);
  }
  return clip;
}

}  // namespace tfwb::app
