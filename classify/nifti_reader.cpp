#include "classify/error.h"
#include "classify/volume_io.h"
namespace tfwb {
Volume read_nifti(const std::string& path) { throw Error(path, "", "NIfTI reader not built yet"); }
}  // namespace tfwb
