#include "widgets/rasterize.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "classify/tf/tf_builders.h"
#include "widgets/widget_math.h"

namespace tfwb {
namespace {


void check_size(std::size_t n, const char* what) {
  if (n < kMinTableSize || n > kMaxTableSize)
    throw std::invalid_argument(std::string("TF table ") + what + " must be in [2, 4096], got " + std::to_string(n));
}

// Running sums of the combination rule (rasterize.h) for one table entry. Double precision, so
// that the result hardly depends on the order the contributors come in.
struct Accumulator {
  double transmittance = 1.0;                  // prod (1 - a_k)
  double indirect_transmittance[3] = {1, 1, 1};  // prod (1 - i_k)
  double weight = 0.0;                          // sum a_k
  double weighted_color[3] = {0, 0, 0};        // sum a_k c_k
  double weighted_shading = 0.0;               // sum a_k h_k

  void add(double a, const double ind[3], const Rgb& color, double shading) {
    transmittance *= 1.0 - a;
    for (int c = 0; c < 3; ++c) {
      indirect_transmittance[c] *= 1.0 - ind[c];
      weighted_color[c] += a * color[c];
    }
    weight += a;
    weighted_shading += a * shading;
  }
};

// The 1D channels and 1D widgets per column s_i = i / (n - 1).
struct Columns {
  std::vector<Rgb> color;           // colour channel (also the colour map of use_color_map)
  std::vector<Rgb> fallback_color;  // colour where no contributor has opacity
  std::vector<double> fallback_shading;
  std::vector<Accumulator> acc;     // control points and 1D widgets combined
};

Rgb scaled(const Rgb& c, double f) { return {c[0] * f, c[1] * f, c[2] * f}; }

const Rgb& widget_color(const WidgetStyle& st, const Rgb& color_map_at_s) {
  return st.use_color_map ? color_map_at_s : st.color;
}

inline void add_widget(Accumulator& acc, const WidgetStyle& st, double f, const Rgb& map_color, bool faux) {
  const double a = st.opacity * f;
  const double ind[3] = {st.indirect[0] * f, st.indirect[1] * f, st.indirect[2] * f};
  const Rgb& c = widget_color(st, map_color);
  acc.add(a, ind, faux ? scaled(c, f) : c, st.shading);
}

Columns one_d_columns(const TfDocument& doc, std::size_t n) {
  Columns col;
  std::vector<Rgb> opacity, indirect, shading;
  evaluate_grid(doc.channels.color, Channel::color, col.color, n);
  evaluate_grid(doc.channels.opacity, Channel::opacity, opacity, n);
  evaluate_grid(doc.channels.indirect, Channel::indirect, indirect, n);
  evaluate_grid(doc.channels.shading, Channel::shading, shading, n);
  double max_opacity = 0.0;
  for (const Rgb& a : opacity) max_opacity = std::max(max_opacity, a[0]);

  col.acc.resize(n);
  col.fallback_color.resize(n);
  col.fallback_shading.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = opacity[i][0];
    // Faux shading of the control-point TF: colour * opacity(s) / max opacity.
    const Rgb c = doc.faux_shading ? scaled(col.color[i], max_opacity > 0.0 ? a / max_opacity : 0.0) : col.color[i];
    col.acc[i].add(a, indirect[i].data(), c, shading[i][0]);
    col.fallback_color[i] = c;
    col.fallback_shading[i] = shading[i][0];
  }
  for (const Widget& w : doc.widgets) {
    if (!is_1d(w.shape)) continue;
    const DomainRect r = support(w.shape);
    const double last = static_cast<double>(n - 1);
    const auto i0 = static_cast<std::size_t>(std::floor(r.s_lo * last));
    const auto i1 = std::min(n - 1, static_cast<std::size_t>(std::ceil(r.s_hi * last)));
    for (std::size_t i = i0; i <= i1; ++i) {
      const double f = shape_value(w.shape, static_cast<double>(i) / last, 0.0);
      if (f > 0.0) add_widget(col.acc[i], w.style, f, col.color[i], doc.faux_shading);
    }
  }
  return col;
}

TfSample resolve(const Accumulator& acc, const Rgb& fallback_color, double fallback_shading) {
  TfSample out;
  out.alpha = static_cast<float>(1.0 - acc.transmittance);
  for (int c = 0; c < 3; ++c) out.indirect[c] = static_cast<float>(1.0 - acc.indirect_transmittance[c]);
  if (acc.weight > 0.0) {
    const double inv = 1.0 / acc.weight;
    for (int c = 0; c < 3; ++c) out.color[c] = static_cast<float>(std::min(1.0, acc.weighted_color[c] * inv));
    out.shading = static_cast<float>(std::min(1.0, acc.weighted_shading * inv));
  } else {
    for (int c = 0; c < 3; ++c) out.color[c] = static_cast<float>(fallback_color[c]);
    out.shading = static_cast<float>(fallback_shading);
  }
  return out;
}

struct CellRange {
  std::size_t lo, hi;  // inclusive; empty when lo > hi
};
// The grid nodes i / (n - 1) inside [lo, hi] (rounded outwards: callers evaluate the shape there).
CellRange cells_of(double lo, double hi, std::size_t n) {
  const double last = static_cast<double>(n - 1);
  return {static_cast<std::size_t>(std::max(0.0, std::floor(lo * last))),
          std::min(n - 1, static_cast<std::size_t>(std::max(0.0, std::ceil(hi * last))))};
}

// One 2D widget prepared for row-by-row rasterization: what depends on s alone is tabulated
// per column once, each row then costs a few operations per covered cell.
class RowRasterizer {
 public:
  RowRasterizer(const Widget& w, std::size_t ns, std::size_t ng) : w_(w), ns_(ns) {
    const DomainRect r = support(w.shape);
    ci_ = cells_of(r.s_lo, r.s_hi, ns);
    cj_ = cells_of(r.g_lo, r.g_hi, ng);
    last_s_ = static_cast<double>(ns - 1);
    std::visit(Overloaded{
                   [&](const Box2D& x) { tabulate([&](double s) { return widget_math::soft_interval(s, x.s_lo, x.s_hi, x.softness); }); },
                   [&](const Ramp2D& x) {
                     tabulate([&](double s) {
                       if (s < x.s_lo || s > x.s_hi) return 0.0;
                       if (x.axis == RampAxis::gradient) return 1.0;
                       const double f = widget_math::ramp(s, x.s_lo, x.s_hi);
                       return x.descending ? 1.0 - f : f;
                     });
                   },
                   [](const auto&) {},
               },
               w.shape);
  }

  bool covers_row(std::size_t j) const { return j >= cj_.lo && j <= cj_.hi && ci_.lo <= ci_.hi; }

  // Adds the widget's contribution to row j (at gradient g) of accumulators.
  void add_row(double g, Accumulator* row, const std::vector<Rgb>& map_color, bool faux) const {
    auto add = [&](std::size_t i, double f) {
      if (f > 0.0) add_widget(row[i], w_.style, f, map_color[i], faux);
    };
    std::visit(
        Overloaded{
            [&](const Gaussian2D& x) {
              // Along the row, d2(s) = a (s - s*)^2 + m: evaluate only where d2 <= the cut-off.
              const widget_math::EllipseFrame e = widget_math::ellipse_frame(x);
              const double dg = g - e.sg;
              const double a = e.us * e.us + e.vs * e.vs;
              const double b = (e.us * e.ug + e.vs * e.vg) * dg;
              const double c = (e.ug * e.ug + e.vg * e.vg) * dg * dg;
              const double m = c - b * b / a;
              if (m > widget_math::kGaussianCutoffDistance2) return;
              const double centre = e.cs - b / a, half = std::sqrt((widget_math::kGaussianCutoffDistance2 - m) / a);
              const CellRange r = cells_of(centre - half, centre + half, ns_);
              const std::size_t i0 = std::max(r.lo, ci_.lo), i1 = std::min(r.hi, ci_.hi);
              if (i0 > i1) return;
              // exp(-d2) by recurrence (no exp per cell): with step h, d2 changes by
              // delta_i = a (2 x_i h + h^2) + 2 b h, and delta by 2 a h^2 per step, so
              // E_{i+1} = E_i exp(-delta_i) and exp(-delta_{i+1}) = exp(-delta_i) exp(-2 a h^2).
              // Inside the cut-off E stays in [1e-4, 1], so the products neither under- nor overflow.
              const double h = 1.0 / last_s_;
              double x0 = static_cast<double>(i0) / last_s_ - e.cs;
              double d2 = a * x0 * x0 + 2.0 * b * x0 + c;
              double delta = a * (2.0 * x0 * h + h * h) + 2.0 * b * h;
              const double step2 = 2.0 * a * h * h;
              double value = std::exp(-d2), ratio = std::exp(-delta);
              const double ratio_step = std::exp(-step2);
              for (std::size_t i = i0; i <= i1; ++i) {
                if (d2 <= widget_math::kGaussianCutoffDistance2) add(i, value);
                d2 += delta, delta += step2;
                value *= ratio, ratio *= ratio_step;
              }
            },
            [&](const Triangle2D& x) {
              if (g < x.g_lo || g > x.g_hi) return;
              const double half = 0.5 * x.top_width * g / x.g_hi;
              const CellRange r = cells_of(x.apex_s - half, x.apex_s + half, ns_);
              for (std::size_t i = std::max(r.lo, ci_.lo); i <= std::min(r.hi, ci_.hi); ++i)
                add(i, widget_math::triangle_profile(x, static_cast<double>(i) / last_s_, g));
            },
            [&](const Box2D& x) {
              const double fg = widget_math::soft_interval(g, x.g_lo, x.g_hi, x.softness);
              if (fg > 0.0)
                for (std::size_t i = ci_.lo; i <= ci_.hi; ++i) add(i, per_column_[i - ci_.lo] * fg);
            },
            [&](const Ramp2D& x) {
              if (g < x.g_lo || g > x.g_hi) return;
              double fg = 1.0;
              if (x.axis == RampAxis::gradient) {
                fg = widget_math::ramp(g, x.g_lo, x.g_hi);
                if (x.descending) fg = 1.0 - fg;
              }
              if (fg > 0.0)
                for (std::size_t i = ci_.lo; i <= ci_.hi; ++i) add(i, per_column_[i - ci_.lo] * fg);
            },
            [](const auto&) {},
        },
        w_.shape);
  }

 private:
  template <class F>
  void tabulate(F&& f_of_s) {
    if (ci_.lo > ci_.hi) return;
    per_column_.resize(ci_.hi - ci_.lo + 1);
    for (std::size_t i = ci_.lo; i <= ci_.hi; ++i) per_column_[i - ci_.lo] = f_of_s(static_cast<double>(i) / last_s_);
  }

  const Widget& w_;
  std::size_t ns_;
  double last_s_ = 1.0;
  CellRange ci_{1, 0}, cj_{1, 0};
  std::vector<double> per_column_;
};

// The paint layer's contribution to row j.
void add_paint_row(Accumulator* row, std::size_t ns, std::size_t j, std::size_t ng, const PaintLayer& paint,
                   float max_alpha, bool faux) {
  const bool same_grid = paint.width == ns && paint.height == ng;
  const double g = static_cast<double>(j) / static_cast<double>(ng - 1);
  for (std::size_t i = 0; i < ns; ++i) {
    const PaintCell c =
        same_grid ? paint.at(i, j) : sample(paint, static_cast<double>(i) / static_cast<double>(ns - 1), g);
    if (c.alpha <= 0.f && c.indirect[0] <= 0.f && c.indirect[1] <= 0.f && c.indirect[2] <= 0.f) continue;
    const double ind[3] = {c.indirect[0], c.indirect[1], c.indirect[2]};
    Rgb color{c.color[0], c.color[1], c.color[2]};
    if (faux) color = scaled(color, max_alpha > 0.f ? c.alpha / max_alpha : 0.0);
    row[i].add(c.alpha, ind, color, c.shading);
  }
}

}  // namespace

TfTable1D rasterize_1d(const TfDocument& doc, std::size_t entries, double l0) {
  check_size(entries, "size");
  const Columns col = one_d_columns(doc, entries);
  TfTable1D table;
  table.l0 = l0;
  table.entries.resize(entries);
  for (std::size_t i = 0; i < entries; ++i)
    table.entries[i] = resolve(col.acc[i], col.fallback_color[i], col.fallback_shading[i]);
  return table;
}

TfTable2D rasterize_2d(const TfDocument& doc, std::size_t ns, std::size_t ng, double l0) {
  check_size(ns, "value bins");
  check_size(ng, "gradient bins");
  const Columns col = one_d_columns(doc, ns);
  std::vector<RowRasterizer> widgets;
  for (const Widget& w : doc.widgets)
    if (!is_1d(w.shape)) widgets.emplace_back(w, ns, ng);
  float max_paint_alpha = 0.f;
  for (const PaintCell& c : doc.paint.cells) max_paint_alpha = std::max(max_paint_alpha, c.alpha);

  TfTable2D table;
  table.value_bins = ns;
  table.gradient_bins = ng;
  table.l0 = l0;
  table.entries.resize(ns * ng);
  // Row by row: one row of accumulators stays in cache.
  std::vector<Accumulator> row(ns);
  for (std::size_t j = 0; j < ng; ++j) {
    const double g = static_cast<double>(j) / static_cast<double>(ng - 1);
    std::copy(col.acc.begin(), col.acc.end(), row.begin());
    for (const RowRasterizer& w : widgets)
      if (w.covers_row(j)) w.add_row(g, row.data(), col.color, doc.faux_shading);
    if (!doc.paint.empty()) add_paint_row(row.data(), ns, j, ng, doc.paint, max_paint_alpha, doc.faux_shading);
    for (std::size_t i = 0; i < ns; ++i)
      table.entries[i + ns * j] = resolve(row[i], col.fallback_color[i], col.fallback_shading[i]);
  }
  return table;
}

bool needs_2d_table(const TfDocument& doc) {
  return !doc.paint.empty() || std::any_of(doc.widgets.begin(), doc.widgets.end(), [](const Widget& w) { return !is_1d(w.shape); });
}

}  // namespace tfwb
