#include "scene/bench_scenes.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "classify/analysis/volume_analysis.h"
#include "classify/error.h"
#include "classify/io/synthetic_volumes.h"
#include "classify/io/volume_io.h"
#include "classify/tf/tf_builders.h"
#include "widgets/preset_json.h"
#include "widgets/rasterize.h"

namespace tfwb {
namespace {

// A random piecewise-linear TF (seed Fig. 21.5): 12 control points at random s with random
// opacity (squared, so a few are strong) and random colour, on 256 nodes.
TfTable1D random_tf(unsigned seed, double l0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  struct Point {
    double s, alpha, r, g, b;
  };
  std::vector<Point> points(12);
  for (auto& p : points) p = {u(rng), 0.8 * std::pow(u(rng), 2), u(rng), u(rng), u(rng)};
  points.push_back({0.0, 0.0, 0.5, 0.5, 0.5});
  points.push_back({1.0, 0.0, 0.5, 0.5, 0.5});
  std::sort(points.begin(), points.end(), [](const Point& a, const Point& b) { return a.s < b.s; });
  return sampled_tf(256, l0, [&](double s) {
    std::size_t k = 1;
    while (k + 1 < points.size() && points[k].s < s) ++k;
    const Point &a = points[k - 1], &b = points[k];
    const double w = b.s > a.s ? std::clamp((s - a.s) / (b.s - a.s), 0.0, 1.0) : 1.0;
    auto mix = [w](double x, double y) { return static_cast<float>(x + w * (y - x)); };
    TfSample e;
    e.alpha = mix(a.alpha, b.alpha);
    e.color = {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
    return e;
  });
}

// Fields and gradients of `volume` through `window`; g_max the 99.9th percentile.
void set_fields(BenchScene& scene, const Volume& volume, const ValueWindow& window) {
  scene.field = ScalarField::from_volume(volume, window);
  GradientField gradient = GradientField::compute(volume);
  const double g_max = gradient.percentile(kDefaultGradientPercentile);
  scene.gradients = GradientVolume::from_field(gradient, g_max > 0.0 ? g_max : 1.0);
  scene.shader_gradients = ShaderGradients::for_window(scene.gradients.g_max, window);
}

void apply_preset(BenchScene& scene, const Volume& volume, const std::filesystem::path& preset_path) {
  const Preset preset = load_preset(preset_path);
  const TfDocument& doc = preset.document;
  set_fields(scene, volume, doc.window ? *doc.window : volume.default_window());
  const double l0 = scene.field.min_spacing_mm();
  if (needs_2d_table(doc))
    scene.tf_2d = rasterize_2d(doc, doc.resolution.value_bins, doc.resolution.gradient_bins, l0);
  else
    scene.tf_1d = rasterize_1d(doc, doc.resolution.entries_1d, l0);
}

}  // namespace

TfTable1D narrow_peaks_tf(double l0) {
  return sampled_tf(1024, l0, [](double s) {
    double alpha = 0.0;
    for (int k = 0; k < 6; ++k) alpha += 0.6 * std::exp(-0.5 * std::pow((s - (0.15 + 0.14 * k)) / 0.012, 2));
    TfSample e;
    e.alpha = static_cast<float>(std::min(alpha, 1.0));
    e.color = {static_cast<float>(0.5 + 0.5 * std::cos(2 * std::numbers::pi * s)),
               static_cast<float>(0.5 + 0.5 * std::cos(2 * std::numbers::pi * (s - 1.0 / 3))),
               static_cast<float>(0.5 + 0.5 * std::cos(2 * std::numbers::pi * (s - 2.0 / 3)))};
    return e;
  });
}

const std::vector<BenchSceneSpec>& bench_scene_specs() {
  static const std::vector<BenchSceneSpec> specs{
      {"ml", "synthetic:marschner-lobb (41^3, f32) with six narrow TF peaks (width 0.012 in s)"},
      {"legendre-1", "synthetic:legendre (16^3, f32) with a random TF (seed 1), seed Fig. 21.5"},
      {"legendre-2", "synthetic:legendre (16^3, f32) with a random TF (seed 2)"},
      {"engine", "engine CT (256x256x128 u8) with presets/engine_block.json"},
      {"phantom-2d", "synthetic:phantom (128^3 i16) with presets/phantom_head.json, a 2D TF"},
  };
  return specs;
}

std::unique_ptr<BenchScene> load_bench_scene(const std::string& name, const std::filesystem::path& data_dir,
                                             const std::filesystem::path& presets_dir) {
  auto scene = std::make_unique<BenchScene>();
  scene->name = name;
  const auto& specs = bench_scene_specs();
  const auto spec = std::find_if(specs.begin(), specs.end(), [&](const BenchSceneSpec& s) { return s.name == name; });
  if (spec == specs.end()) {
    std::string names;
    for (const auto& s : specs) names += (names.empty() ? "" : ", ") + s.name;
    throw Error("", "--scenes", "unknown bench scene '" + name + "'; the scenes are " + names);
  }
  scene->description = spec->description;
  if (name == "ml") {
    scene->volume_name = "synthetic:marschner-lobb";
    const Volume volume = make_synthetic("synthetic:marschner-lobb");
    set_fields(*scene, volume, volume.default_window());
    scene->tf_1d = narrow_peaks_tf(scene->field.min_spacing_mm());
  } else if (name == "legendre-1" || name == "legendre-2") {
    scene->volume_name = "synthetic:legendre";
    const Volume volume = make_synthetic("synthetic:legendre");
    set_fields(*scene, volume, volume.default_window());
    scene->tf_1d = random_tf(name == "legendre-1" ? 1u : 2u, scene->field.min_spacing_mm());
  } else if (name == "engine") {
    const auto path = data_dir / "engine" / "engine.nii.gz";
    scene->volume_name = path.string();
    apply_preset(*scene, load_volume(path.string()), presets_dir / "engine_block.json");
  } else {
    scene->volume_name = "synthetic:phantom";
    apply_preset(*scene, make_synthetic("synthetic:phantom"), presets_dir / "phantom_head.json");
  }
  return scene;
}

}  // namespace tfwb
