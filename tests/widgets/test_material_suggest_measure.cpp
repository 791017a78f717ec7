// Precision and recall of the suggested materials and boundaries on volumes of known materials
// (tests/support/material_volumes.h, seeds 1..40 of 64^3, asserted; seeds 41..120 in a disabled
// test, run with --gtest_also_run_disabled_tests) and on the phantom (synthetic:phantom:128: air,
// soft tissue, vessel, bone). Prints the rows of the table in docs/guidance.md.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "classify/io/synthetic_volumes.h"
#include "support/material_volumes.h"
#include "support/suggest_scores.h"
#include "widgets/material_suggest_tf.h"

using namespace tfwb;

namespace {

constexpr unsigned kSeeds = 40;

void print_row(const char* what, const test::SuggestScore& s) {
  std::printf("| %s | %zu / %zu | %.3f | %.3f | %zu / %zu | %.3f | %.3f |\n", what, s.found_materials, s.true_materials,
              s.material_precision(), s.material_recall(), s.found_boundaries, s.true_boundaries, s.boundary_precision(),
              s.boundary_recall());
}

std::string describe(const SuggestedTf& tf) {
  std::string out;
  for (const std::string& n : tf.names) out += "  " + n + "\n";
  return out;
}

// Scores over seeds first .. last, the failing seeds printed with what was found.
test::SuggestScore score_seeds(unsigned first, unsigned last) {
  test::SuggestScore total;
  std::size_t nested = 0;  // true boundaries between two shapes, not with the background
  for (unsigned seed = first; seed <= last; ++seed) {
    const test::MaterialVolume mv = test::make_material_volume(seed);
    VolumeAnalysis analysis(mv.volume);
    const SuggestedTf tf = suggest_transfer_function(analysis);
    const std::vector<double> s = mv.true_s();
    const test::SuggestScore score = test::score_suggestion(tf.widgets, s, mv.touching);
    if (score.precise_materials != score.found_materials || score.recalled_materials != score.true_materials ||
        score.precise_boundaries != score.found_boundaries || score.recalled_boundaries != score.true_boundaries) {
      std::printf("seed %u: true s", seed);
      for (double v : s) std::printf(" %.3f", v);
      std::printf(", touching");
      for (const auto& [a, b] : mv.touching) std::printf(" (%zu, %zu)", a, b);
      std::printf("; found\n%s", describe(tf).c_str());
    }
    total += score;
    for (const auto& [a, b] : mv.touching) nested += a != 0;
  }
  char what[64];
  std::snprintf(what, sizeof what, "generated, seeds %u..%u of 64^3", first, last);
  print_row(what, total);
  std::printf("(%zu of the %zu true boundaries between nested shapes)\n", nested, total.true_boundaries);
  return total;
}

}  // namespace

TEST(MaterialSuggestMeasure, GeneratedVolumesReachPrecisionAndRecallOfNinetyPercent) {
  const test::SuggestScore total = score_seeds(1, kSeeds);
  EXPECT_GE(total.material_precision(), 0.9);
  EXPECT_GE(total.material_recall(), 0.9);
  EXPECT_GE(total.boundary_precision(), 0.9);
  EXPECT_GE(total.boundary_recall(), 0.9);
}

// Seeds the thresholds were never looked at with (run with --gtest_also_run_disabled_tests).
TEST(MaterialSuggestMeasure, DISABLED_MoreSeeds) { score_seeds(kSeeds + 1, 3 * kSeeds); }

TEST(MaterialSuggestMeasure, PhantomMaterialsAndBoundaries) {
  VolumeAnalysis analysis(make_synthetic("synthetic:phantom:128"));
  const SuggestedTf tf = suggest_transfer_function(analysis);
  const ValueWindow w = analysis.default_window();
  using M = PhantomMaterials;
  std::vector<double> s;
  for (double v : {M::air, M::soft_tissue, M::vessel, M::bone}) s.push_back((v - w.lo) / (w.hi - w.lo));
  const test::SuggestScore score = test::score_suggestion(tf.widgets, s, {{0, 1}, {1, 2}, {1, 3}});
  std::printf("%s", describe(tf).c_str());
  print_row("synthetic:phantom:128", score);
  EXPECT_EQ(score.material_recall(), 1.0);
  EXPECT_EQ(score.material_precision(), 1.0);
  EXPECT_EQ(score.boundary_recall(), 1.0);
  EXPECT_EQ(score.boundary_precision(), 1.0);
}
