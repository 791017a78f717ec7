#include "classify/io/volume_io.h"

#include <algorithm>

#include "classify/error.h"
#include "classify/io/synthetic_volumes.h"

namespace tfwb {
namespace {
bool ends_with(std::string text, std::string_view suffix) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return std::tolower(c); });
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

Volume load_volume(const std::string& spec, const LoadOptions& options) {
  if (spec.rfind("synthetic:", 0) == 0) return make_synthetic(spec);
  if (options.raw) return read_raw(spec, *options.raw);
  if (ends_with(spec, ".nrrd") || ends_with(spec, ".nhdr")) return read_nrrd(spec);
  if (ends_with(spec, ".nii") || ends_with(spec, ".nii.gz") || ends_with(spec, ".hdr") ||
      ends_with(spec, ".hdr.gz") || ends_with(spec, ".img") || ends_with(spec, ".img.gz"))
    return read_nifti(spec);
  if (ends_with(spec, ".mhd") || ends_with(spec, ".mha")) return read_metaimage(spec);
  if (ends_with(spec, ".raw"))
    throw Error(spec, "", "a raw file needs --dims and --type (and usually --spacing and --endian)");
  throw Error(spec, "",
              "unknown volume format; expected .nrrd, .nhdr, .nii, .nii.gz, .hdr/.img, .mhd, .mha, .raw or synthetic:NAME");
}

}  // namespace tfwb
