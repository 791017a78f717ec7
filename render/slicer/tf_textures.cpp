// The slice renderer's TF textures (render/slicer/tf_textures.h).
#include "render/slicer/tf_textures.h"

#include <stdexcept>
#include <vector>

namespace tfwb {
namespace {

std::optional<float> common_shading_weight(const std::vector<TfSample>& entries) {
  if (entries.empty()) return std::nullopt;
  for (const TfSample& e : entries)
    if (e.shading != entries.front().shading) return std::nullopt;
  return entries.front().shading;
}

}  // namespace

template <class Table>
TableUpload TfTextures::upload(const GlApi& gl, const Table& tf, bool two_d, std::size_t ns, std::size_t ng) {
  std::vector<float> color(tf.entries.size() * 4), extra(tf.entries.size() * 4);
  for (std::size_t i = 0; i < tf.entries.size(); ++i) {
    const TfSample& e = tf.entries[i];
    color[4 * i + 0] = e.color[0], color[4 * i + 1] = e.color[1], color[4 * i + 2] = e.color[2], color[4 * i + 3] = e.alpha;
    extra[4 * i + 0] = e.indirect[0], extra[4 * i + 1] = e.indirect[1], extra[4 * i + 2] = e.indirect[2], extra[4 * i + 3] = e.shading;
  }
  const TexelExtent extent{.x = ns, .y = two_d ? ng : 1};
  const TableUpload a = color_.assign(gl, two_d ? 2 : 1, extent, color);
  const TableUpload b = extra_.assign(gl, two_d ? 2 : 1, extent, extra);
  two_d_ = two_d;
  l0_ = tf.l0;
  size_ = {static_cast<float>(ns), static_cast<float>(ng)};
  loaded_ = true;
  uniform_shading_weight_ = common_shading_weight(tf.entries);
  return {.texels = a.texels + b.texels, .reallocated = a.reallocated || b.reallocated};
}

TableUpload TfTextures::set(const GlApi& gl, const TfTable1D& tf) {
  if (tf.size() < 2) throw std::invalid_argument("a 1D TF needs at least 2 entries");
  const TableUpload result = upload(gl, tf, false, tf.size(), 1);
  if (!tf_1d_ || tf_1d_->entries != tf.entries || tf_1d_->l0 != tf.l0) {
    tf_1d_ = tf;
    ++tf_1d_version_;
  }
  return result;
}

TableUpload TfTextures::set(const GlApi& gl, const TfTable2D& tf) {
  if (tf.value_bins < 2 || tf.gradient_bins < 2 || tf.entries.size() != tf.value_bins * tf.gradient_bins)
    throw std::invalid_argument("a 2D TF needs at least 2 x 2 entries and value_bins * gradient_bins of them");
  const TableUpload result = upload(gl, tf, true, tf.value_bins, tf.gradient_bins);
  tf_1d_.reset();
  return result;
}

CorrectedTfTableChoice TfTextures::corrected_for(const GlApi& gl, double length_mm) {
  if (!tf_1d_) return {};
  if (corrected_ && corrected_->tf_version == tf_1d_version_ && corrected_->length_mm == length_mm) return corrected_->choice;
  if (!corrected_) corrected_.emplace();
  corrected_->tf_version = tf_1d_version_;
  corrected_->length_mm = length_mm;
  corrected_->choice = {};
  const std::optional<CorrectedTfTable> t = slab_corrected_tf_table(*tf_1d_, length_mm);
  if (!t) return {};
  corrected_->texture.assign(gl, 1, TexelExtent{.x = t->size()}, t->rgba);
  corrected_->choice = {.entries = t->size(), .nearest = t->read == TableRead::Nearest};
  return corrected_->choice;
}

}  // namespace tfwb
