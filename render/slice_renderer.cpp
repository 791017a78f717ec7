#include "render/slice_renderer.h"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "render/gl_api.h"
#include "render/gl_context.h"
#include "render/gl_error.h"
#include "render/gl_objects.h"
#include "render/optics.h"
#include "render/preclassification.h"
#include "render/render_target.h"
#include "render/shader_program.h"
#include "render/slice_geometry.h"

namespace tfwb {
namespace {

// Texture units, as slice.frag binds them.
enum Unit : GLuint {
  kScalarUnit = 0, kGradientUnit, kTfColorUnit, kTfExtraUnit, kPreintUnit, kClassifiedUnit, kPreint3DUnit
};

void set_linear_clamped(const GlApi& gl, GLuint texture) {
  gl.TextureParameteri(texture, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TextureParameteri(texture, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TextureParameteri(texture, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TextureParameteri(texture, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  gl.TextureParameteri(texture, GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
}

GlTexture make_volume_texture(const GlApi& gl, const Dims& dims, GLenum internal, GLenum format, const float* data) {
  GLint max_size = 0;
  gl.GetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_size);
  for (std::size_t d : dims)
    if (d > static_cast<std::size_t>(max_size))
      throw std::invalid_argument("a volume edge of " + std::to_string(d) + " voxels exceeds this GL's 3D texture limit of " +
                                  std::to_string(max_size));
  GlTexture t = make_texture(gl, GL_TEXTURE_3D);
  const auto x = static_cast<GLsizei>(dims[0]), y = static_cast<GLsizei>(dims[1]), z = static_cast<GLsizei>(dims[2]);
  gl.TextureStorage3D(t.id(), 1, internal, x, y, z);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.TextureSubImage3D(t.id(), 0, 0, 0, 0, x, y, z, format, GL_FLOAT, data);
  set_linear_clamped(gl, t.id());
  check_gl_error(gl, "uploading a volume texture");
  return t;
}

struct TfTextures {
  GlTexture color, extra;
  bool two_d = false;
  double l0 = 1.0;
  glm::vec2 size{0.f};
};

template <class Table>
TfTextures make_tf_textures(const GlApi& gl, const Table& tf, bool two_d, std::size_t ns, std::size_t ng) {
  std::vector<float> color(tf.entries.size() * 4), extra(tf.entries.size() * 4);
  for (std::size_t i = 0; i < tf.entries.size(); ++i) {
    const TfSample& e = tf.entries[i];
    color[4 * i + 0] = e.color[0], color[4 * i + 1] = e.color[1], color[4 * i + 2] = e.color[2], color[4 * i + 3] = e.alpha;
    extra[4 * i + 0] = e.indirect[0], extra[4 * i + 1] = e.indirect[1], extra[4 * i + 2] = e.indirect[2], extra[4 * i + 3] = e.shading;
  }
  TfTextures t;
  t.two_d = two_d;
  t.l0 = tf.l0;
  t.size = {static_cast<float>(ns), static_cast<float>(ng)};
  for (auto [texture, data] : {std::pair{&t.color, &color}, std::pair{&t.extra, &extra}}) {
    *texture = make_texture(gl, two_d ? GL_TEXTURE_2D : GL_TEXTURE_1D);
    if (two_d) {
      gl.TextureStorage2D(texture->id(), 1, GL_RGBA32F, static_cast<GLsizei>(ns), static_cast<GLsizei>(ng));
      gl.TextureSubImage2D(texture->id(), 0, 0, 0, static_cast<GLsizei>(ns), static_cast<GLsizei>(ng), GL_RGBA, GL_FLOAT,
                           data->data());
    } else {
      gl.TextureStorage1D(texture->id(), 1, GL_RGBA32F, static_cast<GLsizei>(ns));
      gl.TextureSubImage1D(texture->id(), 0, 0, static_cast<GLsizei>(ns), GL_RGBA, GL_FLOAT, data->data());
    }
    set_linear_clamped(gl, texture->id());
  }
  check_gl_error(gl, "uploading the transfer function");
  return t;
}

}  // namespace

struct SliceRenderer::Impl {
  GlContext* context = nullptr;
  const GlApi* gl = nullptr;
  std::optional<RenderTarget> target;
  GlVertexArray vertex_array;
  GlBuffer vertex_buffer;
  std::map<std::string, GlProgram> programs;

  GlTexture scalar, gradient, preint, classified;
  Dims dims{};
  glm::dvec3 spacing_mm{1.0};
  bool has_volume = false;
  Dims classified_dims{};
  TfTextures tf;
  bool has_tf = false;
  std::size_t preint_size = 0;
  std::size_t preint_gradient_bins = 0;  // 1: table for a 1D TF, > 1: for a 2D TF
  double preint_length_mm = 0.0;

  const GlProgram& program(const std::vector<std::string>& defines) {
    std::string key;
    for (const auto& d : defines) key += d + ";";
    auto it = programs.find(key);
    if (it == programs.end()) it = programs.emplace(key, build_program(*gl, "slice.vert.glsl", "slice.frag.glsl", defines)).first;
    return it->second;
  }
};

SliceRenderer::SliceRenderer(GlContext& context) : impl_(std::make_unique<Impl>()) {
  impl_->context = &context;
  impl_->gl = &context.gl();
  const GlApi& gl = *impl_->gl;
  impl_->vertex_array = make_vertex_array(gl);
  impl_->vertex_buffer = make_buffer(gl);
  const GLuint vao = impl_->vertex_array.id();
  gl.VertexArrayVertexBuffer(vao, 0, impl_->vertex_buffer.id(), 0, 3 * sizeof(float));
  gl.VertexArrayAttribFormat(vao, 0, 3, GL_FLOAT, GL_FALSE, 0);
  gl.VertexArrayAttribBinding(vao, 0, 0);
  gl.EnableVertexArrayAttrib(vao, 0);
  check_gl_error(gl, "setting up the slice renderer");
}

SliceRenderer::~SliceRenderer() = default;

const RenderTarget& SliceRenderer::target() const {
  if (!impl_->target) throw std::logic_error("SliceRenderer::target: nothing drawn yet");
  return *impl_->target;
}

void SliceRenderer::set_volume(const ScalarField& volume) {
  impl_->scalar = make_volume_texture(*impl_->gl, volume.dims, GL_R32F, GL_RED, volume.s.data());
  impl_->dims = volume.dims;
  impl_->spacing_mm = volume.spacing_mm;
  impl_->has_volume = true;
}

void SliceRenderer::set_gradients(const GradientVolume& gradients) {
  impl_->gradient = make_volume_texture(*impl_->gl, gradients.dims, GL_RGBA32F, GL_RGBA, gradients.texels.data()->data());
}

void SliceRenderer::set_classified_volume(const std::vector<std::array<float, 4>>& rgba) {
  if (!impl_->has_volume || rgba.size() != impl_->dims[0] * impl_->dims[1] * impl_->dims[2])
    throw std::invalid_argument("set_classified_volume: set the volume first; the voxel counts must agree");
  impl_->classified = make_volume_texture(*impl_->gl, impl_->dims, GL_RGBA32F, GL_RGBA, rgba.data()->data());
  impl_->classified_dims = impl_->dims;
}

void SliceRenderer::set_transfer_function(const TfTable1D& tf) {
  if (tf.size() < 2) throw std::invalid_argument("a 1D TF needs at least 2 entries");
  impl_->tf = make_tf_textures(*impl_->gl, tf, false, tf.size(), 1);
  impl_->has_tf = true;
}

void SliceRenderer::set_transfer_function(const TfTable2D& tf) {
  if (tf.value_bins < 2 || tf.gradient_bins < 2 || tf.entries.size() != tf.value_bins * tf.gradient_bins)
    throw std::invalid_argument("a 2D TF needs at least 2 x 2 entries and value_bins * gradient_bins of them");
  impl_->tf = make_tf_textures(*impl_->gl, tf, true, tf.value_bins, tf.gradient_bins);
  impl_->has_tf = true;
}

void SliceRenderer::set_preintegration(const PreintegrationTexture& table) {
  const std::size_t g = table.gradient_bins;
  if (table.size < 2 || g < 1 || table.rgba.size() != table.size * table.size * g * 4 || !(table.segment_length_mm > 0.0))
    throw std::invalid_argument(
        "a pre-integration table needs size >= 2, size^2 x gradient_bins RGBA entries and a positive length");
  const GlApi& gl = *impl_->gl;
  const auto n = static_cast<GLsizei>(table.size);
  if (g == 1) {
    impl_->preint = make_texture(gl, GL_TEXTURE_2D);
    gl.TextureStorage2D(impl_->preint.id(), 1, GL_RGBA32F, n, n);
    gl.TextureSubImage2D(impl_->preint.id(), 0, 0, 0, n, n, GL_RGBA, GL_FLOAT, table.rgba.data());
    set_linear_clamped(gl, impl_->preint.id());
    check_gl_error(gl, "uploading the pre-integration table");
  } else {
    impl_->preint = make_volume_texture(gl, {table.size, table.size, g}, GL_RGBA32F, GL_RGBA, table.rgba.data());
  }
  impl_->preint_size = table.size;
  impl_->preint_gradient_bins = g;
  impl_->preint_length_mm = table.segment_length_mm;
}

FrameInfo SliceRenderer::draw(const FrameSettings& settings) {
  Impl& m = *impl_;
  const GlApi& gl = *m.gl;
  if (!m.has_volume) throw std::invalid_argument("no volume loaded");
  const bool classifies = settings.mode == FrameMode::Post || settings.mode == FrameMode::Preint ||
                          settings.mode == FrameMode::Preclass;
  if (classifies && !m.has_tf) throw std::invalid_argument(std::string(mode_name(settings.mode)) + " needs a transfer function");
  const SceneNeeds needs = scene_needs(settings, m.has_tf && m.tf.two_d);
  if (needs.gradients && !m.gradient) throw std::invalid_argument(std::string(mode_name(settings.mode)) + " with these settings needs gradients");
  if (settings.mode == FrameMode::Preclass && (!m.classified || m.classified_dims != m.dims))
    throw std::invalid_argument("preclass needs the pre-classified voxels (set_classified_volume)");

  const glm::dvec3 extent{m.dims[0] * m.spacing_mm.x, m.dims[1] * m.spacing_mm.y, m.dims[2] * m.spacing_mm.z};
  const CameraFrame frame = make_camera_frame(settings.camera, extent, m.spacing_mm, settings.width, settings.height);
  const double spacing = slice_spacing_mm(settings, extent, m.spacing_mm);
  if (settings.mode == FrameMode::Preint) {
    if (!m.preint) throw std::invalid_argument("preint needs a pre-integration table");
    if ((m.preint_gradient_bins > 1) != m.tf.two_d)
      throw std::invalid_argument(m.tf.two_d ? "preint with a 2D TF needs a table per gradient node (PreintegrationTable3D)"
                                             : "preint with a 1D TF needs a 2D pre-integration table");
    if (std::abs(m.preint_length_mm - spacing) > 1e-6 * spacing)
      throw std::invalid_argument("the pre-integration table is for slabs of " + std::to_string(m.preint_length_mm) +
                                  " mm but the slices are " + std::to_string(spacing) + " mm apart");
  }
  // One pixel of margin around each slab's cover polygon (at the far side of the box under
  // perspective) absorbs the rasterizer's sub-pixel rounding; the shader clips exactly.
  const double pixel_mm = 2.0 * frame.half_width / frame.width *
                          (frame.projection == Projection::Perspective ? frame.far_mm : 1.0);
  const SliceStack stack = covering_slices(extent, frame, spacing, pixel_mm);
  const std::vector<float> triangles = slice_triangles(stack);

  if (!m.target || m.target->width() != settings.width || m.target->height() != settings.height)
    m.target.emplace(*m.context, settings.width, settings.height);
  m.target->clear({0.f, 0.f, 0.f, 0.f});

  std::vector<std::string> defines;
  switch (settings.mode) {
    case FrameMode::Post: defines.push_back("MODE_POST"); break;
    case FrameMode::Preint: defines.push_back("MODE_PREINT"); break;
    case FrameMode::Preclass: defines.push_back("MODE_PRECLASS"); break;
    case FrameMode::Mip: defines.push_back("MODE_MIP"); break;
    case FrameMode::Iso: defines.push_back("MODE_ISO"); break;
  }
  if (m.has_tf && m.tf.two_d) defines.push_back("TF_2D");
  if (classifies && settings.shading) defines.push_back("SHADING");
  if (needs.gradients) defines.push_back("NEEDS_GRADIENT");
  const GLuint program = m.program(defines).id();

  auto loc = [&](const char* name) { return gl.GetUniformLocation(program, name); };
  const glm::mat4 world_to_clip = glm::mat4(frame.projection_matrix() * frame.view());
  gl.ProgramUniformMatrix4fv(program, loc("world_to_clip"), 1, GL_FALSE, glm::value_ptr(world_to_clip));
  gl.ProgramUniform3f(program, loc("box_extent_mm"), float(extent.x), float(extent.y), float(extent.z));
  gl.ProgramUniform3f(program, loc("eye_mm"), float(frame.eye.x), float(frame.eye.y), float(frame.eye.z));
  gl.ProgramUniform3f(program, loc("view_forward"), float(frame.forward.x), float(frame.forward.y), float(frame.forward.z));
  gl.ProgramUniform1i(program, loc("perspective"), frame.projection == Projection::Perspective);
  gl.ProgramUniform1f(program, loc("slice_spacing_mm"), float(spacing));
  gl.ProgramUniform1f(program, loc("back_slice_depth"), stack.depths.empty() ? 0.f : float(stack.depths.front()));
  gl.ProgramUniform1f(program, loc("front_slice_depth"), stack.depths.empty() ? 0.f : float(stack.depths.back()));
  gl.ProgramUniform1f(program, loc("tf_l0_mm"), float(m.tf.l0));
  gl.ProgramUniform1f(program, loc("preint_size"), float(m.preint_size));
  gl.ProgramUniform1f(program, loc("preint_gradient_bins"), float(m.preint_gradient_bins));
  gl.ProgramUniform1f(program, loc("preint_length_mm"), float(m.preint_length_mm));
  gl.ProgramUniform1f(program, loc("iso_value"), float(settings.iso_value));
  gl.ProgramUniform3f(program, loc("iso_color"), float(settings.iso_color.x), float(settings.iso_color.y), float(settings.iso_color.z));
  const glm::dvec3 light = light_direction(frame, settings.lighting);
  gl.ProgramUniform3f(program, loc("light_dir"), float(light.x), float(light.y), float(light.z));
  const BlinnPhong& l = settings.lighting;
  gl.ProgramUniform4f(program, loc("lighting"), float(l.ambient), float(l.diffuse), float(l.specular), float(l.shininess));
  gl.ProgramUniform2f(program, loc("tf_size"), m.tf.size.x, m.tf.size.y);

  gl.BindTextureUnit(kScalarUnit, m.scalar.id());
  gl.BindTextureUnit(kGradientUnit, m.gradient.id());
  gl.BindTextureUnit(kTfColorUnit, m.tf.color.id());
  gl.BindTextureUnit(kTfExtraUnit, m.tf.extra.id());
  const bool preint_3d = m.preint_gradient_bins > 1;
  gl.BindTextureUnit(kPreintUnit, preint_3d ? 0 : m.preint.id());
  gl.BindTextureUnit(kPreint3DUnit, preint_3d ? m.preint.id() : 0);
  gl.BindTextureUnit(kClassifiedUnit, m.classified.id());

  gl.NamedBufferData(m.vertex_buffer.id(), static_cast<GLsizeiptr>(triangles.size() * sizeof(float)), triangles.data(),
                     GL_STREAM_DRAW);
  m.target->bind();
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_CULL_FACE);
  gl.Enable(GL_BLEND);
  if (settings.mode == FrameMode::Mip) {
    gl.BlendEquation(GL_MAX);
    gl.BlendFunc(GL_ONE, GL_ONE);
  } else {
    gl.BlendEquation(GL_FUNC_ADD);
    gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied back to front, seed eq. 2.11
  }
  gl.UseProgram(program);
  gl.BindVertexArray(m.vertex_array.id());
  gl.DrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(triangles.size() / 3));
  gl.BindVertexArray(0);
  gl.UseProgram(0);
  gl.Disable(GL_BLEND);
  gl.BlendEquation(GL_FUNC_ADD);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl_error(gl, "drawing the slices");
  return {static_cast<int>(stack.depths.size()), spacing};
}

void SliceRenderer::finish() { impl_->gl->Finish(); }

RgbaImage SliceRenderer::read() const { return target().read(); }

void load_scene(SliceRenderer& renderer, const SceneData& scene, const FrameSettings& settings) {
  if (!scene.volume) throw std::invalid_argument("load_scene: the scene has no volume");
  renderer.set_volume(*scene.volume);
  if (scene.tf_2d) renderer.set_transfer_function(*scene.tf_2d);
  else if (scene.tf_1d) renderer.set_transfer_function(*scene.tf_1d);
  const SceneNeeds needs = scene_needs(settings, scene.tf_2d != nullptr);
  if (needs.gradients) {
    if (!scene.gradients) throw std::invalid_argument(std::string(mode_name(settings.mode)) + " with these settings needs gradients");
    renderer.set_gradients(*scene.gradients);
  }
  if (needs.preintegration_table) {
    if (!scene.preintegration) throw std::invalid_argument("preint needs a pre-integration table");
    renderer.set_preintegration(*scene.preintegration);
  }
  if (settings.mode == FrameMode::Preclass) renderer.set_classified_volume(preclassify(scene));
}

}  // namespace tfwb
