// The slice renderer's pre-integration textures (render/slicer/preint_textures.h).
#include "render/slicer/preint_textures.h"

#include <cmath>
#include <span>
#include <stdexcept>

#include "classify/tf/optical_model.h"

namespace tfwb {

float preint_texel_a(float alpha, double depth) {
  if (!(depth > kPreintKneeDepth)) return alpha;
  const double knee = std::exp(-kPreintKneeDepth);
  return static_cast<float>(1.0 - knee + (depth - kPreintKneeDepth) * knee);
}

namespace {

// Entry k's optical depth: the table's, or from alpha, clamped as the TF's opacities are, where
// the texture has none.
double entry_depth(const PreintegrationTexture& t, std::size_t k) {
  return t.depth.empty() ? extinction_from_alpha(t.rgba[4 * k + 3], 1.0) : t.depth[k];
}

// Is any entry deeper than the knee, so that its texel's A differs from its alpha?
bool any_past_the_knee(const PreintegrationTexture& t) {
  const std::size_t n = t.rgba.size() / 4;
  for (std::size_t k = 0; k < n; ++k)
    if (entry_depth(t, k) > kPreintKneeDepth) return true;
  return false;
}

// The table's texels as the shaders read them: associated RGB and preint_texel_a.
void colour_and_depth(const PreintegrationTexture& t, std::vector<float>& out) {
  out.resize(t.rgba.size());
  const std::size_t n = t.rgba.size() / 4;
  for (std::size_t k = 0; k < n; ++k) {
    const float* in = &t.rgba[4 * k];
    float* texel = &out[4 * k];
    texel[0] = in[0];
    texel[1] = in[1];
    texel[2] = in[2];
    texel[3] = preint_texel_a(in[3], entry_depth(t, k));
  }
}

}  // namespace

TableUpload PreintTextures::set(const GlApi& gl, const PreintegrationTexture& t, bool& nodes_changed) {
  const std::size_t g = t.gradient_bins;
  if (t.integrals) {
    if (t.size < 2 || g < 1 || t.rgba.size() != t.size * g * 4 || !(t.l0_mm > 0.0))
      throw std::invalid_argument("pre-integration integrals need size >= 2, size x gradient_bins RGBA entries and a positive l0");
  } else if (t.size < 2 || g < 1 || t.rgba.size() != t.size * t.size * g * 4 || !(t.segment_length_mm > 0.0)) {
    throw std::invalid_argument(
        "a pre-integration table needs size >= 2, size^2 x gradient_bins RGBA entries and a positive length");
  }
  if (!t.indirect_rgba.empty() && t.indirect_rgba.size() != t.rgba.size())
    throw std::invalid_argument("a pre-integration table's indirect channels must have as many entries as its RGBA");
  if (!t.integrals && !t.depth.empty() && 4 * t.depth.size() != t.rgba.size())
    throw std::invalid_argument("a pre-integration table's optical depths must be one per RGBA entry");
  // Table: x = s_front, y = s_back (and z = the gradient node for a 2D TF). Integrals: x = s,
  // y = the gradient node.
  const int dimensions = t.integrals || g == 1 ? 2 : 3;
  const TexelExtent extent = t.integrals ? TexelExtent{.x = t.size, .y = g, .z = 1} : TexelExtent{.x = t.size, .y = t.size, .z = g};
  // Where no slab is deeper than the knee the texels are the table's RGBA as it stands (no copy,
  // and none of a 2D TF's 128 MiB kept).
  const bool encode = !t.integrals && any_past_the_knee(t);
  if (encode) {
    colour_and_depth(t, texels_);
  } else {
    texels_ = {};
  }
  const std::span<const float> texels = encode ? std::span<const float>(texels_) : std::span<const float>(t.rgba);
  TableUpload upload = table.assign(gl, dimensions, extent, texels);
  if (t.indirect_rgba.empty()) {
    indirect.reset();
  } else {
    const TableUpload more = indirect.assign(gl, dimensions, extent, t.indirect_rgba);
    upload.texels += more.texels;
    upload.reallocated = upload.reallocated || more.reallocated;
  }
  nodes_changed = size != t.size || gradient_bins != g || integrals != t.integrals;
  integrals = t.integrals;
  l0_mm = t.l0_mm;
  size = t.size;
  gradient_bins = g;
  length_mm = t.segment_length_mm;
  return upload;
}

}  // namespace tfwb
