#include "render/slicer/slice_renderer.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "classify/analysis/brick_occupancy.h"
#include "classify/parallel.h"
#include "classify/tf/corrected_tf_table.h"
#include "render/gl/gl_api.h"
#include "render/gl/gl_context.h"
#include "render/gl/gl_error.h"
#include "render/gl/gl_objects.h"
#include "render/gl/render_target.h"
#include "render/gl/shader_program.h"
#include "render/optics.h"
#include "render/slicer/brick_boxes.h"
#include "render/slicer/half_angle.h"
#include "render/slicer/light_buffer.h"
#include "render/slicer/preclassification.h"
#include "render/slicer/slab_passes.h"
#include "render/slicer/slice_geometry.h"
#include "render/slicer/table_texture.h"

namespace tfwb {
namespace {

// Texture units, as slice.frag binds them.
enum Unit : GLuint {
  kScalarUnit = 0, kGradientUnit, kTfColorUnit, kTfExtraUnit, kPreintUnit, kClassifiedUnit, kPreint3DUnit,
  kLightBufferUnit, kLightMapUnit, kPreintIndirectUnit, kPreintIndirect3DUnit, kCompositedUnit, kCorrectedTfUnit, kPreintIntegralsUnit,
  kPreintIntegralsIndirectUnit
};

GlTexture make_volume_texture(const GlApi& gl, const Dims& dims, GLenum internal, GLenum format, GLenum type,
                             const void* data) {
  GLint max_size = 0;
  gl.GetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &max_size);
  for (std::size_t d : dims)
    if (d > static_cast<std::size_t>(max_size))
      throw std::invalid_argument("a volume edge of " + std::to_string(d) + " voxels exceeds this GL's 3D texture limit of " +
                                  std::to_string(max_size));
  GlTexture t = make_texture(gl, GL_TEXTURE_3D);
  const auto x = static_cast<GLsizei>(dims[0]), y = static_cast<GLsizei>(dims[1]), z = static_cast<GLsizei>(dims[2]);
  gl.TextureStorage3D(t.id(), 1, internal, x, y, z);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 1);  // rows are packed (16-bit rows of odd length are not 4-byte multiples)
  gl.TextureSubImage3D(t.id(), 0, 0, 0, 0, x, y, z, format, type, data);
  set_linear_clamped(gl, t.id());
  check_gl_error(gl, "uploading a volume texture");
  return t;
}

// The TF as two RGBA tables (colour and alpha; indirect and shading weight), 1D or 2D.
struct TfTextures {
  TableTexture color, extra;
  bool two_d = false;
  double l0 = 1.0;
  glm::vec2 size{0.f};
};

template <class Table>
TableUpload upload_tf_textures(const GlApi& gl, TfTextures& t, const Table& tf, bool two_d, std::size_t ns, std::size_t ng) {
  std::vector<float> color(tf.entries.size() * 4), extra(tf.entries.size() * 4);
  for (std::size_t i = 0; i < tf.entries.size(); ++i) {
    const TfSample& e = tf.entries[i];
    color[4 * i + 0] = e.color[0], color[4 * i + 1] = e.color[1], color[4 * i + 2] = e.color[2], color[4 * i + 3] = e.alpha;
    extra[4 * i + 0] = e.indirect[0], extra[4 * i + 1] = e.indirect[1], extra[4 * i + 2] = e.indirect[2], extra[4 * i + 3] = e.shading;
  }
  const TexelExtent extent{.x = ns, .y = two_d ? ng : 1};
  const TableUpload a = t.color.assign(gl, two_d ? 2 : 1, extent, color);
  const TableUpload b = t.extra.assign(gl, two_d ? 2 : 1, extent, extra);
  t.two_d = two_d;
  t.l0 = tf.l0;
  t.size = {static_cast<float>(ns), static_cast<float>(ng)};
  return {.texels = a.texels + b.texels, .reallocated = a.reallocated || b.reallocated};
}

}  // namespace

struct SliceRenderer::Impl {
  GlContext* context = nullptr;
  const GlApi* gl = nullptr;
  std::optional<RenderTarget> target;
  GlVertexArray vertex_array;
  GlBuffer vertex_buffer;
  std::map<std::string, GlProgram> programs;

  GlTexture scalar, gradient, classified;
  // The pre-integration table (2D for a 1D TF, 3D for a 2D TF) or the integrals (2D).
  TableTexture preint, preint_indirect;
  Dims dims{};
  glm::dvec3 spacing_mm{1.0};
  bool has_volume = false;
  double scalar_scale = 1.0;  // s per unit of the scalar texture (65535 / levels for a 16-bit one)
  Dims classified_dims{};
  TfTextures tf;
  bool has_tf = false;
  std::size_t preint_size = 0;
  std::size_t preint_gradient_bins = 0;  // 1: table for a 1D TF, > 1: for a 2D TF
  double preint_length_mm = 0.0;
  bool preint_integrals = false;  // PreintegrationTexture::integrals
  double preint_l0_mm = 0.0;

  // Empty-space skipping: the volume's brick ranges, where the TF's opacity is non-zero, and the
  // visible boxes for the last TF and mode asked for.
  std::optional<BrickRanges> bricks;
  std::optional<OpacityMask> tf_opacity;
  std::uint64_t tables_version = 0;  // bumped when the opacity mask or the preint table's nodes change
  // The TF's shading weight when all its entries have the same one: the shader then needs no
  // lookup for it (and preint no fetch of s at the slab's midpoint).
  std::optional<float> uniform_shading_weight;

  // The last 1D TF, for the table of its opacities corrected to the interior slabs' length,
  // built for the first frame that needs it and kept while the TF and the length stay.
  std::optional<TfTable1D> tf_1d;
  std::uint64_t tf_1d_version = 0;
  struct CorrectedTf {
    std::uint64_t tf_version = 0;
    double length_mm = 0.0;
    std::size_t entries = 0;  // 0: no table within the limits (the shader corrects per fragment)
    TableRead read = TableRead::Linear;
    TableTexture texture;
  };
  std::optional<CorrectedTf> corrected_tf;

  // The corrected table's entries for slabs of length_mm (0: none; correct per fragment).
  std::size_t corrected_tf_for(double length_mm) {
    if (!tf_1d) return 0;
    if (corrected_tf && corrected_tf->tf_version == tf_1d_version && corrected_tf->length_mm == length_mm)
      return corrected_tf->entries;
    if (!corrected_tf) corrected_tf.emplace();
    corrected_tf->tf_version = tf_1d_version;
    corrected_tf->length_mm = length_mm;
    corrected_tf->entries = 0;
    const std::optional<CorrectedTfTable> t = slab_corrected_tf_table(*tf_1d, length_mm);
    if (!t) return 0;
    corrected_tf->texture.assign(*gl, 1, TexelExtent{.x = t->size()}, t->rgba);
    corrected_tf->entries = t->size();
    corrected_tf->read = t->read;
    return corrected_tf->entries;
  }
  struct Occupancy {
    std::uint64_t tables_version = 0;
    RenderMode mode = RenderMode::Post;
    std::vector<Box> boxes;
    double visible_fraction = 1.0;
  };
  std::optional<Occupancy> occupancy;

  // One draw of a front-to-back frame: `count` vertices from `first` with `program`, the slabs
  // of one slice (or of a ring pass): `samples` along each ray it reaches.
  struct FrontToBackDraw {
    unsigned program = 0;
    int first = 0, count = 0;
    int samples = 1;
    bool writes_depth = true;  // false: the box's faces (render/slicer/slab_passes.h box_face_triangles)
  };
  int draw_front_to_back(const FrameSettings& settings, std::vector<float> xyz, const std::vector<FrontToBackDraw>& draws,
                         const std::vector<glm::dvec3>& mask, const glm::mat4& world_to_clip);

  // The bricks' visibility changes only with the TF's mask of non-zero opacity.
  void set_tf_opacity(OpacityMask mask) {
    if (tf_opacity == mask) return;
    tf_opacity = std::move(mask);
    ++tables_version;
  }

  // The visible boxes for `mode` (cached), or null when they cannot be found (a 2D TF without the
  // bricks' gradient ranges).
  const Occupancy* occupancy_for(RenderMode mode) {
    if (!bricks || !tf_opacity) return nullptr;
    if (occupancy && occupancy->tables_version == tables_version && occupancy->mode == mode) return &*occupancy;
    OccupancyOptions options;
    if (mode == RenderMode::Preint && preint_size >= 2) {
      // The table is read with linear filtering between its nodes, each integrating the TF from
      // its front to its back value; a 2D table's g is the mean of the slab's ends.
      // Integrals: the slab's window reaches up to a node spacing beyond its values, and the
      // interpolated integral one more into the bin it ends in.
      options.s_margin = (preint_integrals ? 2.0 : 1.0) / static_cast<double>(preint_size - 1);
      if (preint_gradient_bins > 1) {
        options.g_margin = 1.0 / static_cast<double>(preint_gradient_bins - 1);
        options.g_from_neighbours = true;
      }
    }
    if (tf_opacity->gradient_bins > 1 && bricks->g_min.empty()) return nullptr;
    const std::vector<std::uint8_t> visible = visible_bricks(*bricks, *tf_opacity, options);
    Occupancy o;
    o.tables_version = tables_version;
    o.mode = mode;
    o.boxes = visible_boxes(*bricks, visible, spacing_mm);
    o.visible_fraction = static_cast<double>(std::count(visible.begin(), visible.end(), 1)) / static_cast<double>(visible.size());
    occupancy = std::move(o);
    return &*occupancy;
  }

  // Lighting: as many light buffers as the last frame's model needed (0, 1 or 2), the light map
  // as a texture (the image it came from kept alive to recognise it) and a white one without.
  std::vector<LightBuffer> light_buffers;
  std::size_t last_light_buffer = 0;  // the one holding the last frame's final light
  std::shared_ptr<const RgbaImage> light_map_image;
  GlTexture light_map, white_map;

  const GlProgram& program(const std::vector<std::string>& defines, const std::string& fragment = "slice.frag.glsl") {
    std::string key = fragment + ":";
    for (const auto& d : defines) key += d + ";";
    auto it = programs.find(key);
    if (it == programs.end()) it = programs.emplace(key, build_program(*gl, "slice.vert.glsl", fragment, defines)).first;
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

int SliceRenderer::light_buffer_count() const { return static_cast<int>(impl_->light_buffers.size()); }

RgbaImage SliceRenderer::read_light_buffer() const {
  const Impl& m = *impl_;
  if (m.light_buffers.empty()) throw std::logic_error("SliceRenderer::read_light_buffer: the last frame was unlit");
  const GlApi& gl = *m.gl;
  const LightBuffer& b = m.light_buffers[m.last_light_buffer];
  b.bind();
  gl.PixelStorei(GL_PACK_ALIGNMENT, 4);
  RgbaImage bottom_up(b.size(), b.size());
  gl.ReadPixels(0, 0, b.size(), b.size(), GL_RGBA, GL_FLOAT, bottom_up.pixels.data());
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl_error(gl, "reading the light buffer back");
  RgbaImage image(b.size(), b.size());
  const std::size_t row = static_cast<std::size_t>(b.size()) * 4;
  for (int y = 0; y < b.size(); ++y)
    std::copy_n(bottom_up.pixels.data() + row * (b.size() - 1 - y), row, image.pixels.data() + row * y);
  return image;
}

const RenderTarget& SliceRenderer::target() const {
  if (!impl_->target) throw std::logic_error("SliceRenderer::target: nothing drawn yet");
  return *impl_->target;
}

void SliceRenderer::set_volume(const ScalarField& volume) {
  const GlApi& gl = *impl_->gl;
  if (volume.levels > 0 && volume.levels <= 65535) {
    // Exactly k / levels: k in 16 bits, which the shader scales back (scalar_scale).
    std::vector<std::uint16_t> k(volume.s.size());
    const float levels = static_cast<float>(volume.levels);
    parallel_for(0, k.size(), [&](std::size_t lo, std::size_t hi) {
      for (std::size_t i = lo; i < hi; ++i)
        k[i] = static_cast<std::uint16_t>(std::clamp(volume.s[i] * levels + 0.5f, 0.f, levels));
    }, 1 << 16);
    impl_->scalar = make_volume_texture(gl, volume.dims, GL_R16, GL_RED, GL_UNSIGNED_SHORT, k.data());
    impl_->scalar_scale = 65535.0 / volume.levels;
  } else {
    impl_->scalar = make_volume_texture(gl, volume.dims, GL_R32F, GL_RED, GL_FLOAT, volume.s.data());
    impl_->scalar_scale = 1.0;
  }
  impl_->dims = volume.dims;
  impl_->spacing_mm = volume.spacing_mm;
  impl_->has_volume = true;
  impl_->bricks = brick_ranges(volume.dims, volume.s);
  impl_->occupancy.reset();
}

void SliceRenderer::set_gradients(const GradientVolume& gradients) {
  impl_->gradient =
      make_volume_texture(*impl_->gl, gradients.dims, GL_RGBA32F, GL_RGBA, GL_FLOAT, gradients.texels.data()->data());
  if (impl_->bricks && impl_->bricks->volume_dims == gradients.dims) add_gradient_ranges(*impl_->bricks, gradients.texels);
  impl_->occupancy.reset();
}

void SliceRenderer::set_classified_volume(const std::vector<std::array<float, 4>>& rgba) {
  if (!impl_->has_volume || rgba.size() != impl_->dims[0] * impl_->dims[1] * impl_->dims[2])
    throw std::invalid_argument("set_classified_volume: set the volume first; the voxel counts must agree");
  impl_->classified = make_volume_texture(*impl_->gl, impl_->dims, GL_RGBA32F, GL_RGBA, GL_FLOAT, rgba.data()->data());
  impl_->classified_dims = impl_->dims;
}

namespace {

std::optional<float> uniform_shading_weight(const std::vector<TfSample>& entries) {
  if (entries.empty()) return std::nullopt;
  for (const TfSample& e : entries)
    if (e.shading != entries.front().shading) return std::nullopt;
  return entries.front().shading;
}

}  // namespace

TableUpload SliceRenderer::set_transfer_function(const TfTable1D& tf) {
  if (tf.size() < 2) throw std::invalid_argument("a 1D TF needs at least 2 entries");
  const TableUpload upload = upload_tf_textures(*impl_->gl, impl_->tf, tf, false, tf.size(), 1);
  if (!impl_->tf_1d || impl_->tf_1d->entries != tf.entries || impl_->tf_1d->l0 != tf.l0) {
    impl_->tf_1d = tf;
    ++impl_->tf_1d_version;
  }
  impl_->has_tf = true;
  impl_->uniform_shading_weight = uniform_shading_weight(tf.entries);
  impl_->set_tf_opacity(opacity_mask(tf));
  return upload;
}

TableUpload SliceRenderer::set_transfer_function(const TfTable2D& tf) {
  if (tf.value_bins < 2 || tf.gradient_bins < 2 || tf.entries.size() != tf.value_bins * tf.gradient_bins)
    throw std::invalid_argument("a 2D TF needs at least 2 x 2 entries and value_bins * gradient_bins of them");
  const TableUpload upload = upload_tf_textures(*impl_->gl, impl_->tf, tf, true, tf.value_bins, tf.gradient_bins);
  impl_->tf_1d.reset();
  impl_->has_tf = true;
  impl_->uniform_shading_weight = uniform_shading_weight(tf.entries);
  impl_->set_tf_opacity(opacity_mask(tf));
  return upload;
}

TableUpload SliceRenderer::set_preintegration(const PreintegrationTexture& table) {
  const std::size_t g = table.gradient_bins;
  if (table.integrals) {
    if (table.size < 2 || g < 1 || table.rgba.size() != table.size * g * 4 || !(table.l0_mm > 0.0))
      throw std::invalid_argument("pre-integration integrals need size >= 2, size x gradient_bins RGBA entries and a positive l0");
  } else if (table.size < 2 || g < 1 || table.rgba.size() != table.size * table.size * g * 4 ||
             !(table.segment_length_mm > 0.0)) {
    throw std::invalid_argument(
        "a pre-integration table needs size >= 2, size^2 x gradient_bins RGBA entries and a positive length");
  }
  if (!table.indirect_rgba.empty() && table.indirect_rgba.size() != table.rgba.size())
    throw std::invalid_argument("a pre-integration table's indirect channels must have as many entries as its RGBA");
  const GlApi& gl = *impl_->gl;
  // Table: x = s_front, y = s_back (and z = the gradient node for a 2D TF). Integrals: x = s,
  // y = the gradient node.
  const int dimensions = table.integrals || g == 1 ? 2 : 3;
  const TexelExtent extent = table.integrals ? TexelExtent{.x = table.size, .y = g, .z = 1}
                                             : TexelExtent{.x = table.size, .y = table.size, .z = g};
  TableUpload upload = impl_->preint.assign(gl, dimensions, extent, table.rgba);
  if (table.indirect_rgba.empty()) {
    impl_->preint_indirect.reset();
  } else {
    const TableUpload indirect = impl_->preint_indirect.assign(gl, dimensions, extent, table.indirect_rgba);
    upload.texels += indirect.texels;
    upload.reallocated = upload.reallocated || indirect.reallocated;
  }
  // The bricks' visibility in preint depends on the table's node spacing only.
  if (impl_->preint_size != table.size || impl_->preint_gradient_bins != g || impl_->preint_integrals != table.integrals)
    ++impl_->tables_version;
  impl_->preint_integrals = table.integrals;
  impl_->preint_l0_mm = table.l0_mm;
  impl_->preint_size = table.size;
  impl_->preint_gradient_bins = g;
  impl_->preint_length_mm = table.segment_length_mm;
  return upload;
}

namespace {

// The light map as a texture: rows flipped so that the image's row 0 is the top (largest v) of
// the light's view, premultiplied RGB, linear and clamped like the light buffer.
GlTexture make_light_map_texture(const GlApi& gl, const RgbaImage& image) {
  if (image.width <= 0 || image.height <= 0) throw std::invalid_argument("the light map is empty");
  GlTexture t = make_texture(gl, GL_TEXTURE_2D);
  gl.TextureStorage2D(t.id(), 1, GL_RGBA32F, image.width, image.height);
  RgbaImage bottom_up(image.width, image.height);
  const std::size_t row = static_cast<std::size_t>(image.width) * 4;
  for (int y = 0; y < image.height; ++y)
    std::copy_n(image.pixels.data() + row * (image.height - 1 - y), row, bottom_up.pixels.data() + row * y);
  gl.PixelStorei(GL_UNPACK_ALIGNMENT, 4);
  gl.TextureSubImage2D(t.id(), 0, 0, 0, image.width, image.height, GL_RGBA, GL_FLOAT, bottom_up.pixels.data());
  gl.TextureParameteri(t.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl.TextureParameteri(t.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  gl.TextureParameteri(t.id(), GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  gl.TextureParameteri(t.id(), GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  check_gl_error(gl, "uploading the light map");
  return t;
}

// The side of one pixel in mm at the far side of the box (perspective) or anywhere (orthographic).
double pixel_size_mm(const CameraFrame& frame) {
  return 2.0 * frame.half_width / frame.width * (frame.projection == Projection::Perspective ? frame.far_mm : 1.0);
}

// The polygon covering every ray through the box, in the plane of the front-most slice: where
// early ray termination's mask is drawn.
std::vector<glm::dvec3> whole_box_cover(const glm::dvec3& extent, const CameraFrame& frame, const SliceStack& stack,
                                        double margin_mm) {
  if (stack.depths.empty()) return {};
  const glm::dvec2 range = box_depth_range(extent, stack.axis);
  return box_cell_cover_polygon({-0.5 * extent, 0.5 * extent}, frame, stack.axis, stack.depths.back(), range.x, range.y,
                                margin_mm);
}

}  // namespace

// Early ray termination: the slices front to back under the "under" operator
// (C += (1 - A) C_i, A += (1 - A) alpha_i), each slice at its own depth with GL_GREATER (depth
// cleared to 0; slice.vert gives nearer slices smaller depths), and whenever the draws since the
// last check hold check_every_samples samples, a mask pass into the depth buffer alone sets
// saturated pixels to depth 1, where no later slice passes. `xyz` holds the draws' vertices;
// `mask` is the polygon the mask is drawn over (empty: the whole viewport). Returns the number
// of mask passes. `world_to_clip` is the eye's, for the mask polygon.
int SliceRenderer::Impl::draw_front_to_back(const FrameSettings& settings, std::vector<float> xyz,
                                             const std::vector<FrontToBackDraw>& draws,
                                             const std::vector<glm::dvec3>& mask, const glm::mat4& world_to_clip) {
  Impl& m = *this;
  const GlApi& gl = *m.gl;
  // One vertex buffer: the draws', then the mask's triangles.
  const int mask_first = static_cast<int>(xyz.size() / 3);
  const bool clip_space_mask = mask.empty();  // a clip-space triangle over the viewport
  if (clip_space_mask) {
    for (float v : {-1.f, -1.f, 0.f, 3.f, -1.f, 0.f, -1.f, 3.f, 0.f}) xyz.push_back(v);
  } else {
    for (std::size_t i = 1; i + 1 < mask.size(); ++i)
      for (const glm::dvec3* p : {&mask[0], &mask[i], &mask[i + 1]})
        for (int c = 0; c < 3; ++c) xyz.push_back(static_cast<float>((*p)[c]));
  }
  const int mask_count = static_cast<int>(xyz.size() / 3) - mask_first;
  gl.NamedBufferData(m.vertex_buffer.id(), static_cast<GLsizeiptr>(xyz.size() * sizeof(float)), xyz.data(), GL_STREAM_DRAW);

  const GLuint mask_program = m.program({}, "saturated_mask.frag.glsl").id();
  const glm::mat4 mask_to_clip = clip_space_mask ? glm::mat4(1.f) : world_to_clip;
  gl.ProgramUniformMatrix4fv(mask_program, gl.GetUniformLocation(mask_program, "world_to_clip"), 1, GL_FALSE,
                             glm::value_ptr(mask_to_clip));
  gl.ProgramUniform1f(mask_program, gl.GetUniformLocation(mask_program, "saturated_opacity"),
                      static_cast<float>(settings.early_termination.opacity));

  m.target->bind();
  gl.ClearDepth(0.0);
  gl.Clear(GL_DEPTH_BUFFER_BIT);
  gl.ClearDepth(1.0);
  gl.Enable(GL_DEPTH_TEST);
  gl.DepthMask(GL_TRUE);
  int checks = 0, samples_since_check = 0;
  // Consecutive draws of one program and adjacent vertices go out as one.
  FrontToBackDraw pending;
  const auto flush = [&] {
    if (pending.count == 0) return;
    m.target->bind();
    gl.DepthFunc(GL_GREATER);
    gl.DepthMask(pending.writes_depth ? GL_TRUE : GL_FALSE);
    gl.Enable(GL_BLEND);
    gl.BlendEquation(GL_FUNC_ADD);
    gl.BlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);
    gl.UseProgram(pending.program);
    gl.DrawArrays(GL_TRIANGLES, pending.first, pending.count);
    gl.DepthMask(GL_TRUE);
    pending.count = 0;
  };
  for (std::size_t i = 0; i < draws.size(); ++i) {
    const FrontToBackDraw& d = draws[i];
    if (pending.count > 0 && (d.program != pending.program || d.first != pending.first + pending.count)) flush();
    if (d.count > 0) {
      if (pending.count == 0) pending = d;
      else pending.count += d.count;
    }
    samples_since_check += d.samples;
    if (samples_since_check < settings.early_termination.check_every_samples || i + 1 == draws.size()) continue;
    flush();
    samples_since_check = 0;
    // The mask: the colour so far is sampled, the depth alone is written.
    m.target->bind_depth_only();
    gl.Disable(GL_BLEND);
    gl.DepthFunc(GL_ALWAYS);
    gl.BindTextureUnit(kCompositedUnit, m.target->texture_name());
    gl.UseProgram(mask_program);
    gl.DrawArrays(GL_TRIANGLES, mask_first, mask_count);
    gl.BindTextureUnit(kCompositedUnit, 0);
    ++checks;
  }
  flush();
  gl.DepthFunc(GL_LESS);
  return checks;
}

FrameInfo SliceRenderer::draw(const FrameSettings& settings) {
  Impl& m = *impl_;
  const GlApi& gl = *m.gl;
  if (!m.has_volume) throw std::invalid_argument("no volume loaded");
  const bool classifies = tfwb::classifies(settings.mode);
  if (classifies && !m.has_tf) throw std::invalid_argument(std::string(mode_name(settings.mode)) + " needs a transfer function");
  const SceneNeeds needs = scene_needs(settings, m.has_tf && m.tf.two_d);
  if (needs.gradients && !m.gradient) throw std::invalid_argument(std::string(mode_name(settings.mode)) + " with these settings needs gradients");
  if (settings.mode == RenderMode::Preclass && (!m.classified || m.classified_dims != m.dims))
    throw std::invalid_argument("preclass needs the pre-classified voxels (set_classified_volume)");
  const bool lit = settings.light.enabled();
  const bool translucent = settings.light.model == LightingModel::Translucent;
  if (lit && settings.mode != RenderMode::Post && settings.mode != RenderMode::Preint)
    throw std::invalid_argument(std::string("lighting works in the post and preint modes, not in ") + mode_name(settings.mode));

  const glm::dvec3 extent{m.dims[0] * m.spacing_mm.x, m.dims[1] * m.spacing_mm.y, m.dims[2] * m.spacing_mm.z};
  const CameraFrame frame = make_camera_frame(settings.camera, extent, m.spacing_mm, settings.width, settings.height);
  const double sample_spacing = sample_spacing_mm(settings, extent, m.spacing_mm);
  const int samples_per_slab = effective_samples_per_slab(settings, extent, m.spacing_mm);
  const double view_spacing = sample_spacing * samples_per_slab;  // slice_spacing_mm
  if (settings.mode == RenderMode::Preint) {
    if (!m.preint) throw std::invalid_argument("preint needs a pre-integration table");
    if ((m.preint_gradient_bins > 1) != m.tf.two_d)
      throw std::invalid_argument(m.tf.two_d ? "preint with a 2D TF needs a table or integrals per gradient node"
                                             : "preint with a 1D TF needs a 2D pre-integration table or one row of integrals");
    if (m.preint_integrals) {
      if (std::abs(m.preint_l0_mm - m.tf.l0) > 1e-9 * m.tf.l0)
        throw std::invalid_argument("the pre-integration integrals are for l0 = " + std::to_string(m.preint_l0_mm) +
                                    " mm but the TF's l0 is " + std::to_string(m.tf.l0) + " mm");
    } else if (std::abs(m.preint_length_mm - sample_spacing) > 1e-6 * sample_spacing)
      throw std::invalid_argument("the pre-integration table is for slabs of " + std::to_string(m.preint_length_mm) +
                                  " mm but the samples are " + std::to_string(sample_spacing) + " mm apart (slices " +
                                  std::to_string(view_spacing) + " mm apart, " + std::to_string(samples_per_slab) +
                                  " per slab)");
    if (translucent && !m.preint_indirect)
      throw std::invalid_argument("translucent preint needs the pre-integration table's indirect channels");
  }
  std::optional<HalfAngleSlicing> half_angle;
  if (lit && frame.projection == Projection::Perspective &&
      glm::all(glm::lessThan(glm::abs(frame.eye), 0.5 * extent)))
    throw std::invalid_argument("shadows and translucency need the eye outside the volume (half-angle slices cannot "
                                "start at an eye inside the box)");
  if (lit) half_angle = half_angle_slicing(settings, frame, extent, view_spacing);
  const double spacing = lit ? half_angle->slice_spacing_mm : view_spacing;
  const glm::dvec3 axis = lit ? half_angle->axis : -frame.forward;
  // One pixel of margin around each slab's cover polygon (at the far side of the box under
  // perspective) absorbs the rasterizer's sub-pixel rounding; the shader clips exactly.
  const SliceStack stack = covering_slices_along(extent, frame, axis, spacing, pixel_size_mm(frame));

  const EarlyRayTermination& termination = settings.early_termination;
  const bool front_to_back = !lit && classifies && termination.enabled;
  // Post interior slabs of a 1D TF all have the slab length: their opacities can come corrected
  // to it from a table (FrameSettings::corrected_tf_table), if the frame has the three passes.
  const bool passes_fit = !lit && settings.interior_slabs && frame.projection == Projection::Orthographic;
  const bool table_fits = passes_fit && settings.corrected_tf_table && settings.mode == RenderMode::Post && m.has_tf && !m.tf.two_d;
  // The table's entries (0: none), built only for a frame that asks (it is kept).
  const auto corrected_table = [&] {
    return m.corrected_tf_for(spacing / samples_per_slab / std::abs(glm::dot(frame.forward, axis)));
  };

  // Empty-space skipping: unlit post / preint / preclass frames whose slices all stand in front
  // of the eye (an eye inside the box has a frustum-wide last slice). Above 90 % of the bricks
  // visible, only unshaded frames with the corrected table: their passes pay even then (6-8 %
  // on Marschner-Lobb, all visible), where shaded ones and whole slices lost (docs/speed.md).
  FrameInfo info{static_cast<int>(stack.depths.size()), spacing};
  info.samples_per_slab = samples_per_slab;
  std::optional<SlicePolygons> skipped;
  const bool eye_cuts_box = stack.last_is_frustum_section;
  if (!lit && classifies && !eye_cuts_box && settings.skipping != EmptySpaceSkipping::Off) {
    if (const Impl::Occupancy* occupancy = m.occupancy_for(settings.mode)) {
      info.visible_brick_fraction = occupancy->visible_fraction;
      if (settings.skipping == EmptySpaceSkipping::On || occupancy->visible_fraction <= 0.9 ||
          (table_fits && !settings.shading && corrected_table() > 0)) {
        skipped = box_slice_polygons(extent, frame, stack, occupancy->boxes, pixel_size_mm(frame));
        info.skipped_empty_space = true;
      }
    }
  }
  // Only with skipping: whole slices, which need no depth test otherwise, were measured to lose
  // 1-4 % with the passes (docs/speed.md).
  const bool slab_passes = passes_fit && skipped.has_value();
  const std::size_t corrected_entries = slab_passes && table_fits ? corrected_table() : 0;
  info.corrected_tf_entries = corrected_entries;
  // With every brick visible the rings come from the box's faces (render/slicer/slab_passes.h).
  const bool ring_faces = slab_passes && info.visible_brick_fraction >= 1.0;
  info.rings_from_box_faces = ring_faces;
  info.corrected_tf_nearest = corrected_entries > 0 && m.corrected_tf->read == TableRead::Nearest;

  if (!m.target || m.target->width() != settings.width || m.target->height() != settings.height)
    m.target.emplace(*m.context, settings.width, settings.height);
  m.target->clear({0.f, 0.f, 0.f, 0.f});

  std::vector<std::string> defines;
  switch (settings.mode) {
    case RenderMode::Post: defines.push_back("MODE_POST"); break;
    case RenderMode::Preint: defines.push_back("MODE_PREINT"); break;
    case RenderMode::Preclass: defines.push_back("MODE_PRECLASS"); break;
    case RenderMode::Mip: defines.push_back("MODE_MIP"); break;
    case RenderMode::Iso: defines.push_back("MODE_ISO"); break;
  }
  if (m.has_tf && m.tf.two_d) defines.push_back("TF_2D");
  if (settings.mode == RenderMode::Preint && m.preint_integrals) defines.push_back("PREINT_INTEGRALS");
  if (classifies && settings.shading) defines.push_back("SHADING");
  if (classifies && settings.shading && settings.surface_scalar) defines.push_back("SURFACE_SCALAR");
  if (needs.gradients) defines.push_back("NEEDS_GRADIENT");
  if (classifies && settings.shading && m.uniform_shading_weight) defines.push_back("UNIFORM_SHADING_WEIGHT");
  if (front_to_back && (!(termination.opacity > 0.0 && termination.opacity <= 1.0) || termination.check_every_samples < 1))
    throw std::invalid_argument("early ray termination needs an opacity in (0, 1] and checks every >= 1 samples");
  if (skipped || front_to_back || slab_passes) defines.push_back("SLICE_DEPTH_ORDER");
  if (samples_per_slab > 1) defines.push_back("SLAB_SAMPLES " + std::to_string(samples_per_slab));
  if (lit) {
    if (translucent) defines.push_back("TRANSLUCENT");
    if (half_angle->point_light) defines.push_back("POINT_LIGHT");
  }
  std::vector<std::string> eye_defines = defines;
  if (lit) eye_defines.push_back("EYE_LIT");
  if (frame.projection == Projection::Perspective) eye_defines.push_back("PERSPECTIVE");
  // The eye's program (the three passes use variants of their own).
  const GLuint program = slab_passes ? 0 : m.program(eye_defines).id();

  // The uniforms every pass shares; `rays` is the frame whose rays the pass follows (the eye's,
  // or the light's in the light pass).
  const glm::dvec3 light = lit ? half_angle->light_direction : light_direction(frame, settings.lighting);
  const glm::mat4 light_world_to_clip =
      lit ? glm::mat4(half_angle->light_frame.projection_matrix() * half_angle->light_frame.view()) : glm::mat4(1.f);
  auto set_uniforms = [&](GLuint prog, const CameraFrame& rays) {
    auto loc = [&](const char* name) { return gl.GetUniformLocation(prog, name); };
    const glm::mat4 world_to_clip = glm::mat4(rays.projection_matrix() * rays.view());
    gl.ProgramUniformMatrix4fv(prog, loc("world_to_clip"), 1, GL_FALSE, glm::value_ptr(world_to_clip));
    gl.ProgramUniform3f(prog, loc("box_extent_mm"), float(extent.x), float(extent.y), float(extent.z));
    gl.ProgramUniform3f(prog, loc("inv_box_extent_mm"), float(1.0 / extent.x), float(1.0 / extent.y), float(1.0 / extent.z));
    gl.ProgramUniform3f(prog, loc("eye_mm"), float(rays.eye.x), float(rays.eye.y), float(rays.eye.z));
    const glm::dvec3& f = rays.forward;
    gl.ProgramUniform3f(prog, loc("view_forward"), float(f.x), float(f.y), float(f.z));
    // The shader's inverse_direction() and step_length() for the orthographic rays, once per pass.
    auto inverse = [](double c) { return float(1.0 / (std::abs(c) > 1e-20 ? c : 1e-20)); };
    gl.ProgramUniform3f(prog, loc("view_forward_inv"), inverse(f.x), inverse(f.y), inverse(f.z));
    gl.ProgramUniform1f(prog, loc("view_step_length_mm"), float(spacing / std::abs(glm::dot(f, axis))));
    const glm::dvec3 half_vector = blinn_phong_half_vector(light, f);
    gl.ProgramUniform3f(prog, loc("view_half_vector"), float(half_vector.x), float(half_vector.y), float(half_vector.z));
    gl.ProgramUniform1f(prog, loc("scalar_scale"), float(m.scalar_scale));
    gl.ProgramUniform3f(prog, loc("slice_axis"), float(axis.x), float(axis.y), float(axis.z));
    gl.ProgramUniform1f(prog, loc("slice_spacing_mm"), float(spacing));
    gl.ProgramUniform1f(prog, loc("min_slice_depth"), stack.depths.empty() ? 0.f : float(stack.depths.front()));
    gl.ProgramUniform1f(prog, loc("max_slice_depth"), stack.depths.empty() ? 0.f : float(stack.depths.back()));
    gl.ProgramUniform1f(prog, loc("slice_count"), float(stack.depths.size()));
    gl.ProgramUniform1f(prog, loc("inv_tf_l0_mm"), float(1.0 / m.tf.l0));
    gl.ProgramUniform1f(prog, loc("preint_size"), float(m.preint_size));
    gl.ProgramUniform1f(prog, loc("preint_gradient_bins"), float(m.preint_gradient_bins));
    gl.ProgramUniform1f(prog, loc("preint_length_mm"), float(m.preint_length_mm));
    gl.ProgramUniform1f(prog, loc("preint_node_spacing"), m.preint_size > 1 ? float(1.0 / double(m.preint_size - 1)) : 0.f);
    gl.ProgramUniform1f(prog, loc("iso_value"), float(settings.iso_value));
    gl.ProgramUniform3f(prog, loc("iso_color"), float(settings.iso_color.x), float(settings.iso_color.y), float(settings.iso_color.z));
    gl.ProgramUniform3f(prog, loc("light_dir"), float(light.x), float(light.y), float(light.z));
    const BlinnPhong& l = settings.lighting;
    gl.ProgramUniform4f(prog, loc("lighting"), float(l.ambient), float(l.diffuse), float(l.specular), float(l.shininess));
    gl.ProgramUniform2f(prog, loc("tf_size"), m.tf.size.x, m.tf.size.y);
    gl.ProgramUniform1f(prog, loc("tf_shading_weight"), m.uniform_shading_weight.value_or(1.f));
    if (!lit) return;
    const HalfAngleSlicing& h = *half_angle;
    const LightingSettings& ls = settings.light;
    gl.ProgramUniformMatrix4fv(prog, loc("light_world_to_clip"), 1, GL_FALSE, glm::value_ptr(light_world_to_clip));
    gl.ProgramUniform3f(prog, loc("light_pos_mm"), float(h.light_position_mm.x), float(h.light_position_mm.y),
                        float(h.light_position_mm.z));
    gl.ProgramUniform3f(prog, loc("light_color"), float(ls.color.x), float(ls.color.y), float(ls.color.z));
    const float texel = 1.f / static_cast<float>(h.light_frame.width);
    gl.ProgramUniform2f(prog, loc("light_buffer_texel"), texel, texel);
    gl.ProgramUniform1f(prog, loc("light_half_extent"), float(h.light_frame.half_width));
    gl.ProgramUniform1f(prog, loc("blur_tan_half"), float(std::tan(0.5 * ls.blur_angle_deg * std::numbers::pi / 180.0)));
    gl.ProgramUniform1f(prog, loc("phase_g"), float(ls.phase_g));
  };
  if (program) set_uniforms(program, frame);

  gl.BindTextureUnit(kScalarUnit, m.scalar.id());
  gl.BindTextureUnit(kGradientUnit, m.gradient.id());
  gl.BindTextureUnit(kTfColorUnit, m.tf.color.id());
  gl.BindTextureUnit(kTfExtraUnit, m.tf.extra.id());
  const bool integrals = m.preint_integrals;
  const bool preint_3d = !integrals && m.preint_gradient_bins > 1;
  const bool preint_2d = !integrals && m.preint_gradient_bins == 1;
  gl.BindTextureUnit(kPreintUnit, preint_2d ? m.preint.id() : 0);
  gl.BindTextureUnit(kPreint3DUnit, preint_3d ? m.preint.id() : 0);
  gl.BindTextureUnit(kPreintIndirectUnit, preint_2d ? m.preint_indirect.id() : 0);
  gl.BindTextureUnit(kPreintIndirect3DUnit, preint_3d ? m.preint_indirect.id() : 0);
  gl.BindTextureUnit(kPreintIntegralsUnit, integrals ? m.preint.id() : 0);
  gl.BindTextureUnit(kPreintIntegralsIndirectUnit, integrals ? m.preint_indirect.id() : 0);
  gl.BindTextureUnit(kClassifiedUnit, m.classified.id());

  // Only what the frame needs: no light buffer unlit, one for shadows, two for translucency.
  const std::size_t buffer_count = !lit ? 0 : translucent ? 2 : 1;
  const int buffer_size = lit ? half_angle->light_frame.width : 0;
  if (m.light_buffers.size() != buffer_count || (buffer_count > 0 && m.light_buffers.front().size() != buffer_size)) {
    m.light_buffers.clear();
    for (std::size_t i = 0; i < buffer_count; ++i) m.light_buffers.emplace_back(gl, buffer_size);
  }

  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_CULL_FACE);
  gl.BindVertexArray(m.vertex_array.id());
  // The three passes' programs (render/slicer/slab_passes.h), each with the uniforms set.
  const auto pass_program = [&](const char* define) {
    std::vector<std::string> d = eye_defines;
    d.push_back(define);
    if (ring_faces && std::string_view(define) != "SLAB_INTERIOR") d.push_back("RING_FACES");
    const bool corrected = corrected_entries > 0 && std::string_view(define) == "SLAB_INTERIOR";
    if (corrected) d.push_back("CORRECTED_TF");
    if (corrected && m.corrected_tf->read == TableRead::Nearest) d.push_back("CORRECTED_TF_NEAREST");
    const GLuint p = m.program(d).id();
    set_uniforms(p, frame);
    if (corrected) {
      gl.ProgramUniform1f(p, gl.GetUniformLocation(p, "corrected_tf_size"), static_cast<float>(corrected_entries));
      gl.BindTextureUnit(kCorrectedTfUnit, m.corrected_tf->texture.id());
    }
    return p;
  };
  // The pieces overlap by an eighth of a pixel: far more than the rasterizer's rounding.
  // With ring_faces, the rings are the box's faces (render/slicer/slab_passes.h box_face_triangles).
  const auto split_passes = [&] {
    SlabPassTriangles passes = split_slab_passes(extent, stack, *skipped, pixel_size_mm(frame) / 8.0);
    if (ring_faces) {
      passes.entry_ring = box_face_triangles(extent, frame.forward, true);
      passes.exit_ring = box_face_triangles(extent, frame.forward, false);
    }
    return passes;
  };
  if (!lit && front_to_back) {
    // Front to back: the slices nearest first, or the three passes in reverse (the entry ring,
    // the interiors nearest first, the exit ring).
    std::vector<float> xyz;
    std::vector<Impl::FrontToBackDraw> draws;
    const auto add = [&](GLuint p, const std::vector<float>& from, std::size_t first_vertex, std::size_t end_vertex) {
      draws.push_back({p, static_cast<int>(xyz.size() / 3), static_cast<int>(end_vertex - first_vertex), samples_per_slab});
      xyz.insert(xyz.end(), from.begin() + 3 * first_vertex, from.begin() + 3 * end_vertex);
    };
    if (slab_passes) {
      SlabPassTriangles passes = split_passes();
      add(pass_program("SLAB_ENTRY"), passes.entry_ring, 0, passes.entry_ring.size() / 3);
      if (ring_faces) draws.back().writes_depth = false;
      const GLuint interior = pass_program("SLAB_INTERIOR");
      for (std::size_t k = passes.interior_first.size() - 1; k-- > 0;)
        add(interior, passes.interior, passes.interior_first[k], passes.interior_first[k + 1]);
      add(pass_program("SLAB_EXIT"), passes.exit_ring, 0, passes.exit_ring.size() / 3);
      if (ring_faces) draws.back().writes_depth = false;
      info.interior_slab_passes = true;
    } else {
      const SliceTriangles slices = skipped ? slice_triangle_ranges(*skipped) : slice_triangle_ranges(stack);
      for (std::size_t i = slices.first.size(); i-- > 0;)
        add(program, slices.xyz, slices.first[i], slices.first[i] + slices.count[i]);
    }
    info.termination_checks = m.draw_front_to_back(
        settings, std::move(xyz), draws,
        eye_cuts_box ? std::vector<glm::dvec3>{} : whole_box_cover(extent, frame, stack, pixel_size_mm(frame)),
        glm::mat4(frame.projection_matrix() * frame.view()));
  } else if (!lit) {
    // Back to front: whole slices, skipping's polygons, or those cut for the three passes
    // (render/slicer/slab_passes.h: the exit ring's triangles, the interior's, the entry ring's).
    std::vector<float> triangles;
    int exit_vertices = 0, interior_vertices = 0;
    if (slab_passes) {
      SlabPassTriangles passes = split_passes();
      exit_vertices = static_cast<int>(passes.exit_ring.size() / 3);
      interior_vertices = static_cast<int>(passes.interior.size() / 3);
      triangles = std::move(passes.exit_ring);
      triangles.insert(triangles.end(), passes.interior.begin(), passes.interior.end());
      triangles.insert(triangles.end(), passes.entry_ring.begin(), passes.entry_ring.end());
      info.interior_slab_passes = true;
    } else {
      triangles = skipped ? slice_triangle_ranges(*skipped).xyz : slice_triangles(stack);
    }
    const int vertices = static_cast<int>(triangles.size() / 3);
    gl.NamedBufferData(m.vertex_buffer.id(), static_cast<GLsizeiptr>(triangles.size() * sizeof(float)), triangles.data(),
                       GL_STREAM_DRAW);
    m.target->bind();
    if (skipped) {
      // The polygons of one slice overlap; each slice has its own depth value (slice.vert), nearer
      // for later slices, so a pixel takes each slice's slab once (in the three passes: in the
      // first pass that reaches it).
      gl.Enable(GL_DEPTH_TEST);
      gl.DepthFunc(GL_LESS);
      gl.DepthMask(GL_TRUE);
    }
    gl.Enable(GL_BLEND);
    if (settings.mode == RenderMode::Mip) {
      gl.BlendEquation(GL_MAX);
      gl.BlendFunc(GL_ONE, GL_ONE);
    } else {
      gl.BlendEquation(GL_FUNC_ADD);
      gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // premultiplied back to front, seed eq. 2.11
    }
    if (!slab_passes) {
      gl.UseProgram(program);
      gl.DrawArrays(GL_TRIANGLES, 0, vertices);
    } else {
      const auto pass = [&](const char* define, int first, int count) {
        gl.UseProgram(pass_program(define));
        // The faces draw each pixel's entry or exit slab once, at no slice's depth.
        const bool faces = ring_faces && std::string_view(define) != "SLAB_INTERIOR";
        if (faces) gl.Disable(GL_DEPTH_TEST);
        if (count > 0) gl.DrawArrays(GL_TRIANGLES, first, count);
        if (faces) gl.Enable(GL_DEPTH_TEST);
      };
      const int entry_first = exit_vertices + interior_vertices;
      pass("SLAB_EXIT", 0, exit_vertices);
      pass("SLAB_INTERIOR", exit_vertices, interior_vertices);
      pass("SLAB_ENTRY", entry_first, vertices - entry_first);
    }
  } else {
    // Half-angle slicing (seed 16.4): per slice from the light's side, the eye pass lit by the
    // light buffer, then the light pass attenuating it for the next slice.
    const HalfAngleSlicing& h = *half_angle;
    const SliceStack light_stack = covering_slices_along(extent, h.light_frame, axis, spacing, pixel_size_mm(h.light_frame));
    SliceTriangles eye = slice_triangle_ranges(stack);
    const SliceTriangles light_slices = slice_triangle_ranges(light_stack);
    // One vertex buffer: the eye's slices, the light's slices, and a clip-space triangle that
    // covers the light buffer (for initialising it from a light map).
    const int light_base = static_cast<int>(eye.xyz.size() / 3);
    eye.xyz.insert(eye.xyz.end(), light_slices.xyz.begin(), light_slices.xyz.end());
    const int init_first = static_cast<int>(eye.xyz.size() / 3);
    for (float v : {-1.f, -1.f, 0.f, 3.f, -1.f, 0.f, -1.f, 3.f, 0.f}) eye.xyz.push_back(v);
    gl.NamedBufferData(m.vertex_buffer.id(), static_cast<GLsizeiptr>(eye.xyz.size() * sizeof(float)), eye.xyz.data(),
                       GL_STREAM_DRAW);

    const LightingSettings& ls = settings.light;
    if (ls.light_map && m.light_map_image != ls.light_map) {
      m.light_map = make_light_map_texture(gl, *ls.light_map);
      m.light_map_image = ls.light_map;
    }
    if (!m.white_map) m.white_map = make_light_map_texture(gl, [] {
      RgbaImage white(1, 1);
      std::fill(white.pixels.begin(), white.pixels.end(), 1.f);
      return white;
    }());
    gl.BindTextureUnit(kLightMapUnit, ls.light_map ? m.light_map.id() : m.white_map.id());

    // The light buffers start as the light: its colour (times the map), optical depth 0.
    if (ls.light_map) {
      std::vector<std::string> init_defines{"LIGHT_INIT"};
      if (translucent) init_defines.push_back("TRANSLUCENT");
      const GLuint init = m.program(init_defines).id();
      const glm::mat4 identity(1.f);
      gl.ProgramUniformMatrix4fv(init, gl.GetUniformLocation(init, "world_to_clip"), 1, GL_FALSE, glm::value_ptr(identity));
      gl.ProgramUniform3f(init, gl.GetUniformLocation(init, "light_color"), float(ls.color.x), float(ls.color.y),
                          float(ls.color.z));
      const float texel = 1.f / static_cast<float>(buffer_size);
      gl.ProgramUniform2f(init, gl.GetUniformLocation(init, "light_buffer_texel"), texel, texel);
      gl.Disable(GL_BLEND);
      gl.UseProgram(init);
      for (const LightBuffer& b : m.light_buffers) {
        b.bind();
        gl.DrawArrays(GL_TRIANGLES, init_first, 3);
      }
    } else {
      for (const LightBuffer& b : m.light_buffers) {
        b.bind();
        // Translucent: the indirect light as optical depth, -ln of its intensity.
        auto channel = [&](double c) { return translucent ? float(-std::log(std::max(c, 1e-30))) : float(c); };
        gl.ClearColor(channel(ls.color.x), channel(ls.color.y), channel(ls.color.z), 0.f);
        gl.Clear(GL_COLOR_BUFFER_BIT);
      }
    }

    std::vector<std::string> light_defines = defines;
    light_defines.push_back("LIGHT_PASS");
    if (h.light_frame.projection == Projection::Perspective) light_defines.push_back("PERSPECTIVE");
    const GLuint light_program = m.program(light_defines).id();
    set_uniforms(light_program, h.light_frame);
    const GLint slice_index_location = gl.GetUniformLocation(light_program, "slice_index");
    const GLint copy_only_location = gl.GetUniformLocation(light_program, "copy_only");
    gl.ProgramUniform1i(light_program, copy_only_location, 0);
    gl.BlendEquation(GL_FUNC_ADD);
    std::size_t current = 0;
    const std::size_t n = stack.depths.size();
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = n - 1 - i;  // the light's front to back: largest depth first
      m.target->bind();
      gl.Enable(GL_BLEND);
      if (h.eye_front_to_back)
        gl.BlendFunc(GL_ONE_MINUS_DST_ALPHA, GL_ONE);  // under: C += (1 - A) C_i, A += (1 - A) alpha_i
      else
        gl.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // over, back to front
      gl.UseProgram(program);
      gl.BindTextureUnit(kLightBufferUnit, m.light_buffers[current].texture());
      if (eye.count[k] > 0) gl.DrawArrays(GL_TRIANGLES, eye.first[k], eye.count[k]);
      if (i + 1 == n) break;  // no slice left to light

      gl.UseProgram(light_program);
      gl.ProgramUniform1i(light_program, slice_index_location, static_cast<GLint>(k));
      const int first = light_base + light_slices.first[k], count = light_slices.count[k];
      if (!translucent) {
        // The slab's optical depth along each light ray adds to the buffer's; the colour stays.
        m.light_buffers[0].bind();
        gl.BindTextureUnit(kLightBufferUnit, 0);
        gl.BlendFuncSeparate(GL_ZERO, GL_ONE, GL_ONE, GL_ONE);
        if (count > 0) gl.DrawArrays(GL_TRIANGLES, first, count);
      } else {
        // Ping-pong: read the current buffer, write the next. The next one still holds the state
        // before the previous slice, which changed only under that slice's polygon: copying the
        // current buffer there first, then drawing this slice, makes the next buffer whole.
        const std::size_t next = 1 - current;
        m.light_buffers[next].bind();
        gl.Disable(GL_BLEND);
        gl.BindTextureUnit(kLightBufferUnit, m.light_buffers[current].texture());
        if (i > 0 && light_slices.count[k + 1] > 0) {
          gl.ProgramUniform1i(light_program, copy_only_location, 1);
          gl.DrawArrays(GL_TRIANGLES, light_base + light_slices.first[k + 1], light_slices.count[k + 1]);
          gl.ProgramUniform1i(light_program, copy_only_location, 0);
        }
        if (count > 0) gl.DrawArrays(GL_TRIANGLES, first, count);
        current = next;
      }
    }
    gl.BindTextureUnit(kLightBufferUnit, 0);
    m.last_light_buffer = current;
  }
  gl.BindVertexArray(0);
  gl.UseProgram(0);
  gl.Disable(GL_DEPTH_TEST);
  gl.Disable(GL_BLEND);
  gl.BlendEquation(GL_FUNC_ADD);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  check_gl_error(gl, "drawing the slices");
  return info;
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
    if (needs.preintegration_indirect && scene.preintegration->indirect_rgba.empty())
      throw std::invalid_argument("translucent preint needs the pre-integration table's indirect channels");
    renderer.set_preintegration(*scene.preintegration);
  }
  if (settings.mode == RenderMode::Preclass) renderer.set_classified_volume(preclassify(scene));
}

}  // namespace tfwb
