#include "classify/analysis/brick_occupancy.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "classify/parallel.h"

namespace tfwb {

std::array<std::size_t, 3> BrickRanges::first_voxel(std::size_t bx, std::size_t by, std::size_t bz) const {
  return {bx * brick_voxels, by * brick_voxels, bz * brick_voxels};
}

std::array<std::size_t, 3> BrickRanges::end_voxel(std::size_t bx, std::size_t by, std::size_t bz) const {
  const std::array<std::size_t, 3> b{bx, by, bz};
  std::array<std::size_t, 3> end{};
  for (int a = 0; a < 3; ++a) end[a] = std::min((b[a] + 1) * brick_voxels, volume_dims[a]);
  return end;
}

namespace {

// [first - halo, end + halo) clamped to [0, n): a brick's voxels along one axis and the voxels
// `halo` beyond them on either side.
std::pair<std::size_t, std::size_t> grown(std::size_t first, std::size_t end, std::size_t halo, std::size_t n) {
  return {first > halo ? first - halo : 0, std::min(end + halo, n)};
}

// The z range of brick layer bz's voxels grown by the ranges' halo, clamped to the volume.
std::pair<std::size_t, std::size_t> layer_slices(const BrickRanges& r, std::size_t bz) {
  return grown(bz * r.brick_voxels, std::min((bz + 1) * r.brick_voxels, r.volume_dims[2]), r.halo_voxels, r.volume_dims[2]);
}

// Min and max of value(i) (i the voxel's index in the volume) over the voxels of every brick of
// layer bz grown by the ranges' halo, clamped to the volume.
template <class Value>
void layer_min_max(const BrickRanges& r, std::size_t bz, Value value, std::vector<float>& lo, std::vector<float>& hi) {
  const Dims& d = r.volume_dims;
  const auto [z0, z1] = layer_slices(r, bz);
  for (std::size_t by = 0; by < r.bricks[1]; ++by)
    for (std::size_t bx = 0; bx < r.bricks[0]; ++bx) {
      const auto first = r.first_voxel(bx, by, bz), end = r.end_voxel(bx, by, bz);
      const auto [x0, x1] = grown(first[0], end[0], r.halo_voxels, d[0]);
      const auto [y0, y1] = grown(first[1], end[1], r.halo_voxels, d[1]);
      float mn = std::numeric_limits<float>::infinity(), mx = -std::numeric_limits<float>::infinity();
      for (std::size_t z = z0; z < z1; ++z)
        for (std::size_t y = y0; y < y1; ++y) {
          const std::size_t row = d[0] * (y + d[1] * z);
          for (std::size_t x = x0; x < x1; ++x) {
            const float v = value(row + x);
            mn = std::min(mn, v);
            mx = std::max(mx, v);
          }
        }
      lo[r.brick_index(bx, by, bz)] = mn;
      hi[r.brick_index(bx, by, bz)] = mx;
    }
}

// The same for every layer, the layers in parallel (each writes only its own bricks).
template <class Value>
void brick_min_max(const BrickRanges& r, Value value, std::vector<float>& lo, std::vector<float>& hi) {
  lo.assign(r.brick_count(), std::numeric_limits<float>::infinity());
  hi.assign(r.brick_count(), -std::numeric_limits<float>::infinity());
  parallel_for(0, r.bricks[2], [&](std::size_t bz0, std::size_t bz1) {
    for (std::size_t bz = bz0; bz < bz1; ++bz) layer_min_max(r, bz, value, lo, hi);
  });
}

BrickRanges empty_ranges(const Dims& dims, std::size_t brick_voxels, std::size_t halo_voxels) {
  if (brick_voxels == 0) throw std::invalid_argument("brick_ranges: bricks need at least one voxel");
  BrickRanges r;
  r.volume_dims = dims;
  r.brick_voxels = brick_voxels;
  r.halo_voxels = halo_voxels;
  for (int a = 0; a < 3; ++a) r.bricks[a] = (dims[a] + brick_voxels - 1) / brick_voxels;
  return r;
}

// Node index range [first, last] of a table of n nodes at i / (n - 1) whose linear interpolation
// covers [a, b] (clamped to [0, 1]).
std::pair<std::size_t, std::size_t> node_range(double a, double b, std::size_t n) {
  const double scale = static_cast<double>(n - 1);
  const double lo = std::clamp(a, 0.0, 1.0) * scale, hi = std::clamp(b, 0.0, 1.0) * scale;
  // A hair of slack against the float rounding of the ranges and of the GPU's coordinates.
  const auto first = static_cast<std::size_t>(std::max(0.0, std::floor(lo - 1e-4)));
  const auto last = static_cast<std::size_t>(std::min(scale, std::ceil(hi + 1e-4)));
  return {first, last};
}

}  // namespace

BrickRanges brick_ranges(const Dims& dims, std::span<const float> s, std::size_t brick_voxels, std::size_t halo_voxels) {
  BrickRanges r = empty_ranges(dims, brick_voxels, halo_voxels);
  if (s.size() != dims[0] * dims[1] * dims[2] || s.empty())
    throw std::invalid_argument("brick_ranges: the values do not match the volume's dimensions");
  brick_min_max(r, [&](std::size_t i) { return s[i]; }, r.s_min, r.s_max);
  return r;
}

// Min and max per brick of the values `read` gives, one layer of bricks (and its halo on either
// side) at a time, the layers in parallel.
void read_min_max(const BrickRanges& r, const ValueReader& read, std::vector<float>& lo, std::vector<float>& hi) {
  lo.assign(r.brick_count(), 0.f);
  hi.assign(r.brick_count(), 0.f);
  const std::size_t slice = r.volume_dims[0] * r.volume_dims[1];
  parallel_for(0, r.bricks[2], [&](std::size_t bz0, std::size_t bz1) {
    std::vector<float> layer;
    for (std::size_t bz = bz0; bz < bz1; ++bz) {
      const auto [z0, z1] = layer_slices(r, bz);
      layer.resize((z1 - z0) * slice);
      read(z0 * slice, layer.size(), layer.data());
      const std::size_t layer_start = z0 * slice;  // the volume index of layer[0]
      layer_min_max(r, bz, [&](std::size_t i) { return layer[i - layer_start]; }, lo, hi);
    }
  });
}

BrickRanges brick_ranges(const Dims& dims, const ValueReader& read, std::size_t brick_voxels, std::size_t halo_voxels) {
  BrickRanges r = empty_ranges(dims, brick_voxels, halo_voxels);
  if (dims[0] * dims[1] * dims[2] == 0) throw std::invalid_argument("brick_ranges: the volume has no voxels");
  read_min_max(r, read, r.s_min, r.s_max);
  return r;
}

void add_gradient_ranges(BrickRanges& r, std::span<const std::array<float, 4>> texels) {
  const Dims& d = r.volume_dims;
  if (texels.size() != d[0] * d[1] * d[2])
    throw std::invalid_argument("add_gradient_ranges: the gradients do not match the volume's dimensions");
  brick_min_max(r, [&](std::size_t i) { return texels[i][3]; }, r.g_min, r.g_max);
}

void add_gradient_ranges(BrickRanges& r, std::span<const std::array<std::int16_t, 4>> snorm_texels) {
  const Dims& d = r.volume_dims;
  if (snorm_texels.size() != d[0] * d[1] * d[2])
    throw std::invalid_argument("add_gradient_ranges: the gradients do not match the volume's dimensions");
  brick_min_max(r, [&](std::size_t i) { return static_cast<float>(snorm_texels[i][3] * (1.0 / 32767.0)); }, r.g_min,
                r.g_max);
}

SlabRanges::SlabRanges(const Dims& dims, std::size_t brick_voxels, std::size_t max_halo_voxels)
    : dims_(dims), brick_voxels_(brick_voxels), max_halo_(max_halo_voxels) {
  if (brick_voxels == 0) throw std::invalid_argument("SlabRanges: bricks need at least one voxel");
  if (max_halo_voxels < 1 || max_halo_voxels > 2) throw std::invalid_argument("SlabRanges: halos of 1 or 2 voxels");
  for (int a = 0; a < 3; ++a) bricks_[a] = (dims[a] + brick_voxels - 1) / brick_voxels;
  const std::size_t entries = max_halo_ * dims[2] * bricks_[0] * bricks_[1];
  lo_.assign(entries, std::numeric_limits<float>::infinity());
  hi_.assign(entries, -std::numeric_limits<float>::infinity());
}

namespace {

// Widens [mn, mx] from the values of slice `v` (nx per row) over [x0, x1) x [y0, y1) to those over
// the box around it, [x0 - 1, x1 + 1) x [y0 - 1, y1 + 1) clamped to nx x ny: only its ring is read.
void add_ring(const float* v, std::size_t nx, std::size_t ny, std::array<std::size_t, 4>& box, float& mn, float& mx) {
  auto [x0, x1, y0, y1] = box;
  const auto take = [&](std::size_t x, std::size_t y) {
    mn = std::min(mn, v[x + nx * y]);
    mx = std::max(mx, v[x + nx * y]);
  };
  const std::size_t gx0 = x0 > 0 ? x0 - 1 : 0, gx1 = std::min(x1 + 1, nx);
  const std::size_t gy0 = y0 > 0 ? y0 - 1 : 0, gy1 = std::min(y1 + 1, ny);
  for (std::size_t y = y0; y < y1; ++y) {
    if (gx0 < x0) take(gx0, y);
    if (gx1 > x1) take(x1, y);
  }
  for (std::size_t x = gx0; x < gx1; ++x) {
    if (gy0 < y0) take(x, gy0);
    if (gy1 > y1) take(x, y1);
  }
  box = {gx0, gx1, gy0, gy1};
}

}  // namespace

void SlabRanges::add(std::size_t z0, std::size_t n, std::span<const float> values) {
  const std::size_t nx = dims_[0], ny = dims_[1], slice = nx * ny, columns = bricks_[0] * bricks_[1];
  if (z0 + n > dims_[2] || values.size() != n * slice)
    throw std::invalid_argument("SlabRanges::add: the slab does not fit the volume");
  parallel_for(0, n, [&](std::size_t k0, std::size_t k1) {
    for (std::size_t k = k0; k < k1; ++k) {
      const float* v = values.data() + k * slice;
      for (std::size_t by = 0; by < bricks_[1]; ++by)
        for (std::size_t bx = 0; bx < bricks_[0]; ++bx) {
          const auto [x0, x1] = grown(bx * brick_voxels_, std::min((bx + 1) * brick_voxels_, nx), 1, nx);
          const auto [y0, y1] = grown(by * brick_voxels_, std::min((by + 1) * brick_voxels_, ny), 1, ny);
          float mn = std::numeric_limits<float>::infinity(), mx = -std::numeric_limits<float>::infinity();
          for (std::size_t y = y0; y < y1; ++y)
            for (std::size_t x = x0; x < x1; ++x) {
              mn = std::min(mn, v[x + nx * y]);
              mx = std::max(mx, v[x + nx * y]);
            }
          std::array<std::size_t, 4> box{x0, x1, y0, y1};
          for (std::size_t h = 1; h <= max_halo_; ++h) {
            if (h > 1) add_ring(v, nx, ny, box, mn, mx);  // the footprint grown by one voxel more
            const std::size_t at = ((h - 1) * dims_[2] + z0 + k) * columns + bx + bricks_[0] * by;
            lo_[at] = mn;
            hi_[at] = mx;
          }
        }
    }
  });
}

void SlabRanges::finish(std::vector<float>& lo, std::vector<float>& hi, std::size_t halo_voxels) const {
  if (halo_voxels < 1 || halo_voxels > max_halo_)
    throw std::invalid_argument("SlabRanges::finish: the halo was not gathered");
  const std::size_t columns = bricks_[0] * bricks_[1];
  const std::size_t base = (halo_voxels - 1) * dims_[2] * columns;
  lo.assign(columns * bricks_[2], std::numeric_limits<float>::infinity());
  hi.assign(columns * bricks_[2], -std::numeric_limits<float>::infinity());
  for (std::size_t bz = 0; bz < bricks_[2]; ++bz) {
    const auto [z0, z1] = grown(bz * brick_voxels_, std::min((bz + 1) * brick_voxels_, dims_[2]), halo_voxels, dims_[2]);
    for (std::size_t z = z0; z < z1; ++z)
      for (std::size_t c = 0; c < columns; ++c) {
        lo[bz * columns + c] = std::min(lo[bz * columns + c], lo_[base + z * columns + c]);
        hi[bz * columns + c] = std::max(hi[bz * columns + c], hi_[base + z * columns + c]);
      }
  }
}

BrickRanges brick_ranges(const SlabRanges& s, std::size_t halo_voxels) {
  BrickRanges r = empty_ranges(s.dims(), s.brick_voxels(), halo_voxels);
  s.finish(r.s_min, r.s_max, halo_voxels);
  return r;
}

void add_gradient_ranges(BrickRanges& r, const SlabRanges& g) {
  if (g.dims() != r.volume_dims || g.brick_voxels() != r.brick_voxels)
    throw std::invalid_argument("add_gradient_ranges: the slab ranges are of another volume or brick size");
  g.finish(r.g_min, r.g_max);
}

OpacityMask opacity_mask(const TfTable1D& tf) {
  if (tf.size() < 2) throw std::invalid_argument("opacity_mask: a 1D TF needs at least 2 entries");
  OpacityMask mask{.value_bins = tf.size(), .gradient_bins = 1, .nonzero = {}};
  mask.nonzero.reserve(tf.size());
  for (const TfSample& e : tf.entries) mask.nonzero.push_back(e.alpha > 0.f);
  return mask;
}

OpacityMask opacity_mask(const TfTable2D& tf) {
  if (tf.value_bins < 2 || tf.gradient_bins < 2 || tf.entries.size() != tf.value_bins * tf.gradient_bins)
    throw std::invalid_argument("opacity_mask: a 2D TF needs at least 2 x 2 entries");
  OpacityMask mask{.value_bins = tf.value_bins, .gradient_bins = tf.gradient_bins, .nonzero = {}};
  mask.nonzero.reserve(tf.entries.size());
  for (const TfSample& e : tf.entries) mask.nonzero.push_back(e.alpha > 0.f);
  return mask;
}

std::vector<std::uint8_t> visible_bricks(const BrickRanges& r, const OpacityMask& mask, const OccupancyOptions& options) {
  const std::size_t ns = mask.value_bins, ng = mask.gradient_bins;
  const bool two_d = ng > 1;
  if (ns < 2 || ng < 1 || mask.nonzero.size() != ns * ng)
    throw std::invalid_argument("visible_bricks: the opacity mask needs value_bins * gradient_bins entries");
  if (two_d && r.g_min.size() != r.brick_count())
    throw std::invalid_argument("visible_bricks: a 2D TF needs the bricks' gradient ranges (add_gradient_ranges)");
  // Summed-area table of the non-zero nodes: sat[i + (ns + 1) j] counts those below (i, j); a
  // 1D TF is one row of it.
  std::vector<std::size_t> sat((ns + 1) * (ng + 1), 0);
  for (std::size_t j = 0; j < ng; ++j)
    for (std::size_t i = 0; i < ns; ++i)
      sat[(i + 1) + (ns + 1) * (j + 1)] = mask.nonzero[i + ns * j] + sat[i + (ns + 1) * (j + 1)] +
                                          sat[(i + 1) + (ns + 1) * j] - sat[i + (ns + 1) * j];
  auto count = [&](std::size_t i0, std::size_t i1, std::size_t j0, std::size_t j1) {  // inclusive ranges
    return sat[(i1 + 1) + (ns + 1) * (j1 + 1)] - sat[i0 + (ns + 1) * (j1 + 1)] - sat[(i1 + 1) + (ns + 1) * j0] +
           sat[i0 + (ns + 1) * j0];
  };
  std::vector<float> g_lo = r.g_min, g_hi = r.g_max;
  if (two_d && options.g_from_neighbours) {
    const Dims& nb = r.bricks;
    for (std::size_t bz = 0; bz < nb[2]; ++bz)
      for (std::size_t by = 0; by < nb[1]; ++by)
        for (std::size_t bx = 0; bx < nb[0]; ++bx) {
          const std::size_t b = r.brick_index(bx, by, bz);
          for (std::size_t z = bz > 0 ? bz - 1 : 0; z <= std::min(bz + 1, nb[2] - 1); ++z)
            for (std::size_t y = by > 0 ? by - 1 : 0; y <= std::min(by + 1, nb[1] - 1); ++y)
              for (std::size_t x = bx > 0 ? bx - 1 : 0; x <= std::min(bx + 1, nb[0] - 1); ++x) {
                g_lo[b] = std::min(g_lo[b], r.g_min[r.brick_index(x, y, z)]);
                g_hi[b] = std::max(g_hi[b], r.g_max[r.brick_index(x, y, z)]);
              }
        }
  }
  std::vector<std::uint8_t> visible(r.brick_count(), 0);
  for (std::size_t b = 0; b < visible.size(); ++b) {
    const auto [i0, i1] = node_range(r.s_min[b] - options.s_margin, r.s_max[b] + options.s_margin, ns);
    const auto [j0, j1] = two_d ? node_range(g_lo[b] - options.g_margin, g_hi[b] + options.g_margin, ng)
                                : std::pair<std::size_t, std::size_t>{0, 0};
    visible[b] = count(i0, i1, j0, j1) > 0;
  }
  return visible;
}

}  // namespace tfwb
