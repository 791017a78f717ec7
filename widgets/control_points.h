#pragma once
// The 1D transfer function as piecewise-linear control points per channel (seed Fig. 15.3:
// separate colour and opacity points), like Inviwo's sorted (position, value) points.
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "widgets/widget.h"

namespace tfwb {

enum class Channel { Color, Opacity, Indirect, Shading };
inline constexpr std::array<Channel, 4> kAllChannels{Channel::Color, Channel::Opacity, Channel::Indirect,
                                                     Channel::Shading};
const char* channel_name(Channel channel);  // "color", "opacity", "indirect", "shading"
bool is_scalar(Channel channel);            // opacity and shading hold one number per point

// A point at s in [0, 1]. Colour channels (color, indirect) use all of `value`; scalar channels
// (opacity, shading) keep the number in value[0] and, canonically, value = {v, v, v}.
struct ControlPoint {
  double s = 0.0;
  Rgb value{0.0, 0.0, 0.0};
  bool operator==(const ControlPoint&) const = default;
};

// Points sorted by s (equal positions allowed: a step). Between points the channel is linear,
// beyond the first and last point constant; an empty channel has its default value:
// colour white, opacity 0, indirect 0, shading 1.
struct TfChannels1D {
  std::vector<ControlPoint> color;
  std::vector<ControlPoint> opacity;
  std::vector<ControlPoint> indirect;
  std::vector<ControlPoint> shading;

  std::vector<ControlPoint>& points(Channel c);
  const std::vector<ControlPoint>& points(Channel c) const;
  bool operator==(const TfChannels1D&) const = default;
};

Rgb channel_default(Channel channel);

// The channel's value at s (s clamped to [0, 1]).
Rgb evaluate(const std::vector<ControlPoint>& points, Channel channel, double s);

// Evaluates a channel at n sorted positions s_i = i / (n - 1) in one pass (out.size() == n).
void evaluate_grid(const std::vector<ControlPoint>& points, Channel channel, std::vector<Rgb>& out, std::size_t n);

// The points of a scalar channel (opacity, indirect, shading) that had none when `point` is added
// to it: `point` between end points at s = 0 and s = 1 holding the channel's default, as ParaView's
// editor starts with its two end points, so that one point is a peak, not a constant over the whole
// range. (An end point is left out where `point` itself sits at that end.) Colour channels: {point}.
std::vector<ControlPoint> first_points(Channel channel, const ControlPoint& point);

// Where a point at s goes to keep the channel sorted: after the points at the same s.
std::size_t sorted_insert_index(const std::vector<ControlPoint>& points, double s);

// The point brought into range: s and value clamped to [0, 1], scalar channels canonical.
// Throws std::invalid_argument when a number is not finite.
ControlPoint sanitized(const ControlPoint& point, Channel channel);

// "" when the channel is sorted and every point is finite and in range, else what is wrong.
std::string channel_problem(const std::vector<ControlPoint>& points, Channel channel);

}  // namespace tfwb
