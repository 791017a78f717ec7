// Zoom and pan of an editor's view of the TF domain, and its map to pixels (widgets/domain_view.h).
#include "widgets/domain_view.h"

#include <algorithm>
#include <cmath>

namespace tfwb {

ViewRange clamped(ViewRange range) {
  if (range.lo >= 0.0 && range.hi <= 1.0 && range.span() >= kMinViewSpan) return range;  // as it is, to the bit
  double span = range.span();
  if (!(span >= kMinViewSpan)) span = kMinViewSpan;  // NaN too
  span = std::min(span, 1.0);
  double lo = range.lo;
  if (range.span() < kMinViewSpan || !(range.span() <= 1.0)) lo = 0.5 * (range.lo + range.hi) - 0.5 * span;
  if (!(lo >= 0.0)) lo = 0.0;
  lo = std::min(lo, 1.0 - span);
  return {lo, lo + span};
}

ViewRange zoomed(ViewRange range, double at, double factor) {
  range = clamped(range);
  if (!(factor > 0.0) || !std::isfinite(at)) return range;
  const double span = std::clamp(range.span() / factor, kMinViewSpan, 1.0);
  const double scale = span / range.span();
  const double lo = at - (at - range.lo) * scale;
  ViewRange out{lo, lo + span};
  if (out.lo < 0.0) out = {0.0, span};
  if (out.hi > 1.0) out = {1.0 - span, 1.0};
  return out;
}

ViewRange panned(ViewRange range, double delta) {
  range = clamped(range);
  if (!std::isfinite(delta)) return range;
  const double span = range.span();
  const double lo = std::clamp(range.lo + delta, 0.0, 1.0 - span);
  return {lo, lo + span};
}

std::array<double, 2> CanvasMap::to_pixel(Vec2 p) const {
  return {box.x0 + (p.x - view.s.lo) / view.s.span() * box.width(), box.y1 - (p.y - view.y.lo) / view.y.span() * box.height()};
}

Vec2 CanvasMap::to_domain(double x, double y) const {
  return {view.s.lo + (x - box.x0) / box.width() * view.s.span(), view.y.lo + (box.y1 - y) / box.height() * view.y.span()};
}

Vec2 CanvasMap::per_pixel() const { return {view.s.span() / box.width(), view.y.span() / box.height()}; }

}  // namespace tfwb
