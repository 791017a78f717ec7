#pragma once
// Empty-space skipping's cache: the volume's brick ranges, where the TF's opacity is non-zero,
// and the visible boxes for the last TF and mode asked for (classify/analysis/brick_occupancy.h).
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
    std::vector<Box> boxes;
    double visible_fraction = 1.0;
  };
  // What the preint table's node spacing widens a brick's range by.
  struct PreintNodes {
    std::size_t size = 0;
    std::size_t gradient_bins = 0;
    bool integrals = false;
  };

  // The brick ranges of the field's samples, gathered slab by slab as its texture was filled.
  void set_volume(const glm::dvec3& spacing_mm, const SlabRanges& s);
  void add_gradients(const Dims& dims, std::span<const std::array<std::int16_t, 4>> snorm_texels);
  // The same from g's ranges gathered slab by slab as the texture was filled.
  void add_gradients(const SlabRanges& g);
  // Shader gradients (render/slicer/scene_data.h): each brick's g bounded from the s ranges of its
  // 3 x 3 x 3 neighbourhood of bricks, g in [0, min(1, (s_max - s_min) |factor|)]: the shader's
  // differences at +-1 voxel of any point of the brick's region read only voxels within two of
  // the brick, and each axis' difference of s is at most that range. Kept across set_volume.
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

  // The visible boxes for `mode` (cached), or null when they cannot be found (a 2D TF without the
  // bricks' gradient ranges).
  const Occupancy* occupancy_for(RenderMode mode, const PreintNodes& preint);

 private:
  std::optional<BrickRanges> bricks_;
  std::optional<OpacityMask> tf_opacity_;
  glm::dvec3 spacing_mm_{1.0};
  std::uint64_t tables_version_ = 0;  // bumped when the opacity mask or the preint table's nodes change
  std::optional<Occupancy> occupancy_;
  std::optional<ShaderGradients> shader_gradients_;
  std::optional<SlabRanges> y_ranges_;

  void bound_shader_gradients();
  void apply_y_ranges();  // the y ranges over g's, where they fit the bricks
};

}  // namespace tfwb
