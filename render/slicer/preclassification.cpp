#include "render/slicer/preclassification.h"

#include <stdexcept>

#include "classify/parallel.h"

namespace tfwb {

std::vector<std::array<float, 4>> preclassify(const SceneData& scene) {
  if (!scene.volume) throw std::invalid_argument("preclassify: no volume");
  if (!scene.tf_1d && !scene.tf_2d) throw std::invalid_argument("preclassify: no transfer function");
  if (scene.tf_2d && !scene.gradients) throw std::invalid_argument("preclassify: a 2D TF needs gradients");
  const auto& s = scene.volume->s;
  std::vector<std::array<float, 4>> out(s.size());
  parallel_for(0, s.size(), [&](std::size_t lo, std::size_t hi) {
    for (std::size_t i = lo; i < hi; ++i) {
      const TfSample t = scene.tf_2d ? scene.tf_2d->lookup(s[i], scene.gradients->g(i)) : scene.tf_1d->lookup(s[i]);
      out[i] = {t.color[0] * t.alpha, t.color[1] * t.alpha, t.color[2] * t.alpha, t.alpha};
    }
  }, 1 << 15);
  return out;
}

}  // namespace tfwb
