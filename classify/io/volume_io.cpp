// Opening a volume by name: synthetic volumes, raw files and the readers' table.
#include "classify/io/volume_io.h"

#include <cstdio>
#include <new>
#include <stdexcept>

#include "classify/error.h"
#include "classify/io/synthetic_volumes.h"
#include "classify/io/text_parse.h"
#include "classify/io/volume_readers.h"

namespace tfwb {
namespace {

// The spacings tfwb renders: from a picometre to a thousand kilometres (in mm), so that a box of
// 65,535 voxels a side and the squares of its distances stay finite in the renderer's floats.
constexpr double kMinSpacingMm = 1e-9, kMaxSpacingMm = 1e9;

std::string spacing_text(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", s);
  return text;
}

Volume named(Volume volume, std::string_view reader, const std::string& spec, const std::string& position = "") {
  for (std::size_t axis = 0; axis < 3; ++axis) {
    const double s = volume.spacing_mm()[axis];
    if (!(s >= kMinSpacingMm && s <= kMaxSpacingMm))
      throw Error(spec, position,
                  "voxel spacing " + spacing_text(s) + " mm along axis " + std::to_string(axis) +
                      " is outside 1e-9 to 1e9 mm, the range tfwb renders");
  }
  if (volume.metadata().reader.empty()) volume.mutable_metadata().reader = reader;
  return volume;
}

}  // namespace

Volume read_guarded(const std::string& path, const std::function<Volume()>& read) {
  try {
    return read();
  } catch (const std::bad_alloc&) {
    throw Error(path, "", "not enough memory to read this volume");
  } catch (const std::length_error&) {
    throw Error(path, "", "the sizes the file declares are more than this reader can hold in memory");
  } catch (const std::invalid_argument& e) {  // the volume's own checks (a spacing), in tfwb's words
    throw Error(path, "", e.what());
  }
}

Volume load_volume(const std::string& spec, const LoadOptions& options) {
  if (spec.rfind("synthetic:", 0) == 0) return named(make_synthetic(spec), "synthetic", spec);
  if (options.raw) return named(read_guarded(spec, [&] { return read_raw(spec, *options.raw); }), "raw", spec, "--spacing");
  if (const VolumeReader* reader = reader_recognising(spec))
    return named(read_guarded(spec, [&] { return reader->read(spec, options.read); }), reader->name, spec);
  if (iends_with(spec, ".raw"))
    throw Error(spec, "", "a raw file needs --dims and --type (and usually --spacing and --endian)");
  throw Error(spec, "", "unknown volume format; expected " + known_suffixes() + ", .raw or synthetic:NAME");
}

}  // namespace tfwb
