// The slice renderer (render/slicer/slice_renderer.h): loads what the set_* calls give into
// the resources it holds, and draws a frame as its plan says (render/slicer/frame_plan.h) with
// the plan's compositor (render/slicer/compositor_*.h).
#include "render/slicer/slice_renderer.h"

#include <algorithm>
#include <atomic>
#include <optional>
#include <stdexcept>
#include <string>

#include "render/gl/gl_api.h"
#include "render/gl/gl_context.h"
#include "render/gl/gl_error.h"
#include "render/gl/gl_objects.h"
#include "render/gl/render_target.h"
#include "render/slicer/compositor_back_to_front.h"
#include "render/slicer/compositor_front_to_back.h"
#include "render/slicer/compositor_half_angle.h"
#include "render/slicer/frame_plan.h"
#include "render/slicer/frame_steps.h"
#include "render/slicer/frame_uniforms.h"
#include "render/slicer/light_resources.h"
#include "render/slicer/preint_textures.h"
#include "render/slicer/program_cache.h"
#include "render/slicer/brick_boxes.h"
#include "render/slicer/skipping_cache.h"
#include "render/slicer/slice_frame.h"
#include "render/slicer/environment_texture.h"
#include "render/slicer/texture_units.h"
#include "render/slicer/tf_textures.h"
#include "render/slicer/volume_textures.h"

namespace tfwb {

// What the renderer holds: each kind of resource in a struct of its own.
struct SliceRenderer::Impl {
  explicit Impl(GlContext& c) : context(&c), gl(&c.gl()), programs(c.gl()) {}

  GlContext* context = nullptr;
  const GlApi* gl = nullptr;
  std::optional<RenderTarget> target;
  GlVertexArray vertex_array;
  GlBuffer vertex_buffer;
  GlBuffer frame_uniforms;  // the FrameUniforms block's buffer
  ProgramCache programs;
  VolumeTextures volume;
  TfTextures tf;
  PreintTextures preint;
  SkippingCache skipping;
  LightResources lights;
  EnvironmentTexture environment;

  struct Frame;
  std::unique_ptr<Frame> frame;  // begun and not yet drawn to its end

  LoadedScene loaded() const;
  PlanLookups lookups();
  void bind_textures() const;
  // The GL state every step of a frame starts from, and the one it leaves behind.
  void enter_frame() const;
  void leave_frame() const;
  // The target sized to the settings, cleared to transparent black.
  const RenderTarget& clear_target(const FrameSettings& settings);
};

// A frame from begin_frame until its last step: what its compositor refers to.
struct SliceRenderer::Impl::Frame {
  FrameSettings settings;
  FramePlan plan;
  std::optional<SlicePolygons> skipped;
  FrameInfo info;
  std::optional<SliceFrame> slices;  // refers to the members above
  FrameSteps steps;
  int steps_drawn = 0;
};

LoadedScene SliceRenderer::Impl::loaded() const {
  LoadedScene l;
  l.volume = volume.has_volume;
  l.dims = volume.dims;
  l.spacing_mm = volume.spacing_mm;
  l.scalar_scale = volume.scalar_scale;
  l.y_axis = volume.has_y_axis();
  l.y_scale = volume.y_scale;
  l.gradients = static_cast<bool>(volume.gradient);
  l.shader_gradients = volume.shader_gradients.has_value();
  if (volume.shader_gradients) l.gradient_factor = volume.shader_gradients->factor(volume.spacing_mm) * volume.scalar_scale;
  l.bspline_coefficients = volume.bspline_fits();
  l.tf = tf.loaded();
  l.tf_2d = tf.two_d();
  l.tf_l0_mm = tf.l0();
  l.tf_size = tf.size();
  l.uniform_shading_weight = tf.uniform_shading_weight().has_value();
  l.tf_shading_weight = tf.uniform_shading_weight().value_or(1.f);
  l.preint = static_cast<bool>(preint.table);
  l.preint_indirect = static_cast<bool>(preint.indirect);
  l.preint_integrals = preint.integrals;
  l.preint_size = preint.size;
  l.preint_gradient_bins = preint.gradient_bins;
  l.preint_length_mm = preint.length_mm;
  l.preint_l0_mm = preint.l0_mm;
  return l;
}

PlanLookups SliceRenderer::Impl::lookups() {
  return {
      .visible_brick_fraction = [this](RenderMode mode, ReconstructionFilter filter) -> std::optional<double> {
        const SkippingCache::Occupancy* o =
            skipping.occupancy_for(mode, {preint.size, preint.gradient_bins, preint.integrals}, filter);
        if (!o) return std::nullopt;
        return o->visible_fraction;
      },
      .corrected_tf_table = [this](double length_mm) { return tf.corrected_for(*gl, length_mm); },
  };
}

void SliceRenderer::Impl::bind_textures() const {
  gl->BindTextureUnit(kScalarUnit, volume.scalar.id());
  gl->BindTextureUnit(kGradientUnit, volume.gradient.id());
  gl->BindTextureUnit(kYAxisUnit, volume.y_axis.id());
  gl->BindTextureUnit(kFilterCoefficientsUnit, volume.bspline_coefficients.id());
  gl->BindTextureUnit(kTfColorUnit, tf.color());
  gl->BindTextureUnit(kTfExtraUnit, tf.extra());
  const bool integrals = preint.integrals;
  const bool preint_3d = !integrals && preint.gradient_bins > 1;
  const bool preint_2d = !integrals && preint.gradient_bins == 1;
  gl->BindTextureUnit(kPreintUnit, preint_2d ? preint.table.id() : 0);
  gl->BindTextureUnit(kPreint3DUnit, preint_3d ? preint.table.id() : 0);
  gl->BindTextureUnit(kPreintIndirectUnit, preint_2d ? preint.indirect.id() : 0);
  gl->BindTextureUnit(kPreintIndirect3DUnit, preint_3d ? preint.indirect.id() : 0);
  gl->BindTextureUnit(kPreintIntegralsUnit, integrals ? preint.table.id() : 0);
  gl->BindTextureUnit(kPreintIntegralsIndirectUnit, integrals ? preint.indirect.id() : 0);
  gl->BindTextureUnit(kEnvironmentUnit, environment.id());
}

const RenderTarget& SliceRenderer::Impl::clear_target(const FrameSettings& settings) {
  if (!target || target->width() != settings.width || target->height() != settings.height)
    target.emplace(*context, settings.width, settings.height);
  target->clear({0.f, 0.f, 0.f, 0.f});
  return *target;
}

SliceRenderer::SliceRenderer(GlContext& context) : impl_(std::make_unique<Impl>(context)) {
  static std::atomic<std::uint64_t> made{0};
  serial_ = ++made;
  const GlApi& gl = *impl_->gl;
  impl_->vertex_array = make_vertex_array(gl);
  impl_->vertex_buffer = make_buffer(gl);
  impl_->frame_uniforms = make_buffer(gl);
  const GLuint vao = impl_->vertex_array.id();
  gl.VertexArrayVertexBuffer(vao, 0, impl_->vertex_buffer.id(), 0, 3 * sizeof(float));
  gl.VertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, 0);
  gl.VertexArrayAttribBinding(vao, 0, 0);
  gl.EnableVertexArrayAttrib(vao, 0);
  check_gl_error(gl, "setting up the slice renderer");
}

SliceRenderer::~SliceRenderer() = default;

int SliceRenderer::light_buffer_count() const { return static_cast<int>(impl_->lights.buffers.size()); }

RgbaImage SliceRenderer::read_light_buffer() const { return impl_->lights.read_last(*impl_->gl); }

const RenderTarget& SliceRenderer::target() const {
  if (!impl_->target) throw std::logic_error("SliceRenderer::target: nothing drawn yet");
  return *impl_->target;
}

void SliceRenderer::set_volume(const ScalarField& volume) { volume_upload(volume).finish(); }

void SliceRenderer::make_textures_on(TextureStorageWorker* worker) { impl_->volume.storage = worker; }

UploadSteps SliceRenderer::volume_upload(const ScalarField& volume, std::size_t slab_bytes) {
  // The bricks' s ranges gathered from the slabs on their way: no second pass over the volume.
  // Over the bricks grown by 1 voxel (trilinear) and by 2 (Catmull-Rom's taps).
  SlabRanges ranges(volume.dims, 16, 2);
  UploadSteps steps = impl_->volume.volume_steps(*impl_->gl, volume, slab_bytes, ranges);
  while (!steps.resume()) co_yield SlabSent{};
  impl_->frame.reset();  // planned for what was loaded before
  impl_->skipping.set_volume(volume.spacing_mm, ranges);
}

void SliceRenderer::set_gradients(const GradientVolume& gradients) {
  impl_->frame.reset();  // planned for what was loaded before
  impl_->volume.set_gradients(*impl_->gl, gradients);
  impl_->skipping.add_gradients(gradients.dims, gradients.texels);
}

void SliceRenderer::set_gradients(const Volume& volume, double g_max) { gradient_upload(volume, g_max).finish(); }

UploadSteps SliceRenderer::gradient_upload(const Volume& volume, double g_max, std::size_t slab_bytes) {
  // The bricks' g ranges gathered from the slabs on their way: no second pass over the gradients.
  SlabRanges g_ranges(volume.dims());
  UploadSteps steps = impl_->volume.gradient_steps(*impl_->gl, volume, g_max, slab_bytes, g_ranges);
  while (!steps.resume()) co_yield SlabSent{};
  impl_->frame.reset();  // planned for what was loaded before
  impl_->skipping.add_gradients(g_ranges);
}

void SliceRenderer::set_shader_gradients(const ShaderGradients& gradients) {
  impl_->frame.reset();  // planned for what was loaded before
  impl_->volume.set_shader_gradients(gradients);
  impl_->skipping.set_shader_gradients(gradients);
}

void SliceRenderer::set_y_axis(const ScalarField& y) { y_axis_upload(y).finish(); }

UploadSteps SliceRenderer::y_axis_upload(const ScalarField& y, std::size_t slab_bytes) {
  SlabRanges ranges(y.dims);
  UploadSteps steps = impl_->volume.y_axis_steps(*impl_->gl, y, slab_bytes, ranges);
  while (!steps.resume()) co_yield SlabSent{};
  impl_->frame.reset();  // planned for what was loaded before
  impl_->skipping.set_y_axis(std::move(ranges));
}

void SliceRenderer::clear_y_axis() {
  impl_->volume.clear_y_axis();
  impl_->skipping.clear_y_axis();
}

void SliceRenderer::set_bspline_coefficients(const ScalarField& coefficients) {
  impl_->frame.reset();  // planned for what was loaded before
  impl_->volume.set_bspline_coefficients(*impl_->gl, coefficients);
  // Their ranges for skipping, while they are at hand (only B-spline frames load them).
  if (coefficients.s.size() == coefficients.size()) {
    impl_->skipping.set_bspline_coefficients(coefficients.dims, coefficients.s);
  } else {
    const auto read = [&](std::size_t first, std::size_t count, float* out) { coefficients.read(first, count, out); };
    impl_->skipping.set_bspline_coefficients(brick_ranges(coefficients.dims, read, 16, 2));
  }
}

TableUpload SliceRenderer::set_transfer_function(const TfTable1D& tf) {
  impl_->frame.reset();  // planned for what was loaded before
  const TableUpload upload = impl_->tf.set(*impl_->gl, tf);
  impl_->skipping.set_tf_opacity(opacity_mask(tf));
  return upload;
}

TableUpload SliceRenderer::set_transfer_function(const TfTable2D& tf) {
  impl_->frame.reset();  // planned for what was loaded before
  const TableUpload upload = impl_->tf.set(*impl_->gl, tf);
  impl_->skipping.set_tf_opacity(opacity_mask(tf));
  return upload;
}

TableUpload SliceRenderer::set_preintegration(const PreintegrationTexture& table) {
  impl_->frame.reset();  // planned for what was loaded before
  bool nodes_changed = false;
  const TableUpload upload = impl_->preint.set(*impl_->gl, table, nodes_changed);
  // The bricks' visibility in preint depends on the table's node spacing only.
  if (nodes_changed) impl_->skipping.tables_changed();
  return upload;
}

void SliceRenderer::Impl::enter_frame() const {
  bind_textures();
  gl->BindBufferBase(GL_UNIFORM_BUFFER, kFrameUniformsBinding, frame_uniforms.id());
  gl->Disable(GL_DEPTH_TEST);
  gl->Disable(GL_CULL_FACE);
  gl->BindVertexArray(vertex_array.id());
}

void SliceRenderer::Impl::leave_frame() const {
  gl->BindVertexArray(0);
  gl->BindBufferBase(GL_UNIFORM_BUFFER, kFrameUniformsBinding, 0);
  gl->UseProgram(0);
  gl->Disable(GL_DEPTH_TEST);
  gl->Disable(GL_BLEND);
  gl->BlendEquation(GL_FUNC_ADD);
  gl->BindFramebuffer(GL_FRAMEBUFFER, 0);
}

FrameInfo SliceRenderer::begin_frame(const FrameSettings& settings, bool in_steps) {
  Impl& m = *impl_;
  m.frame.reset();
  const GlApi& gl = *m.gl;
  const LoadedScene loaded = m.loaded();
  auto f = std::make_unique<Impl::Frame>();
  f->settings = settings;
  f->plan = plan_frame(settings, loaded, m.lookups());
  const FramePlan& plan = f->plan;

  FrameInfo& info = f->info;
  info.slice_count = static_cast<int>(plan.stack.depths.size());
  info.slice_spacing_mm = plan.slice_spacing_mm;
  info.samples_per_slab = plan.samples_per_slab;
  info.skipped_empty_space = plan.skip_empty_space;
  info.visible_brick_fraction = plan.visible_brick_fraction;
  info.corrected_tf_entries = plan.corrected_tf_entries;
  info.rings_from_box_faces = plan.ring_faces;
  info.interior_slab_passes = plan.slab_passes;
  info.corrected_tf_nearest = plan.interior_read == CorrectedTfRead::Nearest;
  info.shader_gradients = plan.variant.shader_gradients;
  if (plan.skip_empty_space) {
    const SkippingCache::Occupancy* occupancy =
        m.skipping.occupancy_for(plan.mode, {m.preint.size, m.preint.gradient_bins, m.preint.integrals}, plan.variant.filter);
    const ClipSettings& clip = settings.clip;
    f->skipped = box_slice_polygons(plan.extent_mm, plan.frame, plan.stack,
                                    clip.crop ? cropped_boxes(occupancy->boxes, clip.crop_lo, clip.crop_hi) : occupancy->boxes,
                                    plan.pixel_size_mm);
  }
  const RenderTarget& target = m.clear_target(settings);
  // Only what the frame needs: no light buffer unlit, one for shadows, two for translucency.
  m.lights.ensure_buffers(gl, plan.light_buffer_count, plan.light_buffer_size);
  // The reflection map, uploaded when it changes; kept while frames without it are drawn.
  if (plan.variant.environment) m.environment.update(gl, settings.local_shading.environment);
  const FrameUniforms uniforms = make_frame_uniforms(plan, settings, loaded);
  gl.NamedBufferData(m.frame_uniforms.id(), sizeof(uniforms), &uniforms, GL_STREAM_DRAW);
  m.enter_frame();

  Impl::Frame* frame = f.get();
  f->slices.emplace(SliceFrame{
      .gl = gl, .settings = f->settings, .plan = plan, .target = target, .vertex_buffer = m.vertex_buffer.id(),
      .skipped = f->skipped ? &*f->skipped : nullptr,
      .in_steps = in_steps,
      .program = [&m, frame](ShaderPass pass) {
        const FramePlan& p = frame->plan;
        const GLuint id = m.programs.get(shader_defines(p.variant, pass), fragment_shader(pass)).id();
        if (pass == ShaderPass::LightInit) return id;
        set_ray_uniforms(*m.gl, id, p, pass == ShaderPass::Light ? p.half_angle->light_frame : p.frame);
        if (pass == ShaderPass::SlabInterior && p.corrected_tf_entries > 0) m.gl->BindTextureUnit(kCorrectedTfUnit, m.tf.corrected());
        return id;
      },
      .mask_program = [&m] { return m.programs.get({}, "saturated_mask.frag.glsl").id(); },
  });
  const SliceFrame& slices = *f->slices;
  switch (plan.compositor) {
    case Compositor::BackToFront: f->steps = composite_back_to_front(slices); break;
    case Compositor::FrontToBack: f->steps = composite_front_to_back(slices, f->info); break;
    case Compositor::HalfAngle: f->steps = composite_half_angle(slices, m.lights); break;
  }
  m.leave_frame();
  check_gl_error(gl, "planning the slices");
  m.frame = std::move(f);
  return info;
}

std::optional<FrameInfo> SliceRenderer::draw_step(int slices) {
  Impl& m = *impl_;
  if (!m.frame) throw std::logic_error("SliceRenderer::draw_step: no frame begun");
  Impl::Frame& f = *m.frame;
  m.enter_frame();
  bool done = false;
  try {
    for (int i = 0; !done && (i < slices || !f.slices->in_steps); ++i) {
      done = f.steps.resume();
      ++f.steps_drawn;
    }
  } catch (...) {
    m.leave_frame();
    m.frame.reset();
    throw;
  }
  m.leave_frame();
  check_gl_error(*m.gl, "drawing the slices");
  if (!done) return std::nullopt;
  const FrameInfo info = f.info;
  m.frame.reset();
  return info;
}

bool SliceRenderer::frame_pending() const { return static_cast<bool>(impl_->frame); }

double SliceRenderer::frame_progress() const {
  if (!impl_->frame) return 1.0;
  const Impl::Frame& f = *impl_->frame;
  return std::min(1.0, static_cast<double>(f.steps_drawn) / std::max(1, f.info.slice_count));
}

void SliceRenderer::cancel_frame() { impl_->frame.reset(); }

FrameInfo SliceRenderer::draw(const FrameSettings& settings) {
  begin_frame(settings, /*in_steps=*/false);
  return *draw_step(1);
}

void SliceRenderer::finish() { impl_->gl->Finish(); }

RgbaImage SliceRenderer::read() const { return target().read(); }

void load_scene(SliceRenderer& renderer, const SceneData& scene, const FrameSettings& settings) {
  if (!scene.volume) throw std::invalid_argument("load_scene: the scene has no volume");
  renderer.set_volume(*scene.volume);
  if (scene.tf_2d) renderer.set_transfer_function(*scene.tf_2d);
  else if (scene.tf_1d) renderer.set_transfer_function(*scene.tf_1d);
  if (scene.y_axis) renderer.set_y_axis(*scene.y_axis);
  else renderer.clear_y_axis();
  const SceneNeeds needs = scene_needs(settings, scene.tf_2d != nullptr);
  if (needs.gradients) {
    if (!scene.has_gradients())
      throw std::invalid_argument(std::string(mode_name(settings.mode)) + " with these settings needs gradients");
    // A cubic filter's gradients are its derivative, scaled as the shaders' own.
    if (scene.shader_gradients && (!scene.gradients || is_cubic(frame_filter(settings))))
      renderer.set_shader_gradients(*scene.shader_gradients);
    else renderer.set_gradients(*scene.gradients);
  }
  if (needs.bspline_coefficients) {
    if (!scene.bspline_coefficients) throw std::invalid_argument("the bspline filter needs the volume's B-spline coefficients");
    renderer.set_bspline_coefficients(*scene.bspline_coefficients);
  }
  if (needs.preintegration_table) {
    if (!scene.preintegration) throw std::invalid_argument("preint needs a pre-integration table");
    if (needs.preintegration_indirect && scene.preintegration->indirect_rgba.empty())
      throw std::invalid_argument("translucent preint needs the pre-integration table's indirect channels");
    renderer.set_preintegration(*scene.preintegration);
  }
}

}  // namespace tfwb
