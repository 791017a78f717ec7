#pragma once
// Empty-space skipping's cache: the volume's brick ranges, where the TF's opacity is non-zero,
// and the visible boxes for the last TF, mode and filter asked for
// (classify/analysis/brick_occupancy.h). The cubic filters' bricks bound what they return
// (classify/analysis/cubic_brick_ranges.h): from their taps' ranges over the bricks grown by 2
// voxels, the voxels' (Catmull-Rom) gathered with the trilinear ones, the B-spline
// coefficients' when those are loaded (only frames of that filter load them).
#include <glm/glm.hpp>

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "classify/analysis/brick_occupancy.h"
#include "render/frame_settings.h"
#include "render/slicer/scene_data.h"
#include "render/slicer/slice_geometry.h"

namespace tfwb {

class SkippingCache {
 public:
  struct Occupancy {
    std::uint64_t tables_version = 0;
    RenderMode mode = RenderMode::Post;
    ReconstructionFilter filter = ReconstructionFilter::Trilinear;
    std::vector<Box> boxes;
    double visible_fraction = 1.0;
  };
  // What the preint table's node spacing widens a brick's range by.
  struct PreintNodes {
    std::size_t size = 0;
    std::size_t gradient_bins = 0;
    bool integrals = false;
  };

  // The brick ranges of the field's samples, gathered slab by slab as its texture was filled
  // (with a halo of 2 as well, for Catmull-Rom: else its frames find no bricks).
  void set_volume(const glm::dvec3& spacing_mm, const SlabRanges& s);
  // The B-spline filter's coefficients, x fastest (as their texture holds them): their ranges over
  // the bricks grown by 2 voxels, taken now (the cache keeps no copy). Kept across set_volume of
  // the same dims, as the renderer keeps the texture.
  void set_bspline_coefficients(const Dims& dims, std::span<const float> coefficients);
  void set_bspline_coefficients(BrickRanges tap_ranges);
  void add_gradients(const Dims& dims, std::span<const std::array<std::int16_t, 4>> snorm_texels);
  // The same from g's ranges gathered slab by slab as the texture was filled.
  void add_gradients(const SlabRanges& g);
  // Shader gradients (render/slicer/scene_data.h): each brick's g bounded from the s ranges of its
  // 3 x 3 x 3 neighbourhood of bricks, g in [0, min(1, (s_max - s_min) |factor|)]: the shader's
  // differences at +-1 voxel of any point of the brick's region read only voxels within two of
  // the brick, and each axis' difference of s is at most that range. Kept across set_volume.
  // A cubic filter's gradients, its derivative scaled by 2 factor, are bounded from its own
  // taps' ranges (cubic_brick_ranges).
  void set_shader_gradients(const ShaderGradients& gradients);
  // A multivariate 2D TF's y (render/slicer/scene_data.h SceneData::y_axis): the bricks' y ranges
  // stand in for their g ranges (a 2D TF's second coordinate) until clear_y_axis, whatever
  // gradients come later. Kept across set_volume of the same dims.
  void set_y_axis(SlabRanges y);
  void clear_y_axis();
  // The bricks' visibility changes only with the TF's mask of non-zero opacity (and the preint
  // table's nodes: tables_changed).
  void set_tf_opacity(OpacityMask mask);
  void tables_changed() { ++tables_version_; }

  // The visible boxes for `mode` and `filter` (cached), or null when they cannot be found (a 2D TF
  // without the bricks' gradient ranges, a cubic filter without its taps' ranges).
  const Occupancy* occupancy_for(RenderMode mode, const PreintNodes& preint,
                                 ReconstructionFilter filter = ReconstructionFilter::Trilinear);

 private:
  std::optional<BrickRanges> bricks_;
  // The cubic filters' taps' ranges (halo 2): Catmull-Rom's voxels, the B-spline's coefficients.
  std::optional<BrickRanges> catmull_rom_taps_, bspline_taps_;
  std::optional<OpacityMask> tf_opacity_;
  glm::dvec3 spacing_mm_{1.0};
  std::uint64_t tables_version_ = 0;  // bumped when the opacity mask or the preint table's nodes change
  std::optional<Occupancy> occupancy_;
  std::optional<ShaderGradients> shader_gradients_;
  std::optional<SlabRanges> y_ranges_;

  void bound_shader_gradients();
  void apply_y_ranges();  // the y ranges over g's, where they fit the bricks
  void apply_y_ranges(BrickRanges& bricks) const;
  // What `filter` samples in each brick's region, or null without its taps' ranges.
  std::optional<BrickRanges> cubic_bricks(ReconstructionFilter filter) const;
};

}  // namespace tfwb
