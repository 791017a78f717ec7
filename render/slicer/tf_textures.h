#pragma once
// The slice renderer's TF textures: the TF as two RGBA tables (colour and alpha; indirect and
// shading weight), 1D or 2D, and for a 1D TF the table of its opacities corrected to the
// interior slabs' length (classify/tf/corrected_tf_table.h), built for the first frame that
// needs it and kept while the TF and the length stay.
#include <glm/glm.hpp>

#include <cstdint>
#include <optional>

#include "classify/tf/corrected_tf_table.h"
#include "classify/tf/tf_table.h"
#include "render/slicer/frame_plan.h"
#include "render/slicer/table_texture.h"
#include "render/slicer/table_upload.h"

namespace tfwb {

class TfTextures {
 public:
  TableUpload set(const GlApi& gl, const TfTable1D& tf);
  TableUpload set(const GlApi& gl, const TfTable2D& tf);

  // The corrected table's entries for slabs of length_mm (0: none; correct per fragment).
  CorrectedTfTableChoice corrected_for(const GlApi& gl, double length_mm);

  bool loaded() const { return loaded_; }
  bool two_d() const { return two_d_; }
  double l0() const { return l0_; }
  glm::vec2 size() const { return size_; }
  // The TF's shading weight when all its entries have the same one: the shader then needs no
  // lookup for it (and preint no fetch of s at the slab's midpoint).
  const std::optional<float>& uniform_shading_weight() const { return uniform_shading_weight_; }
  GLuint color() const { return color_.id(); }
  GLuint extra() const { return extra_.id(); }
  // The last corrected table built (0 before one).
  GLuint corrected() const { return corrected_ ? corrected_->texture.id() : 0; }

 private:
  template <class Table>
  TableUpload upload(const GlApi& gl, const Table& tf, bool two_d, std::size_t ns, std::size_t ng);

  TableTexture color_, extra_;
  bool loaded_ = false;
  bool two_d_ = false;
  double l0_ = 1.0;
  glm::vec2 size_{0.f};
  std::optional<float> uniform_shading_weight_;
  // The last 1D TF, for the corrected table.
  std::optional<TfTable1D> tf_1d_;
  std::uint64_t tf_1d_version_ = 0;
  struct Corrected {
    std::uint64_t tf_version = 0;
    double length_mm = 0.0;
    CorrectedTfTableChoice choice;
    TableTexture texture;
  };
  std::optional<Corrected> corrected_;
};

}  // namespace tfwb
