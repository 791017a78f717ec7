#include "widgets/boundary_edit.h"

#include <algorithm>
#include <stdexcept>

namespace tfwb {

PaintLayer boundary_paint_layer(const std::vector<float>& alpha, std::size_t width, std::size_t height,
                                const TfChannels1D& channels) {
  if (alpha.size() != width * height || width < 2 || height < 2)
    throw std::invalid_argument("boundary opacity does not match the paint layer's size");
  PaintLayer layer;
  layer.width = width;
  layer.height = height;
  layer.cells.resize(width * height);
  std::vector<Rgb> colors;
  evaluate_grid(channels.color, Channel::Color, colors, width);
  for (std::size_t j = 0; j < height; ++j)
    for (std::size_t i = 0; i < width; ++i) {
      PaintCell& c = layer.at(i, j);
      const float a = std::clamp(alpha[i + width * j], 0.0f, 1.0f);
      c.color = {static_cast<float>(colors[i][0]), static_cast<float>(colors[i][1]), static_cast<float>(colors[i][2])};
      c.alpha = a;
      c.indirect = {0.5f * a, 0.5f * a, 0.5f * a};
      c.shading = 1.0f;
    }
  return layer;
}

std::vector<ControlPoint> boundary_opacity_points(const std::vector<float>& alpha) {
  if (alpha.size() < 2) throw std::invalid_argument("boundary opacity needs at least 2 nodes");
  const std::size_t n = alpha.size();
  std::vector<ControlPoint> points;
  for (std::size_t i = 0; i < n; ++i) {
    // A node inside a run of equal values adds nothing to the piecewise-linear function.
    if (i > 0 && i + 1 < n && alpha[i - 1] == alpha[i] && alpha[i + 1] == alpha[i]) continue;
    const double a = std::clamp<double>(alpha[i], 0.0, 1.0);
    points.push_back({static_cast<double>(i) / static_cast<double>(n - 1), {a, a, a}});
  }
  return points;
}

namespace {

const HistogramVolume& histogram_for(const TfDocument& doc, DerivativeAnalysis& analysis) {
  HistogramVolumeParams params;
  params.window = doc.window.value_or(analysis.volume_analysis().default_window());
  params.gradient_bins = std::min(doc.resolution.gradient_bins, kMaxHistogramVolumeBins);
  return analysis.histogram_volume(params);
}

}  // namespace

BoundaryProfile boundary_profile_for(const TfDocument& doc, DerivativeAnalysis& analysis) {
  return boundary_profile(histogram_for(doc, analysis), analysis.volume_analysis().volume().source());
}

BoundaryEdit make_boundary_edit(const TfDocument& doc, DerivativeAnalysis& analysis, const BoundaryEmphasis& emphasis,
                                BoundaryForm form) {
  if (const std::string problem = emphasis_problem(emphasis); !problem.empty()) throw std::invalid_argument(problem);
  const HistogramVolume& histogram = histogram_for(doc, analysis);
  BoundaryEdit result{SetPaintLayer{}, boundary_profile(histogram, analysis.volume_analysis().volume().source()), {}};
  const TableResolution& r = doc.resolution;
  const BoundaryPositions2D positions = boundary_positions_2d(histogram, result.profile);
  result.crossings_2d = boundary_crossings_2d(positions, result.profile);
  if (form == BoundaryForm::OneD) {
    const std::vector<float> alpha = boundary_opacity_1d(result.profile, emphasis, r.entries_1d);
    result.edit = SetChannel{Channel::Opacity, boundary_opacity_points(alpha)};
  } else {
    const std::vector<float> alpha = boundary_opacity_2d(positions, emphasis, r.value_bins, r.gradient_bins);
    result.edit = SetPaintLayer{boundary_paint_layer(alpha, r.value_bins, r.gradient_bins, doc.channels)};
  }
  return result;
}

TfDocument boundary_base_document() {
  TfDocument doc;
  doc.channels.color = default_document().channels.color;
  return doc;
}

TfDocument boundary_document(const BoundaryEdit& edit) {
  TfDocument doc = boundary_base_document();
  doc.window = edit.profile.window;
  apply(doc, edit.edit);
  doc.revision = 0;
  return doc;
}

}  // namespace tfwb
