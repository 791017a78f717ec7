#pragma once
// The slice renderer's volume textures: the scalars (16-bit exact levels or float) and the
// gradients, with the volume's dims and spacing, a multivariate 2D TF's y per voxel (render/slicer/scene_data.h SceneData::y_axis).
#include <glm/glm.hpp>

#include <array>
#include <optional>
#include <span>
#include <vector>

#include "classify/analysis/brick_occupancy.h"
#include "classify/volume.h"
#include "render/gl/gl_objects.h"
#include "render/slicer/scene_data.h"
#include "render/slicer/upload_steps.h"

namespace tfwb {

class TextureStorageWorker;

struct VolumeTextures {
  GlTexture scalar, gradient, y_axis;
  GlTexture bspline_coefficients;  // R32F, in units of s (the B-spline filter's)
  Dims bspline_dims{};
  Dims dims{};
  glm::dvec3 spacing_mm{1.0};
  bool has_volume = false;
  double scalar_scale = 1.0;  // s per unit of the scalar texture (65535 / levels for a 16-bit one)
  double y_scale = 1.0;       // y per unit of the y texture, the same way
  // Gradients from the scalar texture instead of `gradient` (which is then released).
  std::optional<ShaderGradients> shader_gradients;
  // Where the steps below make their textures (null: on the drawing thread).
  TextureStorageWorker* storage = nullptr;

  // The scalar texture sent in steps (render/slicer/upload_steps.h), slab by slab with slabs of
  // at most `slab_bytes` of texels; each slab's samples go to `ranges` (the bricks' s ranges) on
  // their way. `volume` must outlive the steps; the texture replaces the held one after the last.
  UploadSteps volume_steps(const GlApi& gl, const ScalarField& volume, std::size_t slab_bytes, SlabRanges& ranges);
  // y in a texture of the scalar texture's form, the same way; throws std::invalid_argument
  // (from the first step) before a volume or for other dims. clear_y_axis releases it (2D TFs
  // read g again).
  UploadSteps y_axis_steps(const GlApi& gl, const ScalarField& y, std::size_t slab_bytes, SlabRanges& ranges);
  void clear_y_axis() { y_axis.reset(); }
  bool has_y_axis() const { return static_cast<bool>(y_axis); }
  void set_gradients(const GlApi& gl, const GradientVolume& gradients);
  // The same texels made slab by slab from the volume (GradientVolume::rows_of) as they are sent:
  // no CPU copy of the whole (8 bytes per voxel); g of each slab's texels goes to `g_ranges`.
  UploadSteps gradient_steps(const GlApi& gl, const Volume& volume, double g_max, std::size_t slab_bytes,
                             SlabRanges& g_ranges);
  // No gradient texture: the shaders compute them (ShaderGradients); set_gradients undoes it.
  void set_shader_gradients(const ShaderGradients& gradients);
  // The B-spline filter's coefficients (SceneData::bspline_coefficients), in one upload; throws
  // std::invalid_argument before a volume or for other dims.
  void set_bspline_coefficients(const GlApi& gl, const ScalarField& coefficients);
  bool bspline_fits() const { return bspline_coefficients && bspline_dims == dims; }
};

}  // namespace tfwb
