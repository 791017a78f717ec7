// Descriptors, k-medoids and classical MDS of the design gallery (scene/gallery_analysis.h).
#include "scene/gallery_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace tfwb {

std::vector<float> image_descriptor(const RgbaImage& image) {
  if (image.width < 1 || image.height < 1) throw std::invalid_argument("an empty image has no descriptor");
  cv::Mat rgb(image.height, image.width, CV_32FC3);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const float* p = image.pixel(x, y);  // premultiplied: over black it is the colour itself
      auto& q = rgb.at<cv::Vec3f>(y, x);
      for (int c = 0; c < 3; ++c) q[c] = std::clamp(p[c], 0.0f, 1.0f);
    }
  cv::Mat small, lab;
  cv::resize(rgb, small, cv::Size(kDescriptorSide, kDescriptorSide), 0.0, 0.0, cv::INTER_AREA);
  cv::cvtColor(small, lab, cv::COLOR_RGB2Lab);
  std::vector<float> d;
  d.reserve(3 * kDescriptorSide * kDescriptorSide);
  for (int y = 0; y < kDescriptorSide; ++y)
    for (int x = 0; x < kDescriptorSide; ++x) {
      const auto& v = lab.at<cv::Vec3f>(y, x);
      d.insert(d.end(), {v[0], v[1], v[2]});
    }
  return d;
}

std::vector<double> distance_matrix(const std::vector<std::vector<float>>& descriptors) {
  const std::size_t n = descriptors.size();
  std::vector<double> d(n * n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      if (descriptors[i].size() != descriptors[j].size())
        throw std::invalid_argument("descriptors of different lengths cannot be compared");
      double sum = 0.0;
      for (std::size_t c = 0; c < descriptors[i].size(); ++c) {
        const double e = static_cast<double>(descriptors[i][c]) - descriptors[j][c];
        sum += e * e;
      }
      d[i * n + j] = d[j * n + i] = std::sqrt(sum);
    }
  return d;
}

namespace {

// Which medoid (position in `medoids`) each point joins: a medoid its own, others the nearest
// (the first on a tie).
std::vector<std::size_t> assign(const std::vector<double>& d, std::size_t n, const std::vector<std::size_t>& medoids) {
  std::vector<std::size_t> cluster(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t m = 0; m < medoids.size(); ++m) {
      if (medoids[m] == i) {
        cluster[i] = m;
        break;
      }
      if (d[i * n + medoids[m]] < best) best = d[i * n + medoids[m]], cluster[i] = m;
    }
  }
  return cluster;
}

std::vector<std::size_t> farthest_point_seeds(const std::vector<double>& d, std::size_t n, std::size_t k) {
  std::vector<double> total(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) total[i] = std::accumulate(d.begin() + i * n, d.begin() + (i + 1) * n, 0.0);
  std::vector<std::size_t> medoids{static_cast<std::size_t>(std::min_element(total.begin(), total.end()) - total.begin())};
  std::vector<double> nearest(d.begin() + medoids[0] * n, d.begin() + (medoids[0] + 1) * n);
  std::vector<bool> taken(n, false);
  taken[medoids[0]] = true;
  while (medoids.size() < k) {
    std::size_t next = n;
    for (std::size_t i = 0; i < n; ++i)
      if (!taken[i] && (next == n || nearest[i] > nearest[next])) next = i;
    medoids.push_back(next);
    taken[next] = true;
    for (std::size_t i = 0; i < n; ++i) nearest[i] = std::min(nearest[i], d[i * n + next]);
  }
  return medoids;
}

}  // namespace

std::vector<std::size_t> k_medoids(const std::vector<double>& d, std::size_t n, std::size_t k) {
  if (k < 1 || k > n) throw std::invalid_argument("k-medoids needs 1 <= K <= the number of images");
  if (d.size() != n * n) throw std::invalid_argument("the distance matrix is not n x n");
  std::vector<std::size_t> medoids = farthest_point_seeds(d, n, k);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const std::vector<std::size_t> cluster = assign(d, n, medoids);
    bool changed = false;
    for (std::size_t m = 0; m < k; ++m) {
      std::size_t best = medoids[m];
      double best_cost = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < n; ++i) {
        if (cluster[i] != m) continue;
        double cost = 0.0;
        for (std::size_t j = 0; j < n; ++j)
          if (cluster[j] == m) cost += d[i * n + j];
        // Keep the current medoid unless another member is strictly better (no cycling on ties).
        if (cost < best_cost - 1e-12 || (i == medoids[m] && cost <= best_cost + 1e-12)) best = i, best_cost = cost;
      }
      if (best != medoids[m]) medoids[m] = best, changed = true;
    }
    if (!changed) break;
  }
  std::sort(medoids.begin(), medoids.end());
  return medoids;
}

std::vector<std::array<double, 2>> classical_mds(const std::vector<double>& d, std::size_t n) {
  if (d.size() != n * n) throw std::invalid_argument("the distance matrix is not n x n");
  std::vector<std::array<double, 2>> points(n, {0.0, 0.0});
  if (n < 2) return points;
  cv::Mat sq(static_cast<int>(n), static_cast<int>(n), CV_64F);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j) sq.at<double>(static_cast<int>(i), static_cast<int>(j)) = d[i * n + j] * d[i * n + j];
  const cv::Mat centring = cv::Mat::eye(sq.size(), CV_64F) - cv::Mat::ones(sq.size(), CV_64F) / static_cast<double>(n);
  const cv::Mat b = -0.5 * centring * sq * centring;
  cv::Mat values, vectors;  // descending eigenvalues, eigenvectors as rows
  cv::eigen(b, values, vectors);
  for (int axis = 0; axis < 2 && axis < static_cast<int>(n); ++axis) {
    const double scale = std::sqrt(std::max(values.at<double>(axis), 0.0));
    int largest = 0;
    for (int i = 1; i < static_cast<int>(n); ++i)
      if (std::abs(vectors.at<double>(axis, i)) > std::abs(vectors.at<double>(axis, largest)) + 1e-12) largest = i;
    const double sign = vectors.at<double>(axis, largest) < 0.0 ? -1.0 : 1.0;
    for (std::size_t i = 0; i < n; ++i) points[i][static_cast<std::size_t>(axis)] = sign * scale * vectors.at<double>(axis, static_cast<int>(i));
  }
  return points;
}

std::vector<double> sub_matrix(const std::vector<double>& d, std::size_t n, const std::vector<std::size_t>& picked) {
  const std::size_t k = picked.size();
  std::vector<double> s(k * k);
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k; ++j) s[i * k + j] = d[picked[i] * n + picked[j]];
  return s;
}

}  // namespace tfwb
