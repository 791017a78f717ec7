#include "widgets/rasterize.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "classify/tf/tf_builders.h"
#include "widgets/shapes/shape_raster.h"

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
  evaluate_grid(doc.channels.color, Channel::Color, col.color, n);
  evaluate_grid(doc.channels.opacity, Channel::Opacity, opacity, n);
  evaluate_grid(doc.channels.indirect, Channel::Indirect, indirect, n);
  evaluate_grid(doc.channels.shading, Channel::Shading, shading, n);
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

// One 2D widget prepared for row-by-row rasterization: what depends on s alone is tabulated
// per column once (ShapeTraits<T>::prepare_rows), each row then costs a few operations per
// covered cell (ShapeTraits<T>::add_row).
class RowRasterizer {
 public:
  RowRasterizer(const Widget& w, std::size_t ns, std::size_t ng) : w_(w) {
    const DomainRect r = support(w.shape);
    grid_.ns = ns;
    grid_.last_s = static_cast<double>(ns - 1);
    grid_.columns = cells_of(r.s_lo, r.s_hi, ns);
    rows_ = cells_of(r.g_lo, r.g_hi, ng);
    visit_shape(w.shape, [&]<class Tr>(Tr, const auto& x) {
      if constexpr (Tr::dimensions == 2) Tr::prepare_rows(x, grid_);
    });
  }

  bool covers_row(std::size_t j) const { return j >= rows_.lo && j <= rows_.hi && grid_.columns.lo <= grid_.columns.hi; }

  // Adds the widget's contribution to row j (at gradient g) of accumulators.
  void add_row(double g, Accumulator* row, const std::vector<Rgb>& map_color, bool faux) const {
    auto add = [&](std::size_t i, double f) {
      if (f > 0.0) add_widget(row[i], w_.style, f, map_color[i], faux);
    };
    visit_shape(w_.shape, [&]<class Tr>(Tr, const auto& x) {
      if constexpr (Tr::dimensions == 2) Tr::add_row(x, grid_, g, add);
    });
  }

 private:
  const Widget& w_;
  RowGrid grid_;
  CellRange rows_{1, 0};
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
