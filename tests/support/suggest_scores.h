#pragma once
// Precision and recall of a suggested TF against known materials and boundaries: a Gaussian
// counts as a found material when its centre s is within `tolerance` of a true material's s, a
// triangle as a found boundary when its base at the top, apex_s -+ top_width / 2, reaches the
// two true values within the tolerance each (then so is its apex of their midpoint).
#include <cmath>
#include <cstddef>
#include <utility>
#include <variant>
#include <vector>

#include "widgets/widget.h"

namespace tfwb::test {

struct SuggestScore {
  std::size_t true_materials = 0, found_materials = 0, recalled_materials = 0, precise_materials = 0;
  std::size_t true_boundaries = 0, found_boundaries = 0, recalled_boundaries = 0, precise_boundaries = 0;

  SuggestScore& operator+=(const SuggestScore& o) {
    true_materials += o.true_materials, found_materials += o.found_materials;
    recalled_materials += o.recalled_materials, precise_materials += o.precise_materials;
    true_boundaries += o.true_boundaries, found_boundaries += o.found_boundaries;
    recalled_boundaries += o.recalled_boundaries, precise_boundaries += o.precise_boundaries;
    return *this;
  }
  static double ratio(std::size_t a, std::size_t b) { return b == 0 ? 1.0 : static_cast<double>(a) / static_cast<double>(b); }
  double material_recall() const { return ratio(recalled_materials, true_materials); }
  double material_precision() const { return ratio(precise_materials, found_materials); }
  double boundary_recall() const { return ratio(recalled_boundaries, true_boundaries); }
  double boundary_precision() const { return ratio(precise_boundaries, found_boundaries); }
};

inline SuggestScore score_suggestion(const std::vector<Widget>& widgets, const std::vector<double>& true_s,
                                     const std::vector<std::pair<std::size_t, std::size_t>>& touching,
                                     double tolerance = 0.02) {
  std::vector<double> centres;
  std::vector<std::pair<double, double>> bases;
  for (const Widget& w : widgets) {
    if (const auto* g = std::get_if<Gaussian2D>(&w.shape)) centres.push_back(g->center_s);
    if (const auto* t = std::get_if<Triangle2D>(&w.shape))
      bases.push_back({t->apex_s - 0.5 * t->top_width, t->apex_s + 0.5 * t->top_width});
  }
  auto near = [&](double a, double b) { return std::abs(a - b) <= tolerance; };
  auto matches = [&](const std::pair<double, double>& base, const std::pair<std::size_t, std::size_t>& pair) {
    const double lo = std::min(true_s[pair.first], true_s[pair.second]), hi = std::max(true_s[pair.first], true_s[pair.second]);
    return near(base.first, lo) && near(base.second, hi);
  };
  SuggestScore score;
  score.true_materials = true_s.size();
  score.found_materials = centres.size();
  for (double s : true_s)
    for (double c : centres)
      if (near(s, c)) {
        ++score.recalled_materials;
        break;
      }
  for (double c : centres)
    for (double s : true_s)
      if (near(s, c)) {
        ++score.precise_materials;
        break;
      }
  score.true_boundaries = touching.size();
  score.found_boundaries = bases.size();
  for (const auto& pair : touching)
    for (const auto& base : bases)
      if (matches(base, pair)) {
        ++score.recalled_boundaries;
        break;
      }
  for (const auto& base : bases)
    for (const auto& pair : touching)
      if (matches(base, pair)) {
        ++score.precise_boundaries;
        break;
      }
  return score;
}

}  // namespace tfwb::test
