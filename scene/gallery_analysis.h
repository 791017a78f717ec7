#pragma once
// The design gallery's analysis of its images (Marks et al. 1997): a descriptor per image, the K
// most different images (k-medoids), and their layout by similarity (classical MDS).
//
//   descriptor  the image over black, area-averaged to 16 x 16 pixels and converted to CIE Lab
//               (cv::cvtColor, L in [0, 100]), as one vector of 768 numbers: Euclidean distances
//               between descriptors then follow perceived differences of colour and layout.
//   clusters    k-medoids on the descriptors' distances: the first medoid is the image with the
//               least total distance to all, each next one the image farthest from the medoids
//               so far (so an image unlike all others is always among the first picks), then
//               alternately every image joins its nearest medoid and each cluster's medoid
//               becomes its member of least total distance to the others, until nothing
//               changes. The medoid is the member nearest its cluster's centre in this sense,
//               and what the gallery shows. No random numbers: the same images give the same K.
//   layout      classical MDS (Torgerson): B = -1/2 J D^2 J with J = I - 11^T / n; the points are
//               the two leading eigenvectors of B (cv::eigen) scaled by the square roots of
//               their eigenvalues, which reproduces Euclidean distances exactly (up to a rigid
//               motion) when the points lie in a plane.
#include <array>
#include <cstddef>
#include <vector>

#include "render/image/image.h"

namespace tfwb {

inline constexpr int kDescriptorSide = 16;

std::vector<float> image_descriptor(const RgbaImage& image);

// Symmetric n x n matrix of Euclidean distances, row major.
std::vector<double> distance_matrix(const std::vector<std::vector<float>>& descriptors);

// K distinct indices into the n points of `distances` (n x n): the medoids, in increasing
// index order. Throws std::invalid_argument unless 1 <= k <= n.
std::vector<std::size_t> k_medoids(const std::vector<double>& distances, std::size_t n, std::size_t k);

// n points in the plane whose distances approximate `distances` (n x n). Signs are fixed (each
// axis' largest coordinate in magnitude is positive) so that the layout is deterministic.
std::vector<std::array<double, 2>> classical_mds(const std::vector<double>& distances, std::size_t n);

// The rows and columns of `distances` (n x n) at `picked`.
std::vector<double> sub_matrix(const std::vector<double>& distances, std::size_t n, const std::vector<std::size_t>& picked);

}  // namespace tfwb
