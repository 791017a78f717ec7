#pragma once
// The NIfTI-1 header (nifti1.h): the fixed 348 bytes decoded into native numbers, and what
// they say about the volume. Only the fields tfwb uses are kept.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "classify/io/byte_io.h"
#include "classify/volume.h"

namespace tfwb {

constexpr std::size_t kNifti1HeaderBytes = 348;
// A single-file (.nii) volume's data starts after the header and the 4-byte extension flag.
constexpr std::size_t kNifti1MinSingleFileOffset = 352;

struct Nifti1Header {
  Endian byte_order = Endian::Little;  // of the header and of the voxel data
  bool single_file = true;             // magic "n+1" (data in this file) or "ni1" (.hdr + .img)
  std::array<std::int16_t, 8> dim{};
  std::int16_t datatype = 0;
  std::int16_t bitpix = 0;
  std::array<float, 8> pixdim{};
  float vox_offset = 0.0f;
  float scl_slope = 0.0f;
  float scl_inter = 0.0f;
  std::uint8_t xyzt_units = 0;
  std::int16_t qform_code = 0;
  std::int16_t sform_code = 0;
  std::array<float, 3> quatern{};  // quatern_b, _c, _d
  std::array<float, 3> qoffset{};  // qoffset_x, _y, _z
  std::array<std::array<float, 4>, 3> srow{};  // srow_x, srow_y, srow_z: the rows of the sform's affine
};

// Decodes the first 348 bytes. The byte order is the one in which sizeof_hdr reads 348; the
// magic must be "n+1\0" or "ni1\0". Throws Error(source, field, ...) otherwise (including for
// NIfTI-2 and Analyze 7.5 headers, which are named as such).
Nifti1Header decode_nifti1_header(std::span<const std::byte> bytes, const std::string& source);

// What a header says about the volume, every field checked against nifti1.h.
struct Nifti1Layout {
  Dims dims{1, 1, 1};
  ScalarType type = ScalarType::U8;
  Vec3d spacing_mm{1.0, 1.0, 1.0};
  Vec3d origin_mm{0.0, 0.0, 0.0};
  // From the sform, else the qform: "RAS" and the unit directions of the index axes. Neither set
  // (method 1): space "" and the identity.
  std::string space;
  std::array<Vec3d, 3> axes{{{1.0, 0.0, 0.0}, {0.0, 1.0, 0.0}, {0.0, 0.0, 1.0}}};
  bool scaled = false;  // scl_slope is finite and non-zero: data = slope * stored + inter
  double slope = 1.0;
  double inter = 0.0;
  std::size_t data_offset = 0;  // vox_offset in bytes
  std::size_t data_bytes = 0;   // voxels * bytes per voxel
};
Nifti1Layout nifti1_layout(const Nifti1Header& header, const std::string& source);

}  // namespace tfwb
