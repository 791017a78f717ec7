#include "render/slicer/preclassification.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>

#include "classify/parallel.h"

namespace tfwb {

std::vector<std::array<float, 4>> preclassify(const SceneData& scene) {
  if (!scene.volume) throw std::invalid_argument("preclassify: no volume");
  if (!scene.tf_1d && !scene.tf_2d) throw std::invalid_argument("preclassify: no transfer function");
  if (scene.tf_2d && !scene.gradients && !scene.y_axis)
    throw std::invalid_argument("preclassify: a 2D TF needs gradients (or a y axis)");
  if (scene.y_axis && scene.y_axis->dims != scene.volume->dims)
    throw std::invalid_argument("preclassify: the y axis' dims differ from the volume's");
  const ScalarField& field = *scene.volume;
  std::vector<std::array<float, 4>> out(field.size());
  parallel_for(0, out.size(), [&](std::size_t lo, std::size_t hi) {
    float s[1024], y[1024];
    for (std::size_t first = lo; first < hi; first += std::size(s)) {
      const std::size_t n = std::min(std::size(s), hi - first);
      field.read(first, n, s);
      if (scene.tf_2d && scene.y_axis) scene.y_axis->read(first, n, y);  // the TF's second coordinate: y, not g
      for (std::size_t k = 0; k < n; ++k) {
        const std::size_t i = first + k;
        const TfSample t = !scene.tf_2d ? scene.tf_1d->lookup(s[k])
                           : scene.tf_2d->lookup(s[k], scene.y_axis ? y[k] : scene.gradients->g(i));
        out[i] = {t.color[0] * t.alpha, t.color[1] * t.alpha, t.color[2] * t.alpha, t.alpha};
      }
    }
  }, 1 << 15);
  return out;
}

}  // namespace tfwb
