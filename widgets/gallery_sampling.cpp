// Sampling a design gallery's TFs around a start (widgets/gallery_sampling.h).
#include "widgets/gallery_sampling.h"

#include <cmath>
#include <stdexcept>

#include "widgets/control_points.h"

namespace tfwb {
namespace {

// Uniform in [0, 1) from the top 53 bits: the same numbers on every standard library.
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
double uniform(std::mt19937_64& rng, double lo, double hi) { return lo + (hi - lo) * uniform(rng); }

// Moves each numeric field by its kind: positions add, extents scale, angles add.
struct PerturbFields {
  const GallerySampling& sampling;
  std::mt19937_64& rng;
  void number(const char*, const char*, double& value, const FieldRange& range) {
    if (!std::isfinite(range.lo) || !std::isfinite(range.hi)) {
      value += uniform(rng, -sampling.angle_rad, sampling.angle_rad);
    } else if (range.lo >= 0.0 && range.hi <= 1.0) {
      value += uniform(rng, -sampling.position, sampling.position);
    } else {
      value *= std::exp2(uniform(rng, -sampling.width_octaves, sampling.width_octaves));
    }
  }
  void flag(const char*, const char*, bool&) {}
  template <class E, std::size_t N>
  void choice(const char*, const char*, E&, const std::array<const char*, N>&) {}
};

Widget placed_widget(WidgetId id, std::mt19937_64& rng) {
  Widget w;
  w.id = id;
  if (uniform(rng) < 0.5) {
    w.shape = Gaussian1D{uniform(rng, 0.05, 0.95), uniform(rng, 0.01, 0.08)};
  } else {
    Triangle2D t;
    t.apex_s = uniform(rng, 0.05, 0.95);
    t.top_width = uniform(rng, 0.05, 0.4);
    t.g_lo = uniform(rng, 0.02, 0.2);
    t.g_hi = 1.0;
    w.shape = t;
  }
  w.style.opacity = uniform(rng, 0.3, 1.0);
  const double ind = 0.5 * w.style.opacity;
  w.style.indirect = {ind, ind, ind};
  w.style.shading = 1.0;
  w.style.use_color_map = true;
  return sanitized(w);
}

TfDocument placements(const TfDocument& start, const GallerySampling& sampling, std::mt19937_64& rng) {
  TfDocument doc = start;
  doc.widgets.clear();
  doc.paint = PaintLayer{};
  doc.channels.opacity = {{0.0, {0.0, 0.0, 0.0}}, {1.0, {0.0, 0.0, 0.0}}};
  const int n = 1 + static_cast<int>(uniform(rng) * sampling.max_widgets);
  for (int k = 0; k < n; ++k) doc.widgets.push_back(placed_widget(static_cast<WidgetId>(k + 1), rng));
  return doc;
}

}  // namespace

std::string gallery_sampling_problem(const GallerySampling& s) {
  if (s.count < 1 || s.count > 4096) return "the gallery's count must be in 1..4096, got " + std::to_string(s.count);
  const auto bad = [](double v) { return !std::isfinite(v) || v < 0.0; };
  if (bad(s.position)) return "the gallery's position spread must be a finite number >= 0";
  if (bad(s.width_octaves)) return "the gallery's width spread must be a finite number >= 0";
  if (bad(s.angle_rad)) return "the gallery's angle spread must be a finite number >= 0";
  if (bad(s.opacity_octaves)) return "the gallery's opacity spread must be a finite number >= 0";
  if (s.max_widgets < 1 || s.max_widgets > 16)
    return "the gallery's widgets per placement must be in 1..16, got " + std::to_string(s.max_widgets);
  return {};
}

Widget perturbed_widget(const Widget& widget, const GallerySampling& sampling, std::mt19937_64& rng) {
  Widget w = widget;
  PerturbFields perturb{sampling, rng};
  visit_fields(w.shape, perturb);
  w.style.opacity *= std::exp2(uniform(rng, -sampling.opacity_octaves, sampling.opacity_octaves));
  w.style.opacity = std::min(w.style.opacity, 1.0);
  return sanitized(w);
}

std::vector<TfDocument> sample_gallery_tfs(const TfDocument& start, const GallerySampling& sampling) {
  if (const std::string problem = gallery_sampling_problem(sampling); !problem.empty())
    throw std::invalid_argument(problem);
  TfDocument base = start;
  base.selection.clear();
  base.revision = 0;
  const bool place = sampling.mode == GallerySamplingMode::Placements || base.widgets.empty();
  std::mt19937_64 rng(sampling.seed);
  std::vector<TfDocument> docs;
  docs.reserve(static_cast<std::size_t>(sampling.count));
  for (int i = 0; i < sampling.count; ++i) {
    if (place) {
      docs.push_back(placements(base, sampling, rng));
      continue;
    }
    TfDocument doc = base;
    for (Widget& w : doc.widgets) w = perturbed_widget(w, sampling, rng);
    docs.push_back(std::move(doc));
  }
  return docs;
}

}  // namespace tfwb
