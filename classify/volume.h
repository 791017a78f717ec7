#pragma once
// A regular scalar volume, kept in its native voxel type. Voxels are stored x fastest, then y,
// then z. Data values are stored * scale + offset (NIfTI's scl_slope / scl_inter); everything
// else in tfwb sees data values.
#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <span>
#include <string>
#include <vector>

#include "classify/scalar_type.h"

namespace tfwb {

using Dims = std::array<std::size_t, 3>;
using Vec3d = std::array<double, 3>;

// Min and max over the finite data values; {0, 0} when there is none.
struct ValueRange {
  double min = 0.0;
  double max = 0.0;
  std::size_t nonfinite_count = 0;  // NaN and Inf voxels, excluded from min/max
};

// The scalar domain of DESIGN.md: data value v maps to s = (v - lo) / (hi - lo), clamped to
// [0, 1]. A degenerate window (hi <= lo) maps everything to 0. NaN stays NaN.
struct ValueWindow {
  double lo = 0.0;
  double hi = 1.0;
  float normalize(double value) const;
};

// What a file says about a volume beyond its voxels, and what its reader did that a user should
// know. Readers fill what their format has; load_volume fills `reader`.
struct VolumeMetadata {
  std::string reader;  // "NRRD", "DICOM": the reader that loaded it (tfwb info shows it)
  // World frame of `axes` and the origin: "LPS" (DICOM), "RAS" (NIfTI), empty when unknown.
  std::string space;
  // Unit world direction of index axes x, y and z (direction cosines; identity when unknown).
  std::array<Vec3d, 3> axes{{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}};
  std::string units;                            // of the data values: "HU"; empty when unknown
  std::optional<ValueWindow> suggested_window;  // the file's own display window (DICOM centre/width)
  std::vector<std::string> notes;               // "skipped LICENSE: not a DICOM file", one sentence each
};

// "LPS": for each index axis, the anatomical direction it points to most (L/R, P/A, S/I), in the
// metadata's space; empty when the space is unknown.
std::string orientation_letters(const VolumeMetadata& metadata);

// Throws Error naming `source` when dims are zero, their byte size overflows size_t, or the
// volume would not fit into the memory this machine has available.
void check_volume_size(const Dims& dims, ScalarType type, const std::string& source);

class Volume {
 public:
  Volume(Dims dims, ScalarType type, Vec3d spacing_mm = {1.0, 1.0, 1.0},
         Vec3d origin_mm = {0.0, 0.0, 0.0}, std::string source = {});

  const Dims& dims() const { return dims_; }
  ScalarType type() const { return type_; }
  std::size_t voxel_count() const { return dims_[0] * dims_[1] * dims_[2]; }
  std::size_t byte_size() const { return bytes_.size(); }

  const Vec3d& spacing_mm() const { return spacing_mm_; }
  const Vec3d& origin_mm() const { return origin_mm_; }
  void set_spacing_mm(const Vec3d& spacing);  // throws std::invalid_argument unless all > 0 and finite
  void set_origin_mm(const Vec3d& origin) { origin_mm_ = origin; }

  // Data value = stored value * scale + offset.
  double scale() const { return scale_; }
  double offset() const { return offset_; }
  void set_value_mapping(double scale, double offset);

  // Where the volume came from (a path or a synthetic:... name), for messages.
  const std::string& source() const { return source_; }
  void set_source(std::string source) { source_ = std::move(source); }

  const VolumeMetadata& metadata() const { return metadata_; }
  VolumeMetadata& mutable_metadata() { return metadata_; }

  std::span<const std::byte> bytes() const { return bytes_; }
  // Writable storage for loaders; invalidates the cached value range.
  std::span<std::byte> mutable_bytes();
  // Gives the voxels' bytes the type `type`, of the same size, for a loader that rewrites them in
  // place (a DICOM rescale from u16 to i16 without a second volume); invalidates the range.
  // Throws std::logic_error for a type of another size.
  void retype_in_place(ScalarType type);

  // Typed views; throw std::logic_error when T is not the volume's type.
  template <class T> std::span<const T> voxels() const;
  template <class T> std::span<T> mutable_voxels();

  std::size_t index(std::size_t x, std::size_t y, std::size_t z) const {
    return x + dims_[0] * (y + dims_[1] * z);
  }
  double value(std::size_t index) const;  // data value (scale and offset applied)
  double value(std::size_t x, std::size_t y, std::size_t z) const { return value(index(x, y, z)); }

  // Computed on first use, then cached until mutable_bytes() or set_value_mapping().
  // The first call is not thread safe; later ones are.
  const ValueRange& range() const;
  ValueWindow default_window() const { return {range().min, range().max}; }

 private:
  Dims dims_;
  ScalarType type_;
  Vec3d spacing_mm_;
  Vec3d origin_mm_;
  double scale_ = 1.0;
  double offset_ = 0.0;
  std::string source_;
  VolumeMetadata metadata_;
  std::vector<std::byte> bytes_;
  mutable std::optional<ValueRange> range_;
};

template <class T>
std::span<const T> Volume::voxels() const {
  if (scalar_type_of<T>() != type_) throw std::logic_error("Volume::voxels: wrong voxel type");
  return {reinterpret_cast<const T*>(bytes_.data()), voxel_count()};
}

template <class T>
std::span<T> Volume::mutable_voxels() {
  if (scalar_type_of<T>() != type_) throw std::logic_error("Volume::mutable_voxels: wrong voxel type");
  range_.reset();
  return {reinterpret_cast<T*>(bytes_.data()), voxel_count()};
}

}  // namespace tfwb
