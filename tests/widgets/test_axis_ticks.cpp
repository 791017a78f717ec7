// The editors' axis ticks (widgets/axis_ticks.h): Heckbert's nice numbers, tick values that are
// multiples of a 1-2-5 step inside the range, labels in data units that stay inside the axis
// and never overlap for axes from 60 to 2000 pixels, and the decades of a log count axis.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "widgets/axis_ticks.h"

using namespace tfwb;

namespace {

// The workbench's font: about 7 pixels a character, 13 pixels a line.
double text_width(const std::string& s) { return 7.0 * static_cast<double>(s.size()); }
double text_height(const std::string&) { return 13.0; }

AxisLayout axis(double length_px, double target = 80.0) {
  AxisLayout a;
  a.length_px = length_px;
  a.target_spacing_px = target;
  return a;
}

// 1, 2 or 5 times a power of ten.
bool is_nice(double step) {
  const double power = std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  const double f = step / power;
  return std::abs(f - 1.0) < 1e-9 || std::abs(f - 2.0) < 1e-9 || std::abs(f - 5.0) < 1e-9;
}

void expect_labels_fit(const std::vector<AxisTick>& ticks, const AxisLayout& a) {
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    EXPECT_GE(ticks[i].label_lo, 0.0) << ticks[i].label;
    EXPECT_LE(ticks[i].label_hi, a.length_px + 1e-9) << ticks[i].label;
    if (i > 0) {
      EXPECT_GE(ticks[i].label_lo, ticks[i - 1].label_hi + a.gap_px - 1e-9) << ticks[i].label;
    }
  }
}

}  // namespace

TEST(AxisTicks, NiceNumbersAreHeckbertsOneTwoFiveSteps) {
  EXPECT_DOUBLE_EQ(nice_number(4000.0, false), 5000.0);
  EXPECT_DOUBLE_EQ(nice_number(5000.0 / 4.0, true), 1000.0);
  EXPECT_DOUBLE_EQ(nice_number(0.0173, true), 0.02);
  EXPECT_DOUBLE_EQ(nice_number(0.0173, false), 0.02);
  EXPECT_DOUBLE_EQ(nice_number(3.2, true), 5.0);
  EXPECT_DOUBLE_EQ(nice_number(7.5, true), 10.0);
  EXPECT_DOUBLE_EQ(nice_number(1.2, false), 2.0);
  EXPECT_DOUBLE_EQ(next_nice_step(1.0), 2.0);
  EXPECT_DOUBLE_EQ(next_nice_step(200.0), 500.0);
  EXPECT_DOUBLE_EQ(next_nice_step(0.05), 0.1);
  EXPECT_DOUBLE_EQ(previous_nice_step(10.0), 5.0);
  EXPECT_DOUBLE_EQ(previous_nice_step(5.0), 2.0);
  EXPECT_DOUBLE_EQ(previous_nice_step(0.2), 0.1);
}

TEST(AxisTicks, AHounsfieldWindowGetsRoundHuLabelsInsideTheAxis) {
  // -1000 .. 3000 HU over 530 pixels (the 2D editor at a 1000-pixel window): the step for seven
  // ticks at 80 pixels, nice(4000 / 6) = 500, whose labels fit.
  const AxisLayout a = axis(530.0);
  const std::vector<AxisTick> ticks = linear_ticks(-1000.0, 3000.0, a, text_width);
  std::vector<std::string> labels;
  for (const AxisTick& t : ticks) labels.push_back(t.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"-1000", "-500", "0", "500", "1000", "1500", "2000", "2500", "3000"}));
  for (const AxisTick& t : ticks) EXPECT_NEAR(t.position, (t.value + 1000.0) / 4000.0 * 530.0, 1e-9);
  expect_labels_fit(ticks, a);
  // The end labels are moved inside: -1000 starts at 0, 3000 ends at 530.
  EXPECT_DOUBLE_EQ(ticks.front().label_lo, 0.0);
  EXPECT_DOUBLE_EQ(ticks.back().label_hi, 530.0);
}

TEST(AxisTicks, TickCountsStayWithinBoundsAndLabelsNeverOverlapFromSixtyToTwoThousandPixels) {
  const std::pair<double, double> ranges[] = {{-1000.0, 3000.0}, {0.0, 1.0},    {0.0, 255.0}, {-1024.0, 3071.0},
                                               {0.013, 0.0171},   {0.0, 65535.0}, {-3.5, 2.25}, {1e6, 9e6}};
  for (const auto& [lo, hi] : ranges)
    for (const double length : {60.0, 120.0, 300.0, 530.0, 1000.0, 2000.0}) {
      const AxisLayout a = axis(length);
      const std::vector<AxisTick> ticks = linear_ticks(lo, hi, a, text_width);
      SCOPED_TRACE(std::to_string(lo) + " .. " + std::to_string(hi) + " over " + std::to_string(length) + " px");
      ASSERT_GE(ticks.size(), 1u);
      // At most one tick per (target) 40 pixels, at least two once there are 300 pixels.
      EXPECT_LE(ticks.size(), static_cast<std::size_t>(length / 40.0) + 2);
      if (length >= 300.0) {
        EXPECT_GE(ticks.size(), 2u);
      }
      expect_labels_fit(ticks, a);
      if (ticks.size() >= 2) {
        const double step = ticks[1].value - ticks[0].value;
        EXPECT_TRUE(is_nice(step)) << step;
        for (std::size_t i = 0; i < ticks.size(); ++i) {
          EXPECT_GE(ticks[i].value, lo - 1e-9 * (hi - lo));
          EXPECT_LE(ticks[i].value, hi + 1e-9 * (hi - lo));
          EXPECT_NEAR(std::remainder(ticks[i].value, step), 0.0, 1e-9 * step);
          if (i > 0) {
            EXPECT_NEAR(ticks[i].value - ticks[i - 1].value, step, 1e-9 * step);
          }
        }
      }
    }
}

TEST(AxisTicks, ATickAtTheAxisEndStaysThoughTheRangeEndIsRoundedOff) {
  // A zoomed window's end, -1000 + 0.6 * 2000, computed with a rounding error either way.
  for (const double hi : {std::nextafter(200.0, 0.0), 200.0, std::nextafter(200.0, 1000.0)}) {
    const std::vector<AxisTick> ticks = linear_ticks(-600.0, hi, axis(534.0), text_width);
    ASSERT_FALSE(ticks.empty());
    EXPECT_EQ(ticks.back().label, "200");
    EXPECT_NEAR(ticks.back().label_hi, 534.0, 1e-9);
  }
}

TEST(AxisTicks, LabelsHaveTheDigitsTheStepNeeds) {
  EXPECT_EQ(tick_label(0.25, 0.05), "0.25");
  EXPECT_EQ(tick_label(2.0, 0.5), "2.0");
  EXPECT_EQ(tick_label(1500.0, 500.0), "1500");
  EXPECT_EQ(tick_label(2e6, 1e6), "2e+06");
  EXPECT_EQ(tick_label(0.0005, 0.0001), "5e-04");
  // Zero on a range across it is "0", not "-0" or a tiny rounding residue.
  const std::vector<AxisTick> ticks = linear_ticks(-0.3, 0.3, axis(400.0), text_width);
  bool zero = false;
  for (const AxisTick& t : ticks) zero = zero || t.label == "0.0";
  EXPECT_TRUE(zero);
}

TEST(AxisTicks, AVerticalAxisKeepsItsLabelsInsideTheLabelInterval) {
  AxisLayout a = axis(240.0, 40.0);
  a.label_lo_px = 17.0;  // above the value labels
  a.label_hi_px = 223.0;  // below the title
  const std::vector<AxisTick> ticks = linear_ticks(0.0, 187.5, a, text_height);
  ASSERT_GE(ticks.size(), 3u);
  for (const AxisTick& t : ticks) {
    EXPECT_GE(t.position, 17.0);
    EXPECT_LE(t.position, 223.0);
    EXPECT_GE(t.label_lo, 17.0);
    EXPECT_LE(t.label_hi, 223.0);
  }
}

TEST(AxisTicks, CountAxesAreLogDecadesAtTheHistogramsLog1pHeight) {
  const AxisLayout a = axis(256.0, 40.0);
  const std::vector<AxisTick> ticks = count_decade_ticks(123456.0, a, text_height);
  std::vector<std::string> labels;
  for (const AxisTick& t : ticks) labels.push_back(t.label);
  EXPECT_EQ(labels, (std::vector<std::string>{"1", "10", "100", "1000", "1e4", "1e5"}));
  for (const AxisTick& t : ticks) EXPECT_NEAR(t.position, std::log1p(t.value) / std::log1p(123456.0) * 256.0, 1e-9);
  expect_labels_fit(ticks, a);
  // A short axis thins the decades out (every second, third, ... from 1) until they fit.
  const AxisLayout short_axis = axis(60.0, 40.0);
  const std::vector<AxisTick> few = count_decade_ticks(123456.0, short_axis, text_height);
  ASSERT_GE(few.size(), 2u);
  EXPECT_LT(few.size(), ticks.size());
  EXPECT_EQ(few.front().label, "1");
  expect_labels_fit(few, short_axis);
  EXPECT_TRUE(count_decade_ticks(0.0, a, text_height).empty());
}

TEST(AxisTicks, DegenerateRangesGiveNoTicks) {
  EXPECT_TRUE(linear_ticks(1.0, 1.0, axis(500.0), text_width).empty());
  EXPECT_TRUE(linear_ticks(2.0, 1.0, axis(500.0), text_width).empty());
  EXPECT_TRUE(linear_ticks(0.0, 1.0, axis(0.0), text_width).empty());
  EXPECT_TRUE(linear_ticks(0.0, std::nan(""), axis(500.0), text_width).empty());
}
