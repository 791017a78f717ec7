#pragma once
// The TFs `--tf` names on the command line (tfwb render, tfwb preintegrate): default (classify's
// 2D default TF, seed Fig. 17.7), ramp (1D) and ml-peaks (1D, six narrow peaks).
#include <cstddef>
#include <string>
#include <variant>

#include "classify/tf/tf_table.h"

namespace tfwb::app {

inline constexpr const char* kNamedTfs = "default, ramp or ml-peaks";
bool is_named_tf(const std::string& name);

// `--tf ramp`: a 1D ramp over the upper 70% of the value window, cool to warm, opacity 0.6 t^4
// per l0, sampled at `entries` nodes.
TfTable1D ramp_tf(double l0_mm, std::size_t entries = 256);

// The named TF for reference length l0_mm; `entries` nodes along s (0: the TF's own, 256),
// the default TF with its 128 gradient nodes. Throws tfwb::Error for an unknown name.
std::variant<TfTable1D, TfTable2D> named_tf(const std::string& name, double l0_mm, std::size_t entries = 0);

}  // namespace tfwb::app
