#include "classify/error.h"
#include "classify/volume_io.h"
namespace tfwb {
Volume read_metaimage(const std::string& path) { throw Error(path, "", "MetaImage reader not built yet"); }
}  // namespace tfwb
