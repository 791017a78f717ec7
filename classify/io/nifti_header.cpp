#include "classify/io/nifti_header.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <optional>
#include <string_view>

#include "classify/error.h"
#include "classify/io/nifti_orientation.h"

namespace tfwb {
namespace {

// Byte offsets of the fields in the 348-byte header (nifti1.h, struct nifti_1_header).
constexpr std::size_t kSizeofHdr = 0, kDim = 40, kDatatype = 70, kBitpix = 72, kPixdim = 76,
                      kVoxOffset = 108, kSclSlope = 112, kSclInter = 116, kXyztUnits = 123,
                      kQformCode = 252, kSformCode = 254, kQuaternB = 256, kQoffsetX = 268, kSrowX = 280, kSrowY = 296,
                      kSrowZ = 312, kMagic = 344;

std::string field(const std::string& name, std::size_t byte) {
  return "header field " + name + " (byte " + std::to_string(byte) + ")";
}
std::string indexed(const char* name, std::size_t i) { return std::string(name) + "[" + std::to_string(i) + "]"; }

template <class T>
T read_at(std::span<const std::byte> bytes, std::size_t offset, bool swap) {
  std::byte raw[sizeof(T)];
  std::memcpy(raw, bytes.data() + offset, sizeof(T));
  if (swap) swap_byte_order(raw, sizeof(T));
  T value;
  std::memcpy(&value, raw, sizeof(T));
  return value;
}

struct DatatypeInfo {
  std::int16_t code;
  const char* name;
  int bits;
  std::optional<ScalarType> type;  // empty: a NIfTI type tfwb does not keep
};
// nifti1.h, NIFTI_TYPE_* codes.
constexpr DatatypeInfo kDatatypes[] = {
    {1, "BINARY", 1, std::nullopt},          {2, "UINT8", 8, ScalarType::U8},
    {4, "INT16", 16, ScalarType::I16},       {8, "INT32", 32, ScalarType::I32},
    {16, "FLOAT32", 32, ScalarType::F32},    {32, "COMPLEX64", 64, std::nullopt},
    {64, "FLOAT64", 64, ScalarType::F64},    {128, "RGB24", 24, std::nullopt},
    {256, "INT8", 8, ScalarType::I8},        {512, "UINT16", 16, ScalarType::U16},
    {768, "UINT32", 32, ScalarType::U32},    {1024, "INT64", 64, std::nullopt},
    {1280, "UINT64", 64, std::nullopt},      {1536, "FLOAT128", 128, std::nullopt},
    {1792, "COMPLEX128", 128, std::nullopt}, {2048, "COMPLEX256", 256, std::nullopt},
    {2304, "RGBA32", 32, std::nullopt},
};

std::string printable(std::span<const std::byte> bytes) {
  std::string text;
  for (std::byte b : bytes) {
    const auto c = static_cast<unsigned char>(b);
    if (c >= 32 && c < 127) {
      text.push_back(static_cast<char>(c));
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      text.append(hex);
    }
  }
  return text;
}

}  // namespace

Nifti1Header decode_nifti1_header(std::span<const std::byte> bytes, const std::string& source) {
  if (bytes.size() < kNifti1HeaderBytes)
    throw Error(source, "", "file is " + std::to_string(bytes.size()) +
                                " bytes long, too short for the 348-byte NIfTI-1 header");
  Nifti1Header h;
  // The byte order is the one in which sizeof_hdr reads 348 (nifti1.h recommends this test).
  const std::int32_t size_native = read_at<std::int32_t>(bytes, kSizeofHdr, false);
  const std::int32_t size_swapped = read_at<std::int32_t>(bytes, kSizeofHdr, true);
  bool swap = false;
  if (size_native == 348) {
    swap = false;
  } else if (size_swapped == 348) {
    swap = true;
  } else if (size_native == 540 || size_swapped == 540) {
    throw Error(source, field("sizeof_hdr", kSizeofHdr),
                "this is a NIfTI-2 file (sizeof_hdr 540); only NIfTI-1 is supported");
  } else {
    throw Error(source, field("sizeof_hdr", kSizeofHdr),
                "sizeof_hdr is " + std::to_string(size_native) + " (" + std::to_string(size_swapped) +
                    " byte-swapped), expected 348: not a NIfTI-1 file");
  }
  h.byte_order = swap ? (host_endian() == Endian::Little ? Endian::Big : Endian::Little) : host_endian();

  const auto magic = bytes.subspan(kMagic, 4);
  const auto magic_is = [&](const char (&text)[4]) {
    return std::memcmp(magic.data(), text, 4) == 0;  // the 3 letters and the terminating zero
  };
  if (magic_is("n+1")) {
    h.single_file = true;
  } else if (magic_is("ni1")) {
    h.single_file = false;
  } else if (std::all_of(magic.begin(), magic.end(), [](std::byte b) { return b == std::byte{0}; })) {
    throw Error(source, field("magic", kMagic),
                "magic is empty: this is an Analyze 7.5 header, which is not supported (only NIfTI-1)");
  } else {
    throw Error(source, field("magic", kMagic),
                "magic is '" + printable(magic) + "', expected \"n+1\" (single file) or \"ni1\" (.hdr + .img)");
  }

  for (std::size_t i = 0; i < 8; ++i) h.dim[i] = read_at<std::int16_t>(bytes, kDim + 2 * i, swap);
  h.datatype = read_at<std::int16_t>(bytes, kDatatype, swap);
  h.bitpix = read_at<std::int16_t>(bytes, kBitpix, swap);
  for (std::size_t i = 0; i < 8; ++i) h.pixdim[i] = read_at<float>(bytes, kPixdim + 4 * i, swap);
  h.vox_offset = read_at<float>(bytes, kVoxOffset, swap);
  h.scl_slope = read_at<float>(bytes, kSclSlope, swap);
  h.scl_inter = read_at<float>(bytes, kSclInter, swap);
  h.xyzt_units = static_cast<std::uint8_t>(bytes[kXyztUnits]);
  h.qform_code = read_at<std::int16_t>(bytes, kQformCode, swap);
  h.sform_code = read_at<std::int16_t>(bytes, kSformCode, swap);
  for (std::size_t i = 0; i < 3; ++i) h.quatern[i] = read_at<float>(bytes, kQuaternB + 4 * i, swap);
  for (std::size_t i = 0; i < 3; ++i) h.qoffset[i] = read_at<float>(bytes, kQoffsetX + 4 * i, swap);
  const std::size_t rows[] = {kSrowX, kSrowY, kSrowZ};
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 4; ++c) h.srow[r][c] = read_at<float>(bytes, rows[r] + 4 * c, swap);
  return h;
}

namespace {

// The world position of voxel (0,0,0) and the directions of the index axes. The sform (method 3)
// is preferred where it is set, then the qform (method 2); both are in xyzt_units and in RAS. An
// sform column that is not finite or has no length leaves the index axes as the directions.
void place_in_world(const Nifti1Header& h, double to_mm, Nifti1Layout& layout, const std::string& source) {
  if (h.sform_code > 0) {
    static const char* names[] = {"srow_x[3]", "srow_y[3]", "srow_z[3]"};
    for (std::size_t r = 0; r < 3; ++r) {
      if (!std::isfinite(h.srow[r][3]))
        throw Error(source, field(names[r], kSrowX + 16 * r + 12), std::string(names[r]) + " is not finite");
      layout.origin_mm[r] = h.srow[r][3] * to_mm;
    }
    layout.space = "RAS";
    std::array<Vec3d, 3> axes;
    for (std::size_t c = 0; c < 3; ++c) {
      double sum = 0.0;
      for (std::size_t r = 0; r < 3; ++r) sum += static_cast<double>(h.srow[r][c]) * h.srow[r][c];
      const double length = std::sqrt(sum);
      if (!(length > 0.0) || !std::isfinite(length)) return;
      for (std::size_t r = 0; r < 3; ++r) axes[c][r] = h.srow[r][c] / length;
    }
    layout.axes = axes;
  } else if (h.qform_code > 0) {
    static const char* names[] = {"qoffset_x", "qoffset_y", "qoffset_z"};
    for (std::size_t axis = 0; axis < 3; ++axis) {
      if (!std::isfinite(h.qoffset[axis]))
        throw Error(source, field(names[axis], kQoffsetX + 4 * axis), std::string(names[axis]) + " is not finite");
      layout.origin_mm[axis] = h.qoffset[axis] * to_mm;
    }
    static const char* quatern_names[] = {"quatern_b", "quatern_c", "quatern_d"};
    for (std::size_t i = 0; i < 3; ++i)
      if (!std::isfinite(h.quatern[i]))
        throw Error(source, field(quatern_names[i], kQuaternB + 4 * i),
                    std::string(quatern_names[i]) + " is not finite");
    layout.space = "RAS";
    layout.axes = nifti_axes_of({h.quatern[0], h.quatern[1], h.quatern[2], h.pixdim[0]});
  }
}

}  // namespace

Nifti1Layout nifti1_layout(const Nifti1Header& h, const std::string& source) {
  Nifti1Layout layout;

  // dim[0] is the number of dimensions, dim[1..dim[0]] their sizes; the rest is unused.
  const int ndim = h.dim[0];
  if (ndim < 1 || ndim > 7)
    throw Error(source, field("dim[0]", kDim), "dim[0] is " + std::to_string(ndim) + ", must be 1..7");
  if (ndim == 1)
    throw Error(source, field("dim[0]", kDim), "dim[0] is 1: one-dimensional data is not a volume");
  for (int i = 1; i <= ndim; ++i)
    if (h.dim[i] <= 0)
      throw Error(source, field(indexed("dim", i), kDim + 2 * i),
                  indexed("dim", i) + " is " + std::to_string(h.dim[i]) + ", must be at least 1");
  for (int i = 4; i <= ndim; ++i)
    if (h.dim[i] != 1)
      throw Error(source, field(indexed("dim", i), kDim + 2 * i),
                  "this is " + std::to_string(ndim) + "-D data with " + indexed("dim", i) + " = " +
                      std::to_string(h.dim[i]) + "; only one 3-D volume (extra dimensions of size 1) is supported");
  layout.dims = {static_cast<std::size_t>(h.dim[1]), static_cast<std::size_t>(h.dim[2]),
                 ndim >= 3 ? static_cast<std::size_t>(h.dim[3]) : std::size_t{1}};

  const DatatypeInfo* info = nullptr;
  for (const auto& d : kDatatypes)
    if (d.code == h.datatype) info = &d;
  if (!info)
    throw Error(source, field("datatype", kDatatype), "unknown datatype " + std::to_string(h.datatype));
  if (!info->type)
    throw Error(source, field("datatype", kDatatype),
                "unsupported datatype " + std::to_string(h.datatype) + " (" + info->name +
                    "); tfwb reads scalar voxels of type UINT8 INT8 UINT16 INT16 UINT32 INT32 FLOAT32 FLOAT64");
  if (h.bitpix != info->bits)
    throw Error(source, field("bitpix", kBitpix),
                "bitpix is " + std::to_string(h.bitpix) + " but datatype " + std::to_string(h.datatype) + " (" +
                    info->name + ") has " + std::to_string(info->bits) + " bits per voxel");
  layout.type = *info->type;
  check_volume_size(layout.dims, layout.type, source);
  layout.data_bytes = layout.dims[0] * layout.dims[1] * layout.dims[2] * scalar_size(layout.type);

  // Spatial units are the low 3 bits of xyzt_units (NIFTI_UNITS_METER 1, _MM 2, _MICRON 3).
  double to_mm = 1.0;
  switch (h.xyzt_units & 0x07) {
    case 0: to_mm = 1.0; break;  // unknown: millimetres, as every NIfTI tool assumes
    case 1: to_mm = 1000.0; break;
    case 2: to_mm = 1.0; break;
    case 3: to_mm = 0.001; break;
    default:
      throw Error(source, field("xyzt_units", kXyztUnits),
                  "xyzt_units " + std::to_string(h.xyzt_units) + " has an undefined spatial unit code " +
                      std::to_string(h.xyzt_units & 0x07));
  }

  // pixdim[1..3] are the voxel sizes; their sign carries no meaning (pixdim[0] is qfac).
  for (int axis = 0; axis < 3; ++axis) {
    const double p = std::fabs(static_cast<double>(h.pixdim[axis + 1]));
    if (axis + 1 > ndim) {
      // A 2-D image has no third axis: a meaningful pixdim[3] is kept, anything else is 1.
      layout.spacing_mm[axis] = (std::isfinite(p) && p > 0.0) ? p * to_mm : 1.0;
      continue;
    }
    if (!(std::isfinite(p) && p > 0.0))
      throw Error(source, field(indexed("pixdim", axis + 1), kPixdim + 4 * (axis + 1)),
                  indexed("pixdim", axis + 1) + " is " + std::to_string(h.pixdim[axis + 1]) +
                      ": the voxel size must be a finite non-zero number");
    layout.spacing_mm[axis] = p * to_mm;
  }

  place_in_world(h, to_mm, layout, source);

  // nifti1.h: "If the scl_slope field is nonzero, then each voxel value in the dataset should
  // be scaled as y = scl_slope * x + scl_inter". A non-finite slope is treated as zero.
  if (std::isfinite(h.scl_slope) && h.scl_slope != 0.0f) {
    if (!std::isfinite(h.scl_inter))
      throw Error(source, field("scl_inter", kSclInter),
                  "scl_inter is not finite while scl_slope " + std::to_string(h.scl_slope) + " asks for scaling");
    layout.scaled = true;
    layout.slope = h.scl_slope;
    layout.inter = h.scl_inter;
  }

  // vox_offset is a float holding a whole byte offset.
  const double offset = h.vox_offset;
  if (!std::isfinite(offset) || offset < 0.0 || offset != std::floor(offset) || offset > 9.0e15)
    throw Error(source, field("vox_offset", kVoxOffset),
                "vox_offset " + std::to_string(h.vox_offset) + " is not a whole, non-negative byte offset");
  if (h.single_file && offset < static_cast<double>(kNifti1MinSingleFileOffset))
    throw Error(source, field("vox_offset", kVoxOffset),
                "vox_offset is " + std::to_string(static_cast<long long>(offset)) +
                    " but a single-file (n+1) NIfTI-1 volume's data starts at byte 352 or later");
  layout.data_offset = static_cast<std::size_t>(offset);
  return layout;
}

}  // namespace tfwb
