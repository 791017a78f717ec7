#pragma once
// The scenes of `tfwb bench render`: a volume, a TF and a camera each, chosen so that the
// rendering modes differ (docs/rendering.md, "Speed against error"):
//   ml          synthetic:marschner-lobb (41^3) with a high-frequency TF (six narrow peaks)
//   legendre-1  synthetic:legendre (16^3), random TF (seed 1), as the seed's Fig. 21.5
//   legendre-2  the same with seed 2
//   engine      ../shared/data/engine with presets/engine_block.json (its bone-like dense parts)
//   phantom-2d  synthetic:phantom with presets/phantom_head.json, a 2D TF (value x gradient)
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/frame_settings.h"
#include "render/slicer/scene_data.h"

namespace tfwb {

struct BenchSceneSpec {
  std::string name;
  std::string description;
};
const std::vector<BenchSceneSpec>& bench_scene_specs();

// A loaded scene: the fields both renderers sample, with gradients always computed (shaded
// variants need them), and the camera every image of the scene uses.
struct BenchScene {
  std::string name;
  std::string description;
  std::string volume_name;
  ScalarField field;
  GradientVolume gradients;
  ShaderGradients shader_gradients;  // the same g_max: the scale of a cubic filter's gradients
  std::optional<ScalarField> bspline;  // the field's B-spline coefficients, once a filter asks (with_filter)
  std::optional<TfTable1D> tf_1d;
  std::optional<TfTable2D> tf_2d;
  CameraSpec camera;

  SceneData scene_data() const {
    return {.volume = &field, .gradients = &gradients, .shader_gradients = &shader_gradients,
            .tf_1d = tf_1d ? &*tf_1d : nullptr, .tf_2d = tf_2d ? &*tf_2d : nullptr,
            .bspline_coefficients = bspline ? &*bspline : nullptr};
  }
  // Makes what frames with `filter` read (the B-spline's coefficients) if not made yet.
  void with_filter(ReconstructionFilter filter) {
    if (filter == ReconstructionFilter::BSpline && !bspline) bspline = field.bspline_coefficients();
  }
};

// The ml scene's TF: six narrow opacity peaks over s (width 0.012 in s, peak 0.6 per l0_mm),
// colour by s, on 1024 nodes; of much higher frequency than the data, so post-classification at
// low slice rates misses it. `tfwb render --tf ml-peaks` uses it too.
TfTable1D narrow_peaks_tf(double l0_mm);

// Loads scene `name`: volumes of the shared data from `data_dir`, presets from `presets_dir`.
// Throws tfwb::Error for an unknown name or a missing file (naming it).
std::unique_ptr<BenchScene> load_bench_scene(const std::string& name, const std::filesystem::path& data_dir,
                                             const std::filesystem::path& presets_dir);

}  // namespace tfwb
