#include "classify/io/volume_io.h"

#include "classify/error.h"
#include "classify/io/synthetic_volumes.h"
#include "classify/io/text_parse.h"
#include "classify/io/volume_readers.h"

namespace tfwb {

Volume load_volume(const std::string& spec, const LoadOptions& options) {
  if (spec.rfind("synthetic:", 0) == 0) return make_synthetic(spec);
  if (options.raw) return read_raw(spec, *options.raw);
  if (const VolumeReader* reader = reader_for(spec)) return reader->read(spec);
  if (iends_with(spec, ".raw"))
    throw Error(spec, "", "a raw file needs --dims and --type (and usually --spacing and --endian)");
  throw Error(spec, "", "unknown volume format; expected " + known_suffixes() + ", .raw or synthetic:NAME");
}

}  // namespace tfwb
