#include "scene/analytic_field.h"

#include <algorithm>
#include <string_view>

#include "classify/error.h"
#include "classify/io/synthetic_volumes.h"

namespace tfwb {

bool has_analytic_field(const std::string& volume_spec) { return std::string_view(volume_spec).starts_with("synthetic:"); }

std::function<double(const glm::dvec3&)> analytic_s(const std::string& volume_spec, const ValueWindow& window) {
  if (!has_analytic_field(volume_spec))
    throw Error(volume_spec, "",
                "only synthetic volumes (synthetic:marschner-lobb, sphere, legendre, phantom) have an analytic field "
                "to integrate; this is a file");
  const SyntheticField field = synthetic_field(volume_spec);
  const double lo = window.lo, width = window.hi - window.lo;
  const double to_p = 2.0 / static_cast<double>(field.n);  // 1 mm voxels across [-1, 1]
  return [field, lo, width, to_p](const glm::dvec3& mm) {
    if (!(width > 0.0)) return 0.0;
    const double s = (field(mm.x * to_p, mm.y * to_p, mm.z * to_p) - lo) / width;
    return std::clamp(s, 0.0, 1.0);
  };
}

}  // namespace tfwb
