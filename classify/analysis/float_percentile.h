#pragma once
// The p-th percentile of non-negative floats, exact, in two passes over their source and a few
// 65536-entry count arrays, whatever their number: pass 1 counts the finite values by the top 16
// bits of their bit pattern (monotonic in the value for floats >= 0), pass 2 counts, inside the
// one or two buckets that hold the order statistics the rule needs, the low 16 bits. A float is
// its 32 bits, so both statistics are then known exactly. The rule: type 7, x_k + f (x_{k+1} -
// x_k) with q = p / 100 (n - 1), k = floor(q), over the finite values; 0 when there is none.
// GradientField::percentile (over its magnitudes) and streamed_gradient_percentile (over the
// volume's magnitude rows) both use it, so the two give the same number bit for bit.
#include <functional>
#include <span>

namespace tfwb {

// Called with every chunk of the values, from any number of threads at once.
using FloatChunkSink = std::function<void(std::span<const float>)>;
// Runs the sink over all the values once; `pass` is 0 or 1 (for progress).
using FloatSource = std::function<void(const FloatChunkSink& sink, int pass)>;

// Throws std::invalid_argument unless 0 <= p <= 100 ("gradient percentile must lie in [0, 100]").
double two_pass_percentile(const FloatSource& source, double p);

}  // namespace tfwb
