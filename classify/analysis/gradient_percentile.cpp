// The streamed gradient percentile (classify/analysis/gradient_percentile.h).
#include "classify/analysis/gradient_percentile.h"

#include "classify/analysis/float_percentile.h"
#include "classify/analysis/gradient.h"

namespace tfwb {

double streamed_gradient_percentile(const Volume& volume, double p, const std::function<void(double)>& progress) {
  const double value = two_pass_percentile(
      [&](const FloatChunkSink& sink, int pass) {
        const double offset = 0.5 * pass;
        for_each_gradient_magnitude_row(
            volume, [&](std::size_t, std::span<const float> m) { sink(m); },
            progress ? std::function<void(double)>([&progress, offset](double f) { progress(offset + 0.5 * f); })
                     : std::function<void(double)>{});
      },
      p);
  if (progress) progress(1.0);
  return value;
}

}  // namespace tfwb
