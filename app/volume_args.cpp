#include "app/volume_args.h"

#include <iostream>
#include <sstream>

#include "classify/error.h"
#include "classify/io/volume_io.h"
#include "scene/progress.h"

namespace tfwb::app {
namespace {

template <class T, std::size_t N>
std::array<T, N> parse_list(const std::string& text, const char* option) {
  std::array<T, N> values{};
  std::stringstream in(text);
  std::string item;
  std::size_t n = 0;
  while (std::getline(in, item, ',')) {
    std::stringstream one(item);
    T v{};
    if (n == N || !(one >> v) || !(one >> std::ws).eof())
      throw Error("", "", std::string(option) + " expects " + std::to_string(N) + " comma-separated numbers, got '" + text + "'");
    values[n++] = v;
  }
  if (n != N) throw Error("", "", std::string(option) + " expects " + std::to_string(N) + " comma-separated numbers, got '" + text + "'");
  return values;
}

}  // namespace

void VolumeArgs::add_to(CLI::App& command, bool required) {
  auto* opt = command.add_option("VOLUME", spec,
                                 "Volume file (.nrrd .nhdr .nii .nii.gz .hdr/.img .mhd .mha .vtk .slc .raw) or synthetic:NAME[:N] "
                                 "(phantom, marschner-lobb, sphere, legendre)");
  if (required) opt->required();
  command.add_option("--dims", dims, "Raw files: dimensions X,Y,Z");
  command.add_option("--type", type, "Raw files: voxel type u8 i8 u16 i16 u32 i32 f32 f64");
  command.add_option("--spacing", spacing, "Raw files: voxel spacing a,b,c in mm (default 1,1,1)");
  command.add_option("--endian", endian, "Raw files: byte order little|big")->check(CLI::IsMember({"little", "big"}));
  command.add_option("--header-bytes", header_bytes, "Raw files: bytes to skip before the voxels");
  command.add_option("--series", series, "DICOM: the series to read, by number (as tfwb info lists them) or UID");
  command.add_option("--array", array, "VTK files: the point-data array to read (default: the active scalars)");
}

Volume VolumeArgs::load(bool print_notes) const {
  LoadOptions options;
  options.read.series = series;
  options.read.array = array;
  if (!dims.empty() || !type.empty()) {
    if (dims.empty() || type.empty()) throw Error(spec, "", "a raw file needs both --dims and --type");
    RawOptions raw;
    raw.dims = parse_list<std::size_t, 3>(dims, "--dims");
    const auto t = parse_scalar_name(type);
    if (!t) throw Error(spec, "", "unknown voxel type '" + type + "'; use u8 i8 u16 i16 u32 i32 f32 f64");
    raw.type = *t;
    if (!spacing.empty()) raw.spacing_mm = parse_list<double, 3>(spacing, "--spacing");
    raw.endian = endian == "big" ? Endian::Big : Endian::Little;
    raw.header_bytes = header_bytes;
    options.raw = raw;
  }
  Volume volume = [&] {
    ProgressLine progress("loading " + spec);
    options.read.progress = progress.callback();
    return load_volume(spec, options);
  }();
  if (print_notes)
    for (const std::string& note : volume.metadata().notes) std::cerr << "tfwb: note: " << note << "\n";
  return volume;
}

}  // namespace tfwb::app
