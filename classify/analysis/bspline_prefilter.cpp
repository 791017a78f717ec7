#include "classify/analysis/bspline_prefilter.h"

#include <stdexcept>
#include <vector>

#include "classify/parallel.h"

namespace tfwb {
namespace {

// Solves (c_(i-1) + 4 c_i + c_(i+1)) / 6 = f_i on one line of n values `stride` apart, with
// the ends' missing neighbour taken as the end itself (diagonal 5 there); upper and rhs are scratch.
void prefilter_line(float* line, std::size_t n, std::size_t stride, std::vector<double>& upper, std::vector<double>& rhs) {
  if (n < 2) return;
  upper.resize(n);
  rhs.resize(n);
  // Forward elimination of the sub-diagonal (all 1 / 6): row i becomes c_i + upper_i c_(i+1) = rhs_i.
  double diagonal = 5.0 / 6.0;
  upper[0] = (1.0 / 6.0) / diagonal;
  rhs[0] = line[0] / diagonal;
  for (std::size_t i = 1; i < n; ++i) {
    diagonal = (i + 1 < n ? 4.0 / 6.0 : 5.0 / 6.0) - (1.0 / 6.0) * upper[i - 1];
    upper[i] = (1.0 / 6.0) / diagonal;
    rhs[i] = (static_cast<double>(line[i * stride]) - (1.0 / 6.0) * rhs[i - 1]) / diagonal;
  }
  // Back substitution.
  double next = rhs[n - 1];
  line[(n - 1) * stride] = static_cast<float>(next);
  for (std::size_t i = n - 1; i-- > 0;) {
    next = rhs[i] - upper[i] * next;
    line[i * stride] = static_cast<float>(next);
  }
}

}  // namespace

void bspline_prefilter(std::span<float> values, const Dims& dims) {
  if (values.size() != dims[0] * dims[1] * dims[2])
    throw std::invalid_argument("bspline_prefilter: " + std::to_string(values.size()) + " values for dims " +
                                std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]));
  const std::size_t strides[3] = {1, dims[0], dims[0] * dims[1]};
  for (int axis = 0; axis < 3; ++axis) {
    const std::size_t n = dims[axis], stride = strides[axis];
    const std::size_t lines = values.size() / std::max<std::size_t>(n, 1);
    // Line l's first value: l enumerates the other two axes, the lower one fastest.
    const int a = axis == 0 ? 1 : 0, b = axis == 2 ? 1 : 2;
    parallel_for(0, lines, [&](std::size_t lo, std::size_t hi) {
      std::vector<double> upper, rhs;
      for (std::size_t l = lo; l < hi; ++l) {
        const std::size_t first = (l % dims[a]) * strides[a] + (l / dims[a]) * strides[b];
        prefilter_line(values.data() + first, n, stride, upper, rhs);
      }
    }, 64);
  }
}

}  // namespace tfwb
