#include "classify/error.h"
#include "classify/volume_io.h"
namespace tfwb {
Volume read_raw(const std::string& path, const RawOptions&) { throw Error(path, "", "raw reader not built yet"); }
}  // namespace tfwb
