#include "classify/tf/tf_table.h"

#include <algorithm>
#include <cmath>

namespace tfwb {
namespace {
// Position x in [0, 1] on a grid of n nodes: the lower node and the weight of the upper one.
std::pair<std::size_t, float> grid_cell(double x, std::size_t n) {
  const double c = std::isnan(x) ? 0.0 : std::clamp(x, 0.0, 1.0);
  const double t = c * static_cast<double>(n - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(t), n - 2);
  return {i, static_cast<float>(t - static_cast<double>(i))};
}
}  // namespace

TfSample mix(const TfSample& a, const TfSample& b, float t) {
  TfSample r;
  for (int c = 0; c < 3; ++c) {
    r.color[c] = a.color[c] + t * (b.color[c] - a.color[c]);
    r.indirect[c] = a.indirect[c] + t * (b.indirect[c] - a.indirect[c]);
  }
  r.alpha = a.alpha + t * (b.alpha - a.alpha);
  r.shading = a.shading + t * (b.shading - a.shading);
  return r;
}

TfSample TfTable1D::lookup(double s) const {
  const auto [i, t] = grid_cell(s, entries.size());
  return mix(entries[i], entries[i + 1], t);
}

TfSample TfTable2D::lookup(double s, double g) const {
  const auto [i, ti] = grid_cell(s, value_bins);
  const auto [j, tj] = grid_cell(g, gradient_bins);
  return mix(mix(at(i, j), at(i + 1, j), ti), mix(at(i, j + 1), at(i + 1, j + 1), ti), tj);
}

}  // namespace tfwb
