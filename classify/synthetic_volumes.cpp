#include "classify/synthetic_volumes.h"

#include "classify/error.h"
namespace tfwb {
Volume make_synthetic(std::string_view spec) { throw Error(std::string(spec), "", "synthetic volumes not built yet"); }
std::vector<std::string> synthetic_names() { return {}; }
}  // namespace tfwb
