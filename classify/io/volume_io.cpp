// Opening a volume by name: synthetic volumes, raw files and the readers' table.
#include "classify/io/volume_io.h"

#include <new>
#include <stdexcept>

#include "classify/error.h"
#include "classify/io/synthetic_volumes.h"
#include "classify/io/text_parse.h"
#include "classify/io/volume_readers.h"

namespace tfwb {
namespace {

Volume named(Volume volume, std::string_view reader) {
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
  }
}

Volume load_volume(const std::string& spec, const LoadOptions& options) {
  if (spec.rfind("synthetic:", 0) == 0) return named(make_synthetic(spec), "synthetic");
  if (options.raw) return named(read_guarded(spec, [&] { return read_raw(spec, *options.raw); }), "raw");
  if (const VolumeReader* reader = reader_recognising(spec))
    return named(read_guarded(spec, [&] { return reader->read(spec, options.read); }), reader->name);
  if (iends_with(spec, ".raw"))
    throw Error(spec, "", "a raw file needs --dims and --type (and usually --spacing and --endian)");
  throw Error(spec, "", "unknown volume format; expected " + known_suffixes() + ", .raw or synthetic:NAME");
}

}  // namespace tfwb
