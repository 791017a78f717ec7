// The design gallery's sampling (widgets/gallery_sampling.h): the same seed gives the same TFs,
// and every parameter stays within the documented spread of the start (or the valid range).
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <variant>

#include "widgets/gallery_sampling.h"

using namespace tfwb;

namespace {

TfDocument start_document() {
  TfDocument doc = default_document();
  Widget g1;
  g1.id = 2;
  g1.shape = Gaussian1D{0.3, 0.05};
  g1.style.opacity = 0.4;
  Widget g2;
  g2.id = 3;
  g2.shape = Gaussian2D{0.6, 0.4, 0.08, 0.1, 0.2};
  g2.style.opacity = 0.8;
  Widget tri;
  tri.id = 4;
  tri.shape = Triangle2D{};
  doc.widgets.push_back(g1);
  doc.widgets.push_back(g2);
  doc.widgets.push_back(tri);
  doc.selection = {3};
  return doc;
}

void expect_position(double value, double start, double spread) {
  EXPECT_LE(std::abs(value - std::clamp(start, 0.0, 1.0)), spread + 1e-12) << value << " from " << start;
  EXPECT_GE(value, 0.0);
  EXPECT_LE(value, 1.0);
}

void expect_extent(double value, double start, double octaves) {
  const double lo = std::max(start * std::exp2(-octaves), kMinWidgetExtent), hi = std::min(start * std::exp2(octaves), 2.0);
  EXPECT_GE(value, lo * (1 - 1e-12)) << value << " from " << start;
  EXPECT_LE(value, hi * (1 + 1e-12)) << value << " from " << start;
}

}  // namespace

TEST(GallerySampling, TheSameSeedGivesTheSameTfsAndAnotherSeedOthers) {
  GallerySampling s;
  s.count = 16;
  s.seed = 7;
  const auto a = sample_gallery_tfs(start_document(), s);
  const auto b = sample_gallery_tfs(start_document(), s);
  ASSERT_EQ(a.size(), 16u);
  EXPECT_EQ(a, b);
  s.seed = 8;
  EXPECT_NE(sample_gallery_tfs(start_document(), s), a);
  for (std::size_t i = 1; i < a.size(); ++i) EXPECT_NE(a[i], a[0]) << i;  // each sample its own
  s.mode = GallerySamplingMode::Placements;
  EXPECT_EQ(sample_gallery_tfs(start_document(), s), sample_gallery_tfs(start_document(), s));
}

TEST(GallerySampling, PerturbationsStayWithinTheirRangesAndKeepTheRestOfTheDocument) {
  GallerySampling s;
  s.count = 200;
  const TfDocument start = start_document();
  for (const TfDocument& doc : sample_gallery_tfs(start, s)) {
    ASSERT_EQ(doc.widgets.size(), start.widgets.size());
    EXPECT_EQ(doc.channels, start.channels);
    EXPECT_EQ(doc.render, start.render);
    EXPECT_TRUE(doc.selection.empty());
    EXPECT_EQ(document_problem(doc), "");
    for (std::size_t k = 0; k < doc.widgets.size(); ++k) {
      const Widget& w = doc.widgets[k];
      const Widget& w0 = start.widgets[k];
      EXPECT_EQ(w.id, w0.id);
      EXPECT_EQ(w.shape.index(), w0.shape.index());
      EXPECT_EQ(w.style.color, w0.style.color);
      const double lo = w0.style.opacity * std::exp2(-s.opacity_octaves), hi = std::min(1.0, w0.style.opacity * std::exp2(s.opacity_octaves));
      EXPECT_GE(w.style.opacity, lo * (1 - 1e-12));
      EXPECT_LE(w.style.opacity, hi * (1 + 1e-12));
      if (const auto* g = std::get_if<Gaussian1D>(&w.shape)) {
        const auto& g0 = std::get<Gaussian1D>(w0.shape);
        expect_position(g->center, g0.center, s.position);
        expect_extent(g->radius, g0.radius, s.width_octaves);
      }
      if (const auto* g = std::get_if<Gaussian2D>(&w.shape)) {
        const auto& g0 = std::get<Gaussian2D>(w0.shape);
        expect_position(g->center_s, g0.center_s, s.position);
        expect_position(g->center_g, g0.center_g, s.position);
        expect_extent(g->radius_s, g0.radius_s, s.width_octaves);
        expect_extent(g->radius_g, g0.radius_g, s.width_octaves);
        EXPECT_LE(std::abs(g->rotation_rad - g0.rotation_rad), s.angle_rad + 1e-12);
      }
    }
  }
}

TEST(GallerySampling, PlacementsAreGaussiansAndTrianglesWithinTheirRanges) {
  GallerySampling s;
  s.mode = GallerySamplingMode::Placements;
  s.count = 100;
  const TfDocument start = start_document();
  int gaussians = 0, triangles = 0;
  for (const TfDocument& doc : sample_gallery_tfs(start, s)) {
    EXPECT_EQ(document_problem(doc), "");
    EXPECT_EQ(doc.channels.color, start.channels.color);
    for (const ControlPoint& p : doc.channels.opacity) EXPECT_EQ(p.value[0], 0.0);
    ASSERT_GE(doc.widgets.size(), 1u);
    ASSERT_LE(doc.widgets.size(), 3u);
    for (const Widget& w : doc.widgets) {
      EXPECT_GE(w.style.opacity, 0.3);
      EXPECT_LE(w.style.opacity, 1.0);
      EXPECT_TRUE(w.style.use_color_map);
      if (const auto* g = std::get_if<Gaussian1D>(&w.shape)) {
        ++gaussians;
        EXPECT_GE(g->center, 0.05);
        EXPECT_LE(g->center, 0.95);
        EXPECT_GE(g->radius, 0.01);
        EXPECT_LE(g->radius, 0.08);
      } else if (const auto* t = std::get_if<Triangle2D>(&w.shape)) {
        ++triangles;
        EXPECT_GE(t->apex_s, 0.05);
        EXPECT_LE(t->apex_s, 0.95);
        EXPECT_GE(t->top_width, 0.05);
        EXPECT_LE(t->top_width, 0.4);
        EXPECT_GE(t->g_lo, 0.02);
        EXPECT_LE(t->g_lo, 0.2);
      } else {
        ADD_FAILURE() << "placed a " << shape_name(w.shape);
      }
    }
  }
  EXPECT_GT(gaussians, 20);
  EXPECT_GT(triangles, 20);
}

TEST(GallerySampling, AStartWithoutWidgetsIsSampledByPlacements) {
  TfDocument start = default_document();
  start.widgets.clear();
  GallerySampling s;
  s.count = 5;
  for (const TfDocument& doc : sample_gallery_tfs(start, s)) EXPECT_FALSE(doc.widgets.empty());
}

TEST(GallerySampling, BadOptionsAreRefusedByName) {
  GallerySampling s;
  s.count = 0;
  EXPECT_NE(gallery_sampling_problem(s).find("count"), std::string::npos);
  EXPECT_THROW(sample_gallery_tfs(default_document(), s), std::invalid_argument);
  s.count = 4;
  s.position = std::nan("");
  EXPECT_NE(gallery_sampling_problem(s).find("position"), std::string::npos);
  s.position = 0.1;
  s.max_widgets = 0;
  EXPECT_NE(gallery_sampling_problem(s).find("widgets"), std::string::npos);
}
