// An editor's view of the TF domain (widgets/domain_view.h): pixel -> (s, g) -> pixel round
// trips under zoom and pan, zooming about a point keeps it under the cursor, and the limits
// (never more than the whole domain, never less than the least span, always inside [0, 1]).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "widgets/domain_view.h"

using namespace tfwb;

TEST(DomainView, PixelToDomainToPixelRoundTripsUnderZoomAndPan) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    DomainView view;
    view.s = zoomed(view.s, unit(rng), 1.0 + 20.0 * unit(rng));
    view.y = panned(zoomed(view.y, unit(rng), 1.0 + 5.0 * unit(rng)), unit(rng) - 0.5);
    const CanvasMap map{{550.0, 19.0, 1000.0, 288.0}, view};
    const double x = 550.0 + 450.0 * unit(rng), y = 19.0 + 269.0 * unit(rng);
    const Vec2 p = map.to_domain(x, y);
    const auto back = map.to_pixel(p);
    EXPECT_NEAR(back[0], x, 1e-9);
    EXPECT_NEAR(back[1], y, 1e-9);
    // And the other way: a domain point inside the view lands inside the box.
    const Vec2 q{view.s.lo + unit(rng) * view.s.span(), view.y.lo + unit(rng) * view.y.span()};
    const auto px = map.to_pixel(q);
    EXPECT_GE(px[0], 550.0 - 1e-9);
    EXPECT_LE(px[0], 1000.0 + 1e-9);
    const Vec2 q2 = map.to_domain(px[0], px[1]);
    EXPECT_NEAR(q2.x, q.x, 1e-12);
    EXPECT_NEAR(q2.y, q.y, 1e-12);
  }
}

TEST(DomainView, TheMapPutsTheViewAcrossTheBoxWithYUp) {
  const CanvasMap map{{100.0, 50.0, 500.0, 250.0}, {{0.25, 0.75}, {0.5, 1.0}}};
  EXPECT_EQ(map.to_pixel({0.25, 0.5}), (std::array<double, 2>{100.0, 250.0}));  // bottom left
  EXPECT_EQ(map.to_pixel({0.75, 1.0}), (std::array<double, 2>{500.0, 50.0}));   // top right
  EXPECT_EQ(map.to_domain(300.0, 150.0), (Vec2{0.5, 0.75}));
  EXPECT_EQ(map.per_pixel(), (Vec2{0.5 / 400.0, 0.5 / 200.0}));
}

TEST(DomainView, ZoomingAboutTheCursorKeepsThePointUnderIt) {
  const PixelBox box{550.0, 19.0, 1000.0, 288.0};
  DomainView view;
  const double x = 700.0, y = 120.0;
  for (const double factor : {1.25, 1.25, 2.0, 1.25 * 1.25 * 1.25, 0.8}) {
    const CanvasMap before{box, view};
    const Vec2 at = before.to_domain(x, y);
    view = {zoomed(view.s, at.x, factor), zoomed(view.y, at.y, factor)};
    const CanvasMap after{box, view};
    const Vec2 still = after.to_domain(x, y);
    EXPECT_NEAR(still.x, at.x, 1e-12);
    EXPECT_NEAR(still.y, at.y, 1e-12);
  }
  EXPECT_NEAR(view.s.span(), 1.0 / (1.25 * 1.25 * 2.0 * 1.25 * 1.25 * 1.25 * 0.8), 1e-12);
}

TEST(DomainView, ZoomAndPanStayInsideTheDomainAndAboveTheLeastSpan) {
  // Zooming out past the whole domain stops at it.
  ViewRange r = zoomed({0.2, 0.4}, 0.3, 0.01);
  EXPECT_EQ(r, (ViewRange{0.0, 1.0}));
  // Zooming out near an end keeps the interval inside [0, 1].
  r = zoomed({0.8, 1.0}, 0.95, 0.5);
  EXPECT_NEAR(r.span(), 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(r.hi, 1.0);
  // Zooming in stops at the least span.
  r = zoomed({0.0, 1.0}, 0.5, 1e6);
  EXPECT_NEAR(r.span(), kMinViewSpan, 1e-15);
  EXPECT_NEAR(0.5 * (r.lo + r.hi), 0.5, 1e-12);
  // Panning stops at the ends and keeps the span.
  r = panned({0.3, 0.5}, 10.0);
  EXPECT_EQ(r, (ViewRange{0.8, 1.0}));
  r = panned({0.3, 0.5}, -10.0);
  EXPECT_EQ(r, (ViewRange{0.0, 0.2}));
  // A full view cannot pan.
  EXPECT_EQ(panned({0.0, 1.0}, 0.3), (ViewRange{0.0, 1.0}));
  // clamped: too small, too large, outside, NaN.
  EXPECT_NEAR(clamped({0.5, 0.5001}).span(), kMinViewSpan, 1e-15);
  EXPECT_EQ(clamped({-1.0, 2.0}), (ViewRange{0.0, 1.0}));
  EXPECT_NEAR(clamped({0.9, 1.2}).lo, 0.7, 1e-12);
  EXPECT_DOUBLE_EQ(clamped({0.9, 1.2}).hi, 1.0);
  EXPECT_DOUBLE_EQ(clamped({-0.1, 0.2}).lo, 0.0);
  EXPECT_NEAR(clamped({-0.1, 0.2}).hi, 0.3, 1e-12);
  // Zoom and pan of a degenerate interval, or by a NaN, give a valid one.
  EXPECT_GE(zoomed({0.5, 0.5}, 0.5, 2.0).span(), kMinViewSpan);
  EXPECT_EQ(zoomed({0.2, 0.4}, std::nan(""), 2.0), (ViewRange{0.2, 0.4}));
  EXPECT_EQ(panned({0.2, 0.4}, std::nan("")), (ViewRange{0.2, 0.4}));
  const ViewRange bad = clamped({std::nan(""), 0.5});
  EXPECT_GE(bad.lo, 0.0);
  EXPECT_LE(bad.hi, 1.0);
  EXPECT_GE(bad.span(), kMinViewSpan);
}
