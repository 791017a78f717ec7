// The 1D control points: a scalar channel's first point comes with end points.
#include <gtest/gtest.h>

#include <vector>

#include "widgets/control_points.h"

using namespace tfwb;

TEST(ControlPoints, TheFirstPointOfAScalarChannelComesWithEndPointsSoItIsAPeakNotAConstant) {
  const std::vector<ControlPoint> first = first_points(Channel::Opacity, {0.4, {0.8, 0.8, 0.8}});
  ASSERT_EQ(first.size(), 3u);
  EXPECT_EQ(first[0], (ControlPoint{0.0, {0.0, 0.0, 0.0}}));
  EXPECT_EQ(first[1], (ControlPoint{0.4, {0.8, 0.8, 0.8}}));
  EXPECT_EQ(first[2], (ControlPoint{1.0, {0.0, 0.0, 0.0}}));
  EXPECT_DOUBLE_EQ(evaluate(first, Channel::Opacity, 0.4)[0], 0.8);
  EXPECT_DOUBLE_EQ(evaluate(first, Channel::Opacity, 0.9)[0], 0.8 * (1.0 - 0.9) / 0.6);
  EXPECT_DOUBLE_EQ(evaluate(first, Channel::Opacity, 0.0)[0], 0.0);
  // At an end, that end is the point itself; shading's end points hold its default, 1.
  EXPECT_EQ(first_points(Channel::Opacity, {0.0, {1, 1, 1}}).size(), 2u);
  EXPECT_EQ(first_points(Channel::Shading, {0.5, {0.2, 0.2, 0.2}})[0].value, (Rgb{1.0, 1.0, 1.0}));
  // A colour point alone is a colour everywhere, as in ParaView.
  EXPECT_EQ(first_points(Channel::Color, {0.5, {1, 0, 0}}).size(), 1u);
}
