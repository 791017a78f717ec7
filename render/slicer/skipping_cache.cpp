// Empty-space skipping's cache (render/slicer/skipping_cache.h).
#include "render/slicer/skipping_cache.h"

#include <algorithm>
#include <limits>

#include "classify/analysis/cubic_brick_ranges.h"
#include "render/slicer/brick_boxes.h"

namespace tfwb {

void SkippingCache::set_volume(const glm::dvec3& spacing_mm, const SlabRanges& s) {
  bricks_ = brick_ranges(s);
  if (s.max_halo_voxels() >= 2) catmull_rom_taps_ = brick_ranges(s, 2);
  else catmull_rom_taps_.reset();
  if (bspline_taps_ && (bspline_taps_->volume_dims != s.dims() || bspline_taps_->brick_voxels != s.brick_voxels()))
    bspline_taps_.reset();
  spacing_mm_ = spacing_mm;
  bound_shader_gradients();
  apply_y_ranges();
  occupancy_.reset();
}

void SkippingCache::set_bspline_coefficients(const Dims& dims, std::span<const float> coefficients) {
  set_bspline_coefficients(cubic_tap_ranges(dims, coefficients, bricks_ ? bricks_->brick_voxels : 16));
}

void SkippingCache::set_bspline_coefficients(BrickRanges tap_ranges) {
  bspline_taps_ = std::move(tap_ranges);
  occupancy_.reset();
}

void SkippingCache::set_y_axis(SlabRanges y) {
  y_ranges_ = std::move(y);
  apply_y_ranges();
  occupancy_.reset();
}

void SkippingCache::clear_y_axis() {
  y_ranges_.reset();
  if (bricks_ && !shader_gradients_) {  // g's ranges were overwritten: none until gradients come again
    bricks_->g_min.clear();
    bricks_->g_max.clear();
  }
  bound_shader_gradients();
  occupancy_.reset();
}

void SkippingCache::apply_y_ranges() {
  if (bricks_) apply_y_ranges(*bricks_);
}

void SkippingCache::apply_y_ranges(BrickRanges& bricks) const {
  // The y texture is sampled trilinearly whatever the filter: its ranges with a halo of 1.
  if (y_ranges_ && bricks.volume_dims == y_ranges_->dims() && bricks.brick_voxels == y_ranges_->brick_voxels())
    add_gradient_ranges(bricks, *y_ranges_);
}

std::optional<BrickRanges> SkippingCache::cubic_bricks(ReconstructionFilter filter) const {
  const std::optional<BrickRanges>& taps = filter == ReconstructionFilter::BSpline ? bspline_taps_ : catmull_rom_taps_;
  if (!taps || !bricks_ || taps->volume_dims != bricks_->volume_dims) return std::nullopt;
  // The derivative per axis (s per voxel) times 2 factor is grad f / g_max (the slice shader's
  // gradient_at); without shader gradients a cubic frame reads no g (FramePlan refuses it).
  const double per_slope = shader_gradients_ ? 2.0 * glm::length(shader_gradients_->factor(spacing_mm_)) : 0.0;
  BrickRanges bricks = cubic_brick_ranges(filter, *taps, per_slope);
  apply_y_ranges(bricks);
  return bricks;
}

void SkippingCache::add_gradients(const Dims& dims, std::span<const std::array<std::int16_t, 4>> snorm_texels) {
  shader_gradients_.reset();
  if (bricks_ && bricks_->volume_dims == dims) add_gradient_ranges(*bricks_, snorm_texels);
  apply_y_ranges();
  occupancy_.reset();
}

void SkippingCache::add_gradients(const SlabRanges& g) {
  shader_gradients_.reset();
  if (bricks_ && bricks_->volume_dims == g.dims() && bricks_->brick_voxels == g.brick_voxels()) add_gradient_ranges(*bricks_, g);
  apply_y_ranges();
  occupancy_.reset();
}

void SkippingCache::set_shader_gradients(const ShaderGradients& gradients) {
  shader_gradients_ = gradients;
  bound_shader_gradients();
  apply_y_ranges();
  occupancy_.reset();
}

void SkippingCache::bound_shader_gradients() {
  if (!bricks_ || !shader_gradients_) return;
  BrickRanges& r = *bricks_;
  // |grad f / g_max| per unit of s difference on every axis at once.
  const double per_s = glm::length(shader_gradients_->factor(spacing_mm_));
  const Dims& n = r.bricks;
  r.g_min.assign(r.brick_count(), 0.f);
  r.g_max.assign(r.brick_count(), 0.f);
  for (std::size_t bz = 0; bz < n[2]; ++bz)
    for (std::size_t by = 0; by < n[1]; ++by)
      for (std::size_t bx = 0; bx < n[0]; ++bx) {
        float lo = std::numeric_limits<float>::infinity(), hi = -lo;
        for (std::size_t z = bz > 0 ? bz - 1 : 0; z <= std::min(bz + 1, n[2] - 1); ++z)
          for (std::size_t y = by > 0 ? by - 1 : 0; y <= std::min(by + 1, n[1] - 1); ++y)
            for (std::size_t x = bx > 0 ? bx - 1 : 0; x <= std::min(bx + 1, n[0] - 1); ++x) {
              const std::size_t b = r.brick_index(x, y, z);
              lo = std::min(lo, r.s_min[b]);
              hi = std::max(hi, r.s_max[b]);
            }
        // A flat neighbourhood is exactly 0 (the differences of equal samples); a relative
        // margin covers the shader's float rounding.
        const double bound = hi > lo ? std::min(1.0, (double(hi) - double(lo)) * per_s * (1.0 + 1e-4)) : 0.0;
        r.g_max[r.brick_index(bx, by, bz)] = static_cast<float>(bound);
      }
}

void SkippingCache::set_tf_opacity(OpacityMask mask) {
  if (tf_opacity_ == mask) return;
  tf_opacity_ = std::move(mask);
  ++tables_version_;
}

const SkippingCache::Occupancy* SkippingCache::occupancy_for(RenderMode mode, const PreintNodes& preint,
                                                             ReconstructionFilter filter) {
  if (!bricks_ || !tf_opacity_) return nullptr;
  if (occupancy_ && occupancy_->tables_version == tables_version_ && occupancy_->mode == mode && occupancy_->filter == filter)
    return &*occupancy_;
  std::optional<BrickRanges> cubic;
  if (is_cubic(filter) && !(cubic = cubic_bricks(filter))) return nullptr;
  const BrickRanges& bricks = cubic ? *cubic : *bricks_;
  OccupancyOptions options;
  if (mode == RenderMode::Preint && preint.size >= 2) {
    // The table is read with linear filtering between its nodes, each integrating the TF from
    // its front to its back value; a 2D table's g is the mean of the slab's ends.
    // Integrals: the slab's window reaches up to a node spacing beyond its values, and the
    // interpolated integral one more into the bin it ends in.
    options.s_margin = (preint.integrals ? 2.0 : 1.0) / static_cast<double>(preint.size - 1);
    if (preint.gradient_bins > 1) {
      options.g_margin = 1.0 / static_cast<double>(preint.gradient_bins - 1);
      options.g_from_neighbours = true;
    }
  }
  if (tf_opacity_->gradient_bins > 1 && bricks.g_min.empty()) return nullptr;
  const std::vector<std::uint8_t> visible = visible_bricks(bricks, *tf_opacity_, options);
  Occupancy o;
  o.tables_version = tables_version_;
  o.mode = mode;
  o.filter = filter;
  o.boxes = visible_boxes(bricks, visible, spacing_mm_);
  o.visible_fraction = static_cast<double>(std::count(visible.begin(), visible.end(), 1)) / static_cast<double>(visible.size());
  occupancy_ = std::move(o);
  return &*occupancy_;
}

}  // namespace tfwb
