#pragma once
// The slice renderer's volume textures: the scalars (16-bit exact levels or float), the
// gradients and the pre-classified voxels, with the volume's dims and spacing, and a multivariate
// 2D TF's y per voxel (render/slicer/scene_data.h SceneData::y_axis).
#include <glm/glm.hpp>

#include <array>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "classify/volume.h"
#include "render/gl/gl_objects.h"
#include "render/slicer/scene_data.h"

namespace tfwb {

struct VolumeTextures {
  GlTexture scalar, gradient, classified, y_axis;
  Dims dims{};
  glm::dvec3 spacing_mm{1.0};
  bool has_volume = false;
  double scalar_scale = 1.0;  // s per unit of the scalar texture (65535 / levels for a 16-bit one)
  double y_scale = 1.0;       // y per unit of the y texture, the same way
  Dims classified_dims{};
  // Gradients from the scalar texture instead of `gradient` (which is then released).
  std::optional<ShaderGradients> shader_gradients;

  void set_volume(const GlApi& gl, const ScalarField& volume);
  // y in a texture of the scalar texture's form; throws std::invalid_argument before a volume or
  // for other dims. clear_y_axis releases it (2D TFs read g again).
  void set_y_axis(const GlApi& gl, const ScalarField& y);
  void clear_y_axis() { y_axis.reset(); }
  bool has_y_axis() const { return static_cast<bool>(y_axis); }
  void set_gradients(const GlApi& gl, const GradientVolume& gradients);
  // The same texels made slab by slab from the volume (GradientVolume::rows_of): no CPU copy of
  // the whole (8 bytes per voxel).
  // `on_slab(z0, n, texels)` sees each slab's texels before they are sent.
  void set_gradients(const GlApi& gl, const Volume& volume, double g_max,
                     const std::function<void(std::size_t z0, std::size_t n,
                                              std::span<const std::array<std::int16_t, 4>> texels)>& on_slab = {});
  // No gradient texture: the shaders compute them (ShaderGradients); set_gradients undoes it.
  void set_shader_gradients(const ShaderGradients& gradients);
  // Throws std::invalid_argument before a volume or for another voxel count.
  void set_classified(const GlApi& gl, const std::vector<std::array<float, 4>>& rgba);
  bool classified_fits() const { return classified && classified_dims == dims; }
};

}  // namespace tfwb
