// NIfTI-1 writer: every voxel type through .nii and .nii.gz reads back equal, the header's fields
// are those nifti1.h defines, an oriented volume's frame survives both the sform and the qform,
// and every refusal names the file and leaves what was there.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/nifti_writer.h"
#include "classify/io/text_parse.h"
#include "classify/io/volume_io.h"
#include "classify/io/volume_writers.h"
#include "support/expect_error.h"
#include "support/orientation_support.h"
#include "support/test_nrrd_support.h"
#include "support/test_support.h"

using namespace tfwb;
using namespace tfwb::test;
namespace fs = std::filesystem;

namespace {

const ScalarType kAllTypes[] = {ScalarType::U8,  ScalarType::I8,  ScalarType::U16, ScalarType::I16,
                                ScalarType::U32, ScalarType::I32, ScalarType::F32, ScalarType::F64};

// Spacing and origin that float32 (NIfTI's fields) holds exactly.
const Vec3d kSpacing{0.5, 0.25, 2.0};
const Vec3d kOrigin{-12.25, 0.5, 7.0};

template <class T>
T field_at(const std::vector<std::byte>& bytes, std::size_t offset) {
  T value;
  std::memcpy(&value, bytes.data() + offset, sizeof(T));
  return value;
}

Volume telling_volume(ScalarType type, const Dims& dims = {5, 4, 3}) {
  return visit_scalar(type, [&](auto tag) {
    using T = decltype(tag);
    return volume_of<T>(dims, telling_values<T>(dims[0] * dims[1] * dims[2]), kSpacing, kOrigin);
  });
}

}  // namespace

TEST(NiftiWriter, EveryTypeReadsBackEqualFromNiiAndNiiGz) {
  TempDir dir;
  for (ScalarType type : kAllTypes) {
    for (const char* name : {"v.nii", "v.nii.gz", "V.NII.GZ"}) {
      Volume v = telling_volume(type);
      if (type == ScalarType::I16) v.set_value_mapping(0.5, -1024.0);
      const std::string what = std::string(scalar_name(type)) + " " + name;
      const std::string path = (dir / name).string();
      const VolumeWriter* writer = writer_for(path);
      ASSERT_NE(writer, nullptr) << what;
      EXPECT_EQ(writer->name, "NIfTI-1");
      writer->write(v, path, {});
      const Volume back = load_volume(path);
      EXPECT_EQ(back.type(), type) << what;
      EXPECT_EQ(back.dims(), v.dims()) << what;
      EXPECT_EQ(back.spacing_mm(), kSpacing) << what;
      EXPECT_TRUE(same_bytes(back, v)) << what;  // NaN, infinities and -0 bit for bit
      EXPECT_EQ(back.scale(), v.scale()) << what;
      EXPECT_EQ(back.offset(), v.offset()) << what;
      EXPECT_EQ(back.metadata().space, "RAS") << what;
      expect_lps_frame(back, kOrigin, v.metadata().axes, 0.0, what);
      // A gzip file is recognised by its first bytes, 1f 8b.
      const std::vector<std::byte> file = read_file_bytes(path);
      EXPECT_EQ(file[0] == std::byte{0x1f} && file[1] == std::byte{0x8b}, iends_with(name, ".gz")) << what;
    }
  }
}

TEST(NiftiWriter, HeaderFieldsAreThoseOfNifti1h) {
  TempDir dir;
  const struct {
    ScalarType type;
    std::int16_t datatype, bitpix;
  } codes[] = {{ScalarType::U8, 2, 8},     {ScalarType::I8, 256, 8},  {ScalarType::U16, 512, 16},
               {ScalarType::I16, 4, 16},   {ScalarType::U32, 768, 32}, {ScalarType::I32, 8, 32},
               {ScalarType::F32, 16, 32},  {ScalarType::F64, 64, 64}};
  for (const auto& code : codes) {
    const Volume v = telling_volume(code.type);
    const fs::path path = dir / "h.nii";
    write_nifti(v, path.string());
    const std::vector<std::byte> b = read_file_bytes(path);
    const std::string what(scalar_name(code.type));
    ASSERT_EQ(b.size(), 352 + v.byte_size()) << what;
    EXPECT_EQ(field_at<std::int32_t>(b, 0), 348) << what;                          // sizeof_hdr
    EXPECT_EQ(field_at<std::int16_t>(b, 40), 3) << what;                           // dim[0]
    EXPECT_EQ(field_at<std::int16_t>(b, 42), 5) << what;                           // dim[1]
    EXPECT_EQ(field_at<std::int16_t>(b, 44), 4) << what;
    EXPECT_EQ(field_at<std::int16_t>(b, 46), 3) << what;
    EXPECT_EQ(field_at<std::int16_t>(b, 70), code.datatype) << what;               // datatype
    EXPECT_EQ(field_at<std::int16_t>(b, 72), code.bitpix) << what;                 // bitpix
    EXPECT_EQ(field_at<float>(b, 80), 0.5f) << what;                               // pixdim[1]
    EXPECT_EQ(field_at<float>(b, 84), 0.25f) << what;
    EXPECT_EQ(field_at<float>(b, 88), 2.0f) << what;
    EXPECT_EQ(field_at<float>(b, 108), 352.0f) << what;                            // vox_offset
    EXPECT_EQ(field_at<float>(b, 112), 1.0f) << what;                              // scl_slope
    EXPECT_EQ(field_at<float>(b, 116), 0.0f) << what;                              // scl_inter
    EXPECT_EQ(static_cast<int>(b[123]), 2) << what;                                // xyzt_units: mm
    EXPECT_EQ(field_at<std::int16_t>(b, 252), 1) << what;                          // qform_code
    EXPECT_EQ(field_at<std::int16_t>(b, 254), 1) << what;                          // sform_code
    EXPECT_EQ(std::memcmp(b.data() + 344, "n+1", 4), 0) << what;                   // magic
    EXPECT_EQ(std::memcmp(b.data() + 348, "\0\0\0\0", 4), 0) << what;              // no extensions
    EXPECT_EQ(std::memcmp(b.data() + 352, v.bytes().data(), v.byte_size()), 0) << what;
    // The identity axes in LPS are x and y reversed in RAS: srow_x = (-0.5, 0, 0, 12.25), ...
    const float srow[3][4] = {{-0.5f, 0, 0, 12.25f}, {0, -0.25f, 0, -0.5f}, {0, 0, 2.0f, 7.0f}};
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t c = 0; c < 4; ++c)
        EXPECT_EQ(field_at<float>(b, 280 + 16 * r + 4 * c), srow[r][c]) << what << " srow " << r << c;
    // ... a rotation of 180 degrees about z: quaternion (0, 0, 1), qfac 1.
    EXPECT_EQ(field_at<float>(b, 76), 1.0f) << what;  // pixdim[0] = qfac
    EXPECT_EQ(field_at<float>(b, 256), 0.0f) << what;
    EXPECT_EQ(field_at<float>(b, 260), 0.0f) << what;
    EXPECT_EQ(field_at<float>(b, 264), 1.0f) << what;
    EXPECT_EQ(field_at<float>(b, 268), 12.25f) << what;  // qoffset_x
  }
}

TEST(NiftiWriter, OrientedAxesSurviveTheSformAndTheQform) {
  TempDir dir;
  const Vec3d origin{10.5, -20.25, 30.0};
  for (const NamedAxes& set : oriented_axis_sets()) {
    Volume v = volume_of<std::uint8_t>({3, 2, 2}, telling_values<std::uint8_t>(12), {0.5, 1.0, 2.0}, origin);
    v.mutable_metadata().space = "LPS";
    v.mutable_metadata().axes = set.axes;
    const std::string path = (dir / "o.nii").string();
    write_nifti(v, path);
    const Volume by_sform = load_volume(path);
    EXPECT_EQ(by_sform.metadata().space, "RAS") << set.name;
    EXPECT_EQ(by_sform.spacing_mm(), v.spacing_mm()) << set.name;
    expect_lps_frame(by_sform, origin, set.axes, 1e-6, set.name + " (sform)");
    // The same file with its sform switched off (sform_code 0) is read by its qform.
    std::vector<std::byte> bytes = read_file_bytes(path);
    const std::int16_t zero = 0;
    std::memcpy(bytes.data() + 254, &zero, sizeof zero);
    write_file_atomic(dir / "q.nii", bytes);
    const Volume by_qform = load_volume((dir / "q.nii").string());
    EXPECT_EQ(by_qform.metadata().space, "RAS") << set.name;
    expect_lps_frame(by_qform, origin, set.axes, 1e-6, set.name + " (qform)");
    const bool left_handed = set.name.find("left-handed") != std::string::npos;
    EXPECT_EQ(field_at<float>(bytes, 76), left_handed ? -1.0f : 1.0f) << set.name << ": qfac";
  }
}

TEST(NiftiWriter, ARasVolumeIsWrittenAsItIs) {
  TempDir dir;
  Volume v = volume_of<std::int16_t>({2, 2, 2}, telling_values<std::int16_t>(8), {1, 1, 1}, {-90, -126, -72});
  v.mutable_metadata().space = "RAS";
  write_nifti(v, (dir / "r.nii").string());
  const std::vector<std::byte> b = read_file_bytes(dir / "r.nii");
  const float srow[3][4] = {{1, 0, 0, -90}, {0, 1, 0, -126}, {0, 0, 1, -72}};
  for (std::size_t r = 0; r < 3; ++r)
    for (std::size_t c = 0; c < 4; ++c) EXPECT_EQ(field_at<float>(b, 280 + 16 * r + 4 * c), srow[r][c]) << r << c;
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(field_at<float>(b, 256 + 4 * i), 0.0f) << "quatern " << i;
  const Volume back = load_volume((dir / "r.nii").string());
  EXPECT_EQ(back.origin_mm(), (Vec3d{-90, -126, -72}));
  EXPECT_EQ(back.metadata().axes, v.metadata().axes);
}

TEST(NiftiWriter, RefusalsNameTheFileAndLeaveTheOldOneAlone) {
  TempDir dir;
  const fs::path path = dir / "keep.nii";
  write_text(path, "old contents");
  const Volume wide(Dims{40000, 1, 1}, ScalarType::U8);
  expect_error([&] { write_nifti(wide, path.string()); }, path.string(), "NIfTI-1 holds at most 32767 per axis");
  const Volume small = telling_volume(ScalarType::U8);
  expect_error([&] { write_nifti(small, path.string(), {.compress = true}); }, path.string(), "name the file .nii.gz");
  EXPECT_EQ(read_text(path), "old contents");
  // A folder that does not exist: the error names the file, and nothing is left anywhere.
  const std::string missing = (dir / "no" / "v.nii.gz").string();
  expect_error([&] { write_nifti(small, missing); }, missing, "cannot write");
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 1u);  // keep.nii only: no temporary file stays behind
}
