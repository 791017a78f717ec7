// The TFs --tf names (app/named_tf.h).
#include "app/named_tf.h"

#include <algorithm>
#include <cmath>

#include "classify/error.h"
#include "classify/tf/tf_builders.h"
#include "scene/bench_scenes.h"

namespace tfwb::app {

bool is_named_tf(const std::string& name) { return name == "default" || name == "ramp" || name == "ml-peaks"; }

TfTable1D ramp_tf(double l0_mm, std::size_t entries) {
  return sampled_tf(entries, l0_mm, [](double s) {
    const double t = std::clamp((s - 0.3) / 0.7, 0.0, 1.0);
    TfSample e;
    e.alpha = static_cast<float>(0.6 * t * t * t * t);
    e.color = {static_cast<float>(0.35 + 0.65 * t), static_cast<float>(0.45 + 0.4 * t), static_cast<float>(0.85 - 0.6 * t)};
    return e;
  });
}

std::variant<TfTable1D, TfTable2D> named_tf(const std::string& name, double l0_mm, std::size_t entries) {
  if (name == "ramp") return ramp_tf(l0_mm, entries == 0 ? 256 : entries);
  if (name == "ml-peaks") {
    TfTable1D tf = narrow_peaks_tf(l0_mm);
    if (entries != 0 && entries != tf.size())
      tf = sampled_tf(entries, l0_mm, [&](double s) { return tf.lookup(s); });
    return tf;
  }
  if (name == "default") {
    TfTable2D tf = make_default_tf_2d(entries == 0 ? 256 : entries);
    tf.l0 = l0_mm;
    return tf;
  }
  throw Error("", "--tf", "--tf expects " + std::string(kNamedTfs) + ", got '" + name + "'");
}

}  // namespace tfwb::app
