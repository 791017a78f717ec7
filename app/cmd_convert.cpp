// tfwb convert VOLUME OUT: writes what tfwb loaded in the format OUT's ending names (the writers'
// table), optionally a box of it (--crop) and block averages of it (--downsample), in that order.
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "app/cli_parse.h"
#include "app/commands.h"
#include "app/volume_args.h"
#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/text_parse.h"
#include "classify/io/volume_crop.h"
#include "classify/io/volume_writers.h"

namespace tfwb::app {
namespace {

struct ConvertArgs {
  VolumeArgs volume;
  std::string output;
  bool gzip = false;
  std::string crop;         // "X0:X1,Y0:Y1,Z0:Z1"
  long long downsample = 1;
};

std::string number(double v) {
  char text[64];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text;
}

void run_convert(const ConvertArgs& args) {
  check_output_paths({{"OUT", args.output}});  // before loading: a failing convert writes nothing
  const VolumeWriter* writer = writer_for(args.output);
  if (!writer)
    throw Error(args.output, "", "unknown output format; tfwb convert writes " + known_output_suffixes());
  if (args.downsample < 1)
    throw Error("", "--downsample", "needs a whole number N >= 1, got " + std::to_string(args.downsample));
  const std::optional<VoxelBox> box = args.crop.empty() ? std::nullopt : std::optional(parse_crop(args.crop, "--crop"));

  Volume volume = args.volume.load();
  if (box) {
    try {
      volume = crop_volume(volume, *box);
    } catch (const Error& e) {
      throw Error(e.file(), "--crop", e.message());
    }
  }
  if (args.downsample > 1) volume = downsample_volume(volume, static_cast<std::size_t>(args.downsample));

  writer->write(volume, args.output, WriteOptions{.compress = args.gzip});
  const Dims& d = volume.dims();
  const Vec3d& s = volume.spacing_mm();
  const bool compressed = args.gzip || iends_with(args.output, ".gz");
  std::cout << "wrote " << args.output << ": " << d[0] << " x " << d[1] << " x " << d[2] << " "
            << scalar_name(volume.type()) << ", spacing " << number(s[0]) << " x " << number(s[1]) << " x "
            << number(s[2]) << " mm, " << writer->name << (compressed ? " (gzip)" : "") << "\n";
}

}  // namespace

void add_convert_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("convert", "Write a volume in another format (by OUT's ending), optionally cropped "
                                            "and downsampled");
  auto args = std::make_shared<ConvertArgs>();
  args->volume.add_to(*cmd);
  cmd->add_option("OUT", args->output, "File to write: " + known_output_suffixes())->required();
  cmd->add_flag("--gzip", args->gzip, "Compress the data (NRRD; a NIfTI file is compressed when named .nii.gz)");
  cmd->add_option("--crop", args->crop,
                  "Keep the voxels X0..X1-1, Y0..Y1-1, Z0..Z1-1 (X0:X1,Y0:Y1,Z0:Z1, half-open, in voxels); "
                  "the origin moves to the first kept voxel");
  cmd->add_option("--downsample", args->downsample,
                  "After --crop: average N x N x N blocks (the last, partial blocks average what they have); "
                  "spacing x N, origin at the first block's centre; the voxel type is kept, integer types "
                  "rounded to the nearest value");
  cmd->callback([args] { run_convert(*args); });
}

}  // namespace tfwb::app
