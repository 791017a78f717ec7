#include "classify/error.h"
#include "classify/volume_io.h"
namespace tfwb {
Volume read_nrrd(const std::string& path) { throw Error(path, "", "NRRD reader not built yet"); }
}  // namespace tfwb
