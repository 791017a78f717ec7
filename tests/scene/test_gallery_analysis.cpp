// The design gallery's analysis (scene/gallery_analysis.h, scene/gallery_layout.h): k-medoids
// returns K distinct members and keeps an outlier, classical MDS recovers points of known
// distances up to a rigid motion, the layout puts each thumbnail in its own cell.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

#include "scene/gallery.h"
#include "scene/gallery_analysis.h"
#include "scene/gallery_layout.h"

using namespace tfwb;

namespace {

// A disc of colour `rgb` and radius r pixels in the middle of a 32 x 32 image.
RgbaImage disc(float r, Rgbf rgb) {
  RgbaImage image(32, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x)
      if (std::hypot(x - 15.5, y - 15.5) < r) {
        float* p = image.pixel(x, y);
        p[0] = rgb[0], p[1] = rgb[1], p[2] = rgb[2], p[3] = 1.0f;
      }
  return image;
}

std::vector<double> distances_of(const std::vector<std::array<double, 2>>& p) {
  const std::size_t n = p.size();
  std::vector<double> d(n * n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) d[i * n + j] = std::hypot(p[i][0] - p[j][0], p[i][1] - p[j][1]);
  return d;
}

}  // namespace

TEST(GalleryAnalysis, KMedoidsReturnsKDistinctMembers) {
  std::vector<std::array<double, 2>> points;
  for (int i = 0; i < 30; ++i) points.push_back({std::cos(i * 0.7) * (1 + i % 3), std::sin(i * 1.3) * (2 + i % 5)});
  const auto d = distances_of(points);
  for (std::size_t k : {1u, 4u, 9u, 30u}) {
    const auto medoids = k_medoids(d, points.size(), k);
    ASSERT_EQ(medoids.size(), k);
    EXPECT_EQ(std::set<std::size_t>(medoids.begin(), medoids.end()).size(), k);
    for (std::size_t m : medoids) EXPECT_LT(m, points.size());
  }
  EXPECT_THROW(k_medoids(d, points.size(), 0), std::invalid_argument);
  EXPECT_THROW(k_medoids(d, points.size(), 31), std::invalid_argument);
}

TEST(GalleryAnalysis, KMedoidsFindsSeparatedClusters) {
  // Three tight groups far apart: each shows one member.
  std::vector<std::array<double, 2>> points;
  for (int g = 0; g < 3; ++g)
    for (int i = 0; i < 7; ++i) points.push_back({100.0 * g + 0.1 * i, 50.0 * (g % 2) + 0.05 * i * i});
  const auto medoids = k_medoids(distances_of(points), points.size(), 3);
  std::set<std::size_t> groups;
  for (std::size_t m : medoids) groups.insert(m / 7);
  EXPECT_EQ(groups.size(), 3u);
}

TEST(GalleryAnalysis, TheOneDifferentThumbnailIsShown) {
  Gallery gallery;
  for (int i = 0; i < 20; ++i) gallery.thumbnails.push_back(disc(8.0f + 0.05f * static_cast<float>(i), {0.2f, 0.6f, 0.3f}));
  gallery.thumbnails.insert(gallery.thumbnails.begin() + 13, disc(14.0f, {0.9f, 0.1f, 0.7f}));
  for (int k : {2, 3, 5}) {
    choose_and_lay_out(gallery, k);
    ASSERT_EQ(gallery.shown.size(), static_cast<std::size_t>(k));
    EXPECT_NE(std::find(gallery.shown.begin(), gallery.shown.end(), 13u), gallery.shown.end()) << "K " << k;
    EXPECT_EQ(gallery.positions.size(), gallery.shown.size());
    EXPECT_EQ(gallery.layout.cells.size(), gallery.shown.size());
  }
}

TEST(GalleryAnalysis, ClassicalMdsRecoversPlanarPointsUpToARigidMotion) {
  const std::vector<std::array<double, 2>> points = {{0, 0}, {3, 0}, {0, 4}, {5, 5}, {-2, 1}, {1, -3}, {2.5, 2.5}};
  const auto d = distances_of(points);
  const auto recovered = classical_mds(d, points.size());
  ASSERT_EQ(recovered.size(), points.size());
  const auto d2 = distances_of(recovered);
  for (std::size_t i = 0; i < d.size(); ++i) EXPECT_NEAR(d2[i], d[i], 1e-9) << i;
  // Centred at the origin (the rigid motion is a rotation or reflection about the centroid).
  double cx = 0.0, cy = 0.0;
  for (const auto& p : recovered) cx += p[0], cy += p[1];
  EXPECT_NEAR(cx, 0.0, 1e-9);
  EXPECT_NEAR(cy, 0.0, 1e-9);
  // Points on a line: the second axis is empty.
  const auto line = classical_mds(distances_of({{0, 0}, {1, 0}, {4, 0}}), 3);
  for (const auto& p : line) EXPECT_NEAR(p[1], 0.0, 1e-6);
  EXPECT_NEAR(std::abs(line[2][0] - line[0][0]), 4.0, 1e-9);
}

TEST(GalleryAnalysis, DescriptorsAreLabImagesOf16By16) {
  const auto black = image_descriptor(RgbaImage(40, 30));
  ASSERT_EQ(black.size(), 3u * 16u * 16u);
  for (float v : black) EXPECT_NEAR(v, 0.0f, 1e-4f);
  RgbaImage white(16, 16);
  for (float& v : white.pixels) v = 1.0f;
  const auto d = image_descriptor(white);
  EXPECT_NEAR(d[0], 100.0f, 1e-2f);  // L of white
  EXPECT_NEAR(d[1], 0.0f, 1e-2f);
  EXPECT_NEAR(d[2], 0.0f, 1e-2f);
}

TEST(GalleryLayout, EachThumbnailGetsItsOwnCellAndThePictureItsSize) {
  std::vector<std::array<double, 2>> points;
  for (int i = 0; i < 10; ++i) points.push_back({0.01 * i, 0.0});  // nearly one point: cells must still differ
  const GalleryLayout layout = grid_layout(points);
  EXPECT_EQ(layout.cols, 5);  // ceil(sqrt(10)) + 1
  EXPECT_EQ(layout.rows, 3);  // ceil(10 / 5) + 1
  std::set<std::pair<int, int>> cells;
  for (const GridCell& c : layout.cells) {
    EXPECT_GE(c.col, 0);
    EXPECT_LT(c.col, layout.cols);
    EXPECT_GE(c.row, 0);
    EXPECT_LT(c.row, layout.rows);
    cells.insert({c.col, c.row});
  }
  EXPECT_EQ(cells.size(), points.size());
  const std::vector<RgbaImage> thumbnails(10, disc(6.0f, {1.0f, 0.0f, 0.0f}));
  const RgbaImage picture = compose_gallery(thumbnails, layout);
  EXPECT_EQ(picture.width, 5 * (32 + kGalleryGapPx) + kGalleryGapPx);
  EXPECT_EQ(picture.height, 3 * (32 + kGalleryGapPx) + kGalleryGapPx);
  // A thumbnail's centre is its disc's red.
  const GridCell c = layout.cells[4];
  const float* p = picture.pixel(kGalleryGapPx + c.col * (32 + kGalleryGapPx) + 16, kGalleryGapPx + c.row * (32 + kGalleryGapPx) + 16);
  EXPECT_FLOAT_EQ(p[0], 1.0f);
  EXPECT_FLOAT_EQ(p[1], 0.0f);
  EXPECT_FLOAT_EQ(p[3], 1.0f);
  EXPECT_THROW(compose_gallery({}, GalleryLayout{}), std::invalid_argument);
}
