#pragma once
// Opening a volume by name: a file path (format from its extension) or synthetic:NAME[:N].
#include <functional>
#include <optional>
#include <string>

#include "classify/io/byte_io.h"
#include "classify/io/volume_readers.h"
#include "classify/volume.h"

namespace tfwb {

// How to read a headerless raw file (all fields come from the user).
struct RawOptions {
  Dims dims{0, 0, 0};
  ScalarType type = ScalarType::U8;
  Vec3d spacing_mm{1.0, 1.0, 1.0};
  Endian endian = Endian::Little;
  std::size_t header_bytes = 0;  // bytes to skip at the start of the file
};

struct LoadOptions {
  std::optional<RawOptions> raw;  // set: read `spec` as raw whatever its extension
  ReadOptions read;               // --series, --array, progress
};

// synthetic:NAME[:N] -> a synthetic volume; options.raw -> the raw reader, whatever the name;
// else the reader registered for the file's ending or recognising it (classify/io/volume_readers.h),
// whose name goes into the volume's metadata. Throws Error naming the file.
Volume load_volume(const std::string& spec, const LoadOptions& options = {});

// Runs `read` (a reader on `path`) and turns what the standard library throws when a reader runs
// out of memory or sizes a container past its limit into an Error naming the file, so that no
// std:: text reaches the user; load_volume reads through it, as the last resort behind the
// readers' own bounds.
Volume read_guarded(const std::string& path, const std::function<Volume()>& read);

// A headerless raw file, with everything its header would say given by the user.
Volume read_raw(const std::string& path, const RawOptions& options);

}  // namespace tfwb
