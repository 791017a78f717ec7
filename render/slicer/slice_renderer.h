#pragma once
// The slice-based OpenGL volume renderer: view-aligned slices through 3D textures, composited
// back to front into a float target (seed ch. 5-6), in the modes of RenderMode; with lighting
// (FrameSettings::global_light), half-angle slices lit through light buffers (seed ch. 16.4-16.5).
// Textures are uploaded by the set_* calls and kept until replaced; a frame uploads only its
// slice polygons. Empty-space skipping (FrameSettings::skipping) keeps the volume's brick
// ranges from set_volume (and set_gradients after it; the B-spline's from
// set_bspline_coefficients) and finds the visible bricks once per TF, mode and filter.
#include <cstdint>
#include <memory>
#include <optional>

#include "render/frame_settings.h"
#include "render/image/image.h"
#include "render/slicer/scene_data.h"
#include "render/slicer/table_upload.h"
#include "render/slicer/upload_steps.h"

namespace tfwb {

class GlContext;
class RenderTarget;
class TextureStorageWorker;

struct FrameInfo {
  int slice_count = 0;
  double slice_spacing_mm = 0.0;
  int samples_per_slab = 1;  // sub-slabs per slab (FrameSettings::samples_per_slab where it applies)
  // Empty-space skipping: whether this frame drew only the visible bricks, and the fraction of
  // bricks the TF leaves visible for its mode (1 where that was not computed).
  bool skipped_empty_space = false;
  bool interior_slab_passes = false;  // drawn in render/slicer/slab_passes.h's three passes
  bool rings_from_box_faces = false;  // their rings from the box's faces (every brick visible)
  // Entries of the table the interior post slabs read opacities corrected to their length
  // from (FrameSettings::corrected_tf_table); 0 when they corrected them per fragment.
  std::size_t corrected_tf_entries = 0;
  bool corrected_tf_nearest = false;  // read at the entry nearest s (else interpolated)
  double visible_brick_fraction = 1.0;
  // Early ray termination: how many times saturated pixels were masked (0 when it was off).
  int termination_checks = 0;
  // Gradients computed by the shaders from the scalar texture (else read from the gradient
  // texture, or none read).
  bool shader_gradients = false;
};

class SliceRenderer {
 public:
  // `context` must outlive the renderer and be current whenever it is used.
  explicit SliceRenderer(GlContext& context);
  ~SliceRenderer();
  SliceRenderer(const SliceRenderer&) = delete;
  SliceRenderer& operator=(const SliceRenderer&) = delete;
  // Different for every renderer made in the process (one made where another was is another):
  // what a scene that uploads to renderers knows them by.
  std::uint64_t serial() const { return serial_; }

  void set_volume(const ScalarField& volume);
  void set_gradients(const GradientVolume& gradients);
  // The same gradients made from the volume slab by slab as they are sent (and the bricks' g
  // ranges a slab at a time): no CPU copy of the texels. The image is the same.
  void set_gradients(const Volume& volume, double g_max);
  // set_volume, set_gradients(volume, g_max), and set_y_axis in steps (render/slicer/upload_steps.h),
  // for a view that must answer input while a large volume goes up: each step makes and sends
  // one slab of at most `slab_bytes` of texels (at least one slice). What they set takes effect
  // with their last step, as the call would; until then frames draw what the renderer held, and
  // steps dropped before the last leave it so. The data and the renderer must outlive the steps.
  UploadSteps volume_upload(const ScalarField& volume, std::size_t slab_bytes = kUploadSlabBytes);
  UploadSteps gradient_upload(const Volume& volume, double g_max, std::size_t slab_bytes = kUploadSlabBytes);
  UploadSteps y_axis_upload(const ScalarField& y, std::size_t slab_bytes = kUploadSlabBytes);
  // The uploads above make their textures on `worker` (render/gl/texture_storage_worker.h; its
  // context shares this one's objects), their steps waiting for it, so that no step waits for
  // the driver's allocation; null (default) makes them on this thread. `worker` must outlive
  // the renderer's uploads.
  void make_textures_on(TextureStorageWorker* worker);
  // No gradient texture (a held one is released): the shaders compute the gradients from the
  // scalar texture (render/slicer/scene_data.h ShaderGradients). A later set_gradients undoes it.
  void set_shader_gradients(const ShaderGradients& gradients);
  // A multivariate 2D TF's y per voxel (render/slicer/scene_data.h SceneData::y_axis): 2D TFs
  // are then looked up at (s, y), and empty-space skipping takes the bricks' y ranges for g's.
  // After set_volume, for its dims (else std::invalid_argument); a set_volume of other dims or
  // clear_y_axis drops it.
  void set_y_axis(const ScalarField& y);
  void clear_y_axis();
  // The tables: a first upload or one of another size or kind allocates the textures; after
  // that only the box of texels that differ from the last upload is sent (none: no GL call).
  TableUpload set_transfer_function(const TfTable1D& tf);
  TableUpload set_transfer_function(const TfTable2D& tf);
  TableUpload set_preintegration(const PreintegrationTexture& table);
  // The B-spline filter's coefficients of the volume (SceneData::bspline_coefficients, for
  // FrameSettings::filter bspline); after set_volume, for its dims (else std::invalid_argument).
  // Their brick ranges for skipping are taken here, in one pass over them (no copy is kept).
  void set_bspline_coefficients(const ScalarField& coefficients);

  // Draws one frame into the renderer's target (sized to the settings); afterwards framebuffer 0
  // is bound again and blending is off, the viewport is the target's. Throws
  // std::invalid_argument for settings the loaded scene cannot serve (a mode without its data,
  // a pre-integration table for another slab length or of the other TF dimension).
  FrameInfo draw(const FrameSettings& settings);
  // A frame drawn in steps, for a view that must answer input while a slow frame is drawn:
  // begin_frame plans it (throwing as draw does) and clears the target; each draw_step draws up
  // to `slices` more slices (a lit slice with its light pass; a ring pass counts as one) and
  // returns the frame's info once it is complete. The image is draw()'s. Between steps other GL
  // code may run on the context. A set_* call, draw() or another begin_frame drops an
  // unfinished frame (then draw_step throws std::logic_error). With in_steps false the first
  // draw_step draws the whole frame.
  FrameInfo begin_frame(const FrameSettings& settings, bool in_steps = true);
  std::optional<FrameInfo> draw_step(int slices);
  bool frame_pending() const;
  double frame_progress() const;  // of the pending frame, 0 to 1 (1: none pending)
  void cancel_frame();
  // Waits until the GL has finished drawing (glFinish), for timing.
  void finish();
  // The last frame, premultiplied RGBA over transparent black.
  RgbaImage read() const;
  RgbaImage render(const FrameSettings& settings) {
    draw(settings);
    return read();
  }
  const RenderTarget& target() const;
  // Light buffers the renderer holds after the last frame: 0 unlit, 1 for shadows, 2 for
  // translucency (settings.global_light.model).
  int light_buffer_count() const;
  // The light buffer the last lit frame ended with (row 0 at the top of the light's view): RGB
  // the light's colour times its map (shadows) or the indirect light's optical depth, -ln of its
  // intensity (translucency); A the optical depth toward the light. Throws std::logic_error when
  // the last frame was unlit.
  RgbaImage read_light_buffer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::uint64_t serial_;
};

// Uploads what `settings` needs from `scene` (scene_needs): the volume, the TF, and gradients,
// pre-integration table and B-spline coefficients only where the frame
// uses them (a cubic filter's gradients from the scene's ShaderGradients), and the y axis
// where the scene has one (else a y axis held before is dropped).
void load_scene(SliceRenderer& renderer, const SceneData& scene, const FrameSettings& settings);

}  // namespace tfwb
