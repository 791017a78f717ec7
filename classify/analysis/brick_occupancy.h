#pragma once
// The data side of empty-space skipping (docs/speed.md): the volume cut into bricks of
// brick_voxels^3 voxels, each with the range of s (and g) that sampling anywhere inside the brick
// can return, and the bricks a TF leaves visible: those where its opacity is non-zero somewhere
// over that range. Ranges are computed once per volume; visibility per TF, in time linear in the
// table and brick counts (prefix sums over the table's non-zero entries).
#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "classify/tf/tf_table.h"
#include "classify/volume.h"

namespace tfwb {

struct BrickRanges {
  Dims volume_dims{};
  std::size_t brick_voxels = 16;
  Dims bricks{};                    // bricks per axis (the last ones may be partial)
  // How many voxels past its own on every side (clamped at the faces) each brick's s range
  // covers: 1 for trilinear sampling, 2 for the cubic filters' 4 x 4 x 4 taps.
  std::size_t halo_voxels = 1;
  std::vector<float> s_min, s_max;  // per brick, x fastest
  std::vector<float> g_min, g_max;  // per brick; empty until add_gradient_ranges

  std::size_t brick_count() const { return bricks[0] * bricks[1] * bricks[2]; }
  std::size_t brick_index(std::size_t bx, std::size_t by, std::size_t bz) const {
    return bx + bricks[0] * (by + bricks[1] * bz);
  }
  // The brick's voxels, [first, last) per axis.
  std::array<std::size_t, 3> first_voxel(std::size_t bx, std::size_t by, std::size_t bz) const;
  std::array<std::size_t, 3> end_voxel(std::size_t bx, std::size_t by, std::size_t bz) const;
};

// Ranges of s (x fastest, one value per voxel) over each brick's voxels and `halo_voxels` more on
// every side, clamped at the volume's faces. With the voxel coordinate u (centres at whole u) a
// brick of voxels [first, end) spans u in [first - 1/2, end - 1/2] (the outer ones reaching the
// box faces), so i = floor(u) runs over first - 1 .. end - 1: trilinear sampling reads voxels
// i, i + 1, within a halo of 1; a cubic's taps i - 1 .. i + 2 are within a halo of 2.
// Throws std::invalid_argument when the sizes disagree or brick_voxels is 0.
BrickRanges brick_ranges(const Dims& dims, std::span<const float> s, std::size_t brick_voxels = 16,
                         std::size_t halo_voxels = 1);
// The same from a reader of the values (x fastest): read(first, count, out) writes values first
// .. first + count - 1 to out. It is asked for one layer of bricks at a time (brick_voxels + 2
// halo_voxels slices), from several threads at once, so no full-size copy of the values is made.
using ValueReader = std::function<void(std::size_t first, std::size_t count, float* out)>;
BrickRanges brick_ranges(const Dims& dims, const ValueReader& read, std::size_t brick_voxels = 16,
                         std::size_t halo_voxels = 1);

// Adds the ranges of g, component 3 of each texel (as the renderer's gradient texture holds it),
// over the bricks grown by 1 voxel: what trilinear sampling of the texture reads.
void add_gradient_ranges(BrickRanges& ranges, std::span<const std::array<float, 4>> texels);
// The same from 16-bit snorm texels (g = k / 32767 for the stored k of component 3).
void add_gradient_ranges(BrickRanges& ranges, std::span<const std::array<std::int16_t, 4>> snorm_texels);

// Ranges of values that arrive slab by slab, as a texture is filled (each slice once, in any
// order): per slice, the range of each column of bricks over its footprint grown by h voxels in
// x and y, for every halo h from 1 to max_halo_voxels (2: the ring of the second costs about a
// quarter more reads); the ranges of a brick are then those of its layer's slices and h more on
// either side, exactly what brick_ranges finds in one pass. 8 bytes per slice, column and halo.
class SlabRanges {
 public:
  SlabRanges(const Dims& dims, std::size_t brick_voxels = 16, std::size_t max_halo_voxels = 1);
  // Slices z0 .. z0 + n - 1 of the values, x fastest; slices in parallel.
  void add(std::size_t z0, std::size_t n, std::span<const float> values);
  // Per brick (x fastest) of a BrickRanges of the same dims and brick size, over the bricks
  // grown by halo_voxels (<= max_halo_voxels, else std::invalid_argument).
  void finish(std::vector<float>& lo, std::vector<float>& hi, std::size_t halo_voxels = 1) const;
  const Dims& dims() const { return dims_; }
  std::size_t brick_voxels() const { return brick_voxels_; }
  std::size_t max_halo_voxels() const { return max_halo_; }

 private:
  Dims dims_{};
  std::size_t brick_voxels_ = 16;
  std::size_t max_halo_ = 1;
  Dims bricks_{};
  // per halo h, slice z and column c = bx + bricks x by, at ((h - 1) dims z + z) * columns + c
  std::vector<float> lo_, hi_;
};

// The s ranges gathered slab by slab (every slice added once): brick_ranges' of the same values
// and halo.
BrickRanges brick_ranges(const SlabRanges& s, std::size_t halo_voxels = 1);

// g_min / g_max of `ranges` from `g`, gathered as a trilinearly sampled texture (the gradients',
// a multivariate TF's y) was filled: over the bricks grown by 1 voxel, whatever the halo of
// `ranges`' s. Throws std::invalid_argument when the dims or brick sizes differ.
void add_gradient_ranges(BrickRanges& ranges, const SlabRanges& g);

struct OccupancyOptions {
  // Each range widened by this much to either side: a table sampled with linear filtering
  // between its own nodes (pre-integration's, when they are coarser than the TF's) reads entries
  // up to one node away.
  double s_margin = 0.0;
  double g_margin = 0.0;
  // Take each brick's g range over its 3x3x3 neighbourhood of bricks: a pre-integrated slab uses
  // the mean g of its two ends, which may lie in neighbouring bricks.
  bool g_from_neighbours = false;
};

// Where a TF's opacity is non-zero, node by node: all that the bricks' visibility depends on
// (a TF edit that keeps it leaves the visible bricks as they are).
struct OpacityMask {
  std::size_t value_bins = 0;
  std::size_t gradient_bins = 1;      // 1 for a 1D TF
  std::vector<std::uint8_t> nonzero;  // value_bins * gradient_bins, value fastest
  bool operator==(const OpacityMask&) const = default;
};
OpacityMask opacity_mask(const TfTable1D& tf);
OpacityMask opacity_mask(const TfTable2D& tf);

// 1 for each brick where the TF's opacity (linear between its nodes) is non-zero somewhere over
// the brick's s range (and g range, for a 2D TF; that needs add_gradient_ranges first, else
// std::invalid_argument). Conservative: a brick marked 0 contributes nothing to any image.
std::vector<std::uint8_t> visible_bricks(const BrickRanges& ranges, const OpacityMask& mask, const OccupancyOptions& options = {});
inline std::vector<std::uint8_t> visible_bricks(const BrickRanges& ranges, const TfTable1D& tf, const OccupancyOptions& options = {}) {
  return visible_bricks(ranges, opacity_mask(tf), options);
}
inline std::vector<std::uint8_t> visible_bricks(const BrickRanges& ranges, const TfTable2D& tf, const OccupancyOptions& options = {}) {
  return visible_bricks(ranges, opacity_mask(tf), options);
}

}  // namespace tfwb
