#include "render/slicer/preclassification.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>

#include "classify/parallel.h"

namespace tfwb {

std::vector<std::array<float, 4>> preclassify(const SceneData& scene) {
  if (!scene.volume) throw std::invalid_argument("preclassify: no volume");
  if (!scene.tf_1d && !scene.tf_2d) throw std::invalid_argument("preclassify: no transfer function");
  if (scene.tf_2d && !scene.gradients) throw std::invalid_argument("preclassify: a 2D TF needs gradients");
  const ScalarField& field = *scene.volume;
  std::vector<std::array<float, 4>> out(field.size());
  parallel_for(0, out.size(), [&](std::size_t lo, std::size_t hi) {
    float s[1024];
    for (std::size_t first = lo; first < hi; first += std::size(s)) {
      const std::size_t n = std::min(std::size(s), hi - first);
      field.read(first, n, s);
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = first + k;
        const TfSample t = scene.tf_2d ? scene.tf_2d->lookup(s[k], scene.gradients->g(i)) : scene.tf_1d->lookup(s[k]);
        out[i] = {t.color[0] * t.alpha, t.color[1] * t.alpha, t.color[2] * t.alpha, t.alpha};
      }
    }
  }, 1 << 15);
  return out;
}

}  // namespace tfwb
