#pragma once
// The value mapping of a Volume (data value = stored value * scale + offset) as tfwb records it in
// a NRRD header: two key/value pairs, written only when the mapping is not the identity.
//   tfwb_value_scale:=<scale>
//   tfwb_value_offset:=<offset>
// The NRRD format has no field for this; other readers see the stored values and keep the pairs.
#include <string>
#include <string_view>

#include "classify/io/nrrd_header.h"

namespace tfwb {

inline constexpr std::string_view kNrrdValueScaleKey = "tfwb_value_scale";
inline constexpr std::string_view kNrrdValueOffsetKey = "tfwb_value_offset";

struct ValueMapping {
  double scale = 1.0;
  double offset = 0.0;
};

// The mapping the header's key/value pairs give (identity when absent). Throws Error naming
// `path` and the line when a value is not a finite number or the scale is zero.
ValueMapping nrrd_value_mapping(const NrrdHeader& header, const std::string& path);

}  // namespace tfwb
