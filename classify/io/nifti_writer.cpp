// NIfTI-1 writer: the 348-byte header of nifti1.h, four zero bytes (no extensions), the voxels.
#include "classify/io/nifti_writer.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/nifti_header.h"
#include "classify/io/nifti_orientation.h"
#include "classify/io/text_parse.h"

namespace tfwb {
namespace {

// Byte offsets in struct nifti_1_header (nifti1.h).
constexpr std::size_t kSizeofHdr = 0, kDim = 40, kDatatype = 70, kBitpix = 72, kPixdim = 76, kVoxOffset = 108,
                      kSclSlope = 112, kSclInter = 116, kXyztUnits = 123, kDescrip = 148, kQformCode = 252,
                      kSformCode = 254, kQuaternB = 256, kQoffsetX = 268, kSrowX = 280, kMagic = 344;
constexpr std::int16_t kScannerAnat = 1;  // NIFTI_XFORM_SCANNER_ANAT
constexpr std::uint8_t kUnitsMm = 2;      // NIFTI_UNITS_MM (space), no time unit
constexpr std::int16_t kMaxAxisVoxels = 32767;

struct DatatypeCode {
  std::int16_t code;
  std::int16_t bitpix;
};
DatatypeCode datatype_of(ScalarType type) {
  switch (type) {
    case ScalarType::U8: return {2, 8};
    case ScalarType::I8: return {256, 8};
    case ScalarType::U16: return {512, 16};
    case ScalarType::I16: return {4, 16};
    case ScalarType::U32: return {768, 32};
    case ScalarType::I32: return {8, 32};
    case ScalarType::F32: return {16, 32};
    case ScalarType::F64: break;
  }
  return {64, 64};
}

template <class T>
void put(std::vector<std::byte>& bytes, std::size_t offset, T value) {
  std::memcpy(bytes.data() + offset, &value, sizeof(T));
}
void put_float(std::vector<std::byte>& bytes, std::size_t offset, double value) {
  put(bytes, offset, static_cast<float>(value));
}

void check_writable(const Volume& volume, const std::string& path, const WriteOptions& options) {
  const Dims& d = volume.dims();
  static const char* names[] = {"x", "y", "z"};
  for (std::size_t i = 0; i < 3; ++i)
    if (d[i] > static_cast<std::size_t>(kMaxAxisVoxels))
      throw Error(path, "", "the volume has " + std::to_string(d[i]) + " voxels along " + names[i] +
                                "; NIfTI-1 holds at most 32767 per axis (crop or downsample it, or write NRRD)");
  if (options.compress && !iends_with(path, ".nii.gz"))
    throw Error(path, "", "compression asked for, but a .nii file is uncompressed: name the file .nii.gz");
}

// The orientation fields: qform (quaternion, offset, qfac in pixdim[0]) and sform (the affine's rows).
void put_orientation(std::vector<std::byte>& h, const Volume& volume) {
  const VolumeMetadata& meta = volume.metadata();
  Axes ras;
  for (std::size_t i = 0; i < 3; ++i) ras[i] = nifti_ras_of(meta.axes[i], meta.space);
  const Vec3d origin = nifti_ras_of(volume.origin_mm(), meta.space);
  const Vec3d& s = volume.spacing_mm();

  const NiftiQuaternion q = nifti_quaternion_of(ras);
  put_float(h, kPixdim, q.qfac);
  put<std::int16_t>(h, kQformCode, kScannerAnat);
  const std::array<float, 3> stored = nifti_stored_quaternion(q);
  for (std::size_t i = 0; i < 3; ++i) put(h, kQuaternB + 4 * i, stored[i]);
  for (std::size_t r = 0; r < 3; ++r) put_float(h, kQoffsetX + 4 * r, origin[r]);

  put<std::int16_t>(h, kSformCode, kScannerAnat);
  for (std::size_t r = 0; r < 3; ++r) {
    for (std::size_t c = 0; c < 3; ++c) put_float(h, kSrowX + 16 * r + 4 * c, ras[c][r] * s[c]);
    put_float(h, kSrowX + 16 * r + 12, origin[r]);
  }
}

std::vector<std::byte> nifti_bytes(const Volume& volume) {
  std::vector<std::byte> h(kNifti1MinSingleFileOffset, std::byte{0});  // header + 4-byte extension flag
  put<std::int32_t>(h, kSizeofHdr, static_cast<std::int32_t>(kNifti1HeaderBytes));
  const Dims& d = volume.dims();
  const std::int16_t dim[8] = {3, static_cast<std::int16_t>(d[0]), static_cast<std::int16_t>(d[1]),
                               static_cast<std::int16_t>(d[2]), 1, 1, 1, 1};
  for (std::size_t i = 0; i < 8; ++i) put(h, kDim + 2 * i, dim[i]);
  const DatatypeCode type = datatype_of(volume.type());
  put(h, kDatatype, type.code);
  put(h, kBitpix, type.bitpix);
  for (std::size_t i = 0; i < 8; ++i) put_float(h, kPixdim + 4 * i, 1.0);
  for (std::size_t i = 0; i < 3; ++i) put_float(h, kPixdim + 4 * (i + 1), volume.spacing_mm()[i]);
  put_float(h, kVoxOffset, static_cast<double>(kNifti1MinSingleFileOffset));
  // nifti1.h: slope 0 means "no scaling"; an explicit 1 and 0 say the same to every reader.
  put_float(h, kSclSlope, volume.scale());
  put_float(h, kSclInter, volume.offset());
  h[kXyztUnits] = std::byte{kUnitsMm};
  const char descrip[] = "written by tfwb";
  std::memcpy(h.data() + kDescrip, descrip, sizeof descrip);
  put_orientation(h, volume);
  std::memcpy(h.data() + kMagic, "n+1", 4);  // the three letters and the terminating zero

  h.insert(h.end(), volume.bytes().begin(), volume.bytes().end());
  return h;
}

}  // namespace

void write_nifti(const Volume& volume, const std::string& path, const WriteOptions& options) {
  check_writable(volume, path, options);
  const std::vector<std::byte> bytes = nifti_bytes(volume);
  if (iends_with(path, ".gz"))
    write_file_atomic(path, gzip_bytes(bytes));
  else
    write_file_atomic(path, bytes);
}

}  // namespace tfwb
