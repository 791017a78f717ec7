// tfwb render draws in the volume's world space: one object stored in two index layouts whose
// axes say so (x mirrored in a NIfTI sform, turned 90 degrees in a MetaImage TransformMatrix)
// renders the same image from the same view, on the GPU and in the reference, while the same
// voxels without their axes do not.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "classify/io/nifti_writer.h"
#include "render/image/image_io.h"
#include "support/oriented_volumes.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

using test::Layout;

// Views of every kind: orbits from either side, axis views, perspective, shading, shadows.
const std::vector<std::string> kViews = {
    "",  // the default orbit
    "--azimuth 200 --elevation -35",
    "--view +x",
    "--view -z",
    "--azimuth 110 --elevation 50 --perspective 35",
    "--azimuth -60 --elevation 15 --shade",
    "--azimuth 40 --elevation 30 --lighting shadows",
};

RgbaImage render(const std::filesystem::path& volume, const std::string& view, bool reference,
                 const test::TempDir& dir) {
  const std::filesystem::path out = dir / "image.pfm";
  const auto r = test::run_command(test::tfwb_exe() + " render " + test::quoted(volume) + " --size 40x36 " + view +
                                   (reference ? " --reference --reference-step 0.25" : "") + " --float " +
                                   test::quoted(out) + " -o " + test::quoted(dir / "image.png") + " 2>&1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return read_pfm(out);
}

// The TurnedZ layout as a MetaImage: the raw floats and a header with its TransformMatrix.
void write_metaimage(const Volume& v, const std::filesystem::path& path, const std::string& matrix) {
  const auto& d = v.dims();
  const auto& s = v.spacing_mm();
  const auto bytes = v.bytes();
  test::write_text(path.string() + ".raw", std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  test::write_text(path, "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n"
                         "TransformMatrix = " + matrix + "\nDimSize = " + std::to_string(d[0]) + " " +
                             std::to_string(d[1]) + " " + std::to_string(d[2]) + "\nElementSpacing = " +
                             std::to_string(s[0]) + " " + std::to_string(s[1]) + " " + std::to_string(s[2]) +
                             "\nElementType = MET_FLOAT\nElementDataFile = " + path.filename().string() + ".raw\n");
}

// Each view, GPU and reference: `a` and `b` agree to float rounding (measured: GPU RMSE 1e-8 to
// 7e-8, the reference exactly); `a` and `unoriented` differ (RMSE 5e-3 to 0.18).
constexpr double kFloatNoise = 1e-6;
void expect_same_images(const std::filesystem::path& a, const std::filesystem::path& b,
                        const std::filesystem::path& unoriented, const test::TempDir& dir) {
  for (const std::string& view : kViews) {
    for (const bool reference : {false, true}) {
      const RgbaImage ia = render(a, view, reference, dir), ib = render(b, view, reference, dir);
      const RgbaImage iu = render(unoriented, view, reference, dir);
      const std::string what = (reference ? "reference, view '" : "GPU, view '") + view + "'";
      ASSERT_EQ(ia.width, 40) << what;
      const ImageError same = compare_images(ib, ia), other = compare_images(iu, ia);
      EXPECT_LT(same.rmse, kFloatNoise) << what << ", max abs " << same.max_abs;
      // Looking along the mirrored axis only the depth order differs: the smallest difference.
      EXPECT_GT(other.rmse, 2e-3) << what << ": the unoriented voxels should draw another image";
    }
  }
}

TEST(RenderOrientationCli, NiftiMirroredByItsSformDrawsTheSameImage) {
  test::TempDir dir;
  write_nifti(test::oriented_volume(Layout::Identity, "RAS"), (dir / "a.nii").string());
  write_nifti(test::oriented_volume(Layout::MirroredX, "RAS"), (dir / "b.nii").string());
  write_nifti(test::oriented_volume(Layout::MirroredX, "RAS", /*with_axes=*/false), (dir / "u.nii").string());
  expect_same_images(dir / "a.nii", dir / "b.nii", dir / "u.nii", dir);
}

TEST(RenderOrientationCli, MetaImageTurnedByItsTransformMatrixDrawsTheSameImage) {
  test::TempDir dir;
  write_metaimage(test::oriented_volume(Layout::Identity, ""), dir / "a.mhd", "1 0 0 0 1 0 0 0 1");
  // Row i is the world direction of index axis i: x along +y, y along -x.
  write_metaimage(test::oriented_volume(Layout::TurnedZ, ""), dir / "b.mhd", "0 1 0 -1 0 0 0 0 1");
  write_metaimage(test::oriented_volume(Layout::TurnedZ, ""), dir / "u.mhd", "1 0 0 0 1 0 0 0 1");
  expect_same_images(dir / "a.mhd", dir / "b.mhd", dir / "u.mhd", dir);
}

// A volume without axes draws as it always did: an identity sform gives the image of the same
// voxels from a format without orientation, bit for bit.
TEST(RenderOrientationCli, IdentityAxesDrawExactlyAsWithoutOrientation) {
  test::TempDir dir;
  write_nifti(test::oriented_volume(Layout::Identity, "RAS"), (dir / "a.nii").string());
  const Volume plain = test::oriented_volume(Layout::Identity, "");
  const auto bytes = plain.bytes();
  test::write_text(dir / "a.raw", std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  test::write_text(dir / "a.nhdr", "NRRD0004\ntype: float\ndimension: 3\nsizes: 20 16 12\nspacings: 1 1.25 1.5\n"
                                   "endian: little\nencoding: raw\ndata file: a.raw\n");
  for (const std::string& view : {std::string(), std::string("--view -y --shade")}) {
    const RgbaImage a = render(dir / "a.nii", view, false, dir), b = render(dir / "a.nhdr", view, false, dir);
    EXPECT_EQ(compare_images(a, b).max_abs, 0.0) << view;
  }
}

TEST(RenderOrientationCli, InfoSaysWhichSpaceAndHowTheVolumeIsDrawn) {
  test::TempDir dir;
  write_nifti(test::oriented_volume(Layout::MirroredX, "RAS"), (dir / "b.nii").string());
  write_metaimage(test::oriented_volume(Layout::TurnedZ, ""), dir / "t.mhd", "0 1 0 -1 0 0 0 0 1");
  const auto mirrored = test::run_command(test::tfwb_exe() + " info " + test::quoted(dir / "b.nii") + " 2>&1");
  ASSERT_EQ(mirrored.exit_code, 0) << mirrored.output;
  EXPECT_NE(mirrored.output.find("space        RAS (patient coordinates, mm)"), std::string::npos) << mirrored.output;
  EXPECT_NE(mirrored.output.find("rendering    drawn mirrored (index x reversed) into RAS space"), std::string::npos)
      << mirrored.output;
  const auto turned = test::run_command(test::tfwb_exe() + " info " + test::quoted(dir / "t.mhd") + " 2>&1");
  EXPECT_NE(turned.output.find("orientation  PRS: index axes x (0, 1, 0), y (-1, 0, 0), z (0, 0, 1)"), std::string::npos)
      << turned.output;
  EXPECT_NE(turned.output.find("rendering    drawn rotated into LPS space"), std::string::npos) << turned.output;
  const auto plain = test::run_command(test::tfwb_exe() + " info synthetic:sphere:16 2>&1");
  EXPECT_NE(plain.output.find("rendering    drawn as stored (index axes along the axes' world space (no anatomical space))"),
            std::string::npos)
      << plain.output;
}

// --export-scene writes the field in its index frame: a camera carried into a mirrored box is not
// one a peer can hold, so it is refused; a turned box exports.
TEST(RenderOrientationCli, ExportSceneRefusesAMirroredVolume) {
  test::TempDir dir;
  write_nifti(test::oriented_volume(Layout::MirroredX, "RAS"), (dir / "b.nii").string());
  const auto r = test::run_command(test::tfwb_exe() + " render " + test::quoted(dir / "b.nii") +
                                   " --size 16x16 --tf ramp --export-scene " +
                                   test::quoted(dir / "scene") + " -o " + test::quoted(dir / "b.png") + " 2>&1");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--export-scene writes the field in its index frame, and this volume's axes are a mirror"),
            std::string::npos)
      << r.output;
  write_metaimage(test::oriented_volume(Layout::TurnedZ, ""), dir / "t.mhd", "0 1 0 -1 0 0 0 0 1");
  const auto turned = test::run_command(test::tfwb_exe() + " render " + test::quoted(dir / "t.mhd") +
                                        " --size 16x16 --tf ramp --export-scene " + test::quoted(dir / "scene") + " -o " +
                                        test::quoted(dir / "t.png") + " 2>&1");
  EXPECT_EQ(turned.exit_code, 0) << turned.output;
}

// Axes 10 degrees from orthogonal (NRRD space directions) are drawn orthonormalised, and both
// info and render say so; axes that span no volume are drawn as stored, with a note.
TEST(RenderOrientationCli, ShearedAxesAreDrawnOrthonormalisedWithANote) {
  test::TempDir dir;
  const Volume v = test::oriented_volume(Layout::Identity, "");
  const auto bytes = v.bytes();
  test::write_text(dir / "s.raw", std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  test::write_text(dir / "s.nhdr", "NRRD0004\ntype: float\ndimension: 3\nspace: left-posterior-superior\n"
                                   "sizes: 20 16 12\nspace directions: (1,0,0) (0.2170602,1.2310096,0) (0,0,1.5)\n"
                                   "endian: little\nencoding: raw\ndata file: s.raw\n");
  const auto info = test::run_command(test::tfwb_exe() + " info " + test::quoted(dir / "s.nhdr") + " 2>&1");
  ASSERT_EQ(info.exit_code, 0) << info.output;
  EXPECT_NE(info.output.find("degrees from orthogonal and drawn orthonormalised (x kept, then y)"), std::string::npos)
      << info.output;
  const auto render = test::run_command(test::tfwb_exe() + " render " + test::quoted(dir / "s.nhdr") +
                                        " --size 16x16 -o " + test::quoted(dir / "s.png") + " 2>&1");
  ASSERT_EQ(render.exit_code, 0) << render.output;
  EXPECT_NE(render.output.find("tfwb: note: " + (dir / "s.nhdr").string() +
                               ": drawn as stored (index axes along LPS space); the axes are 10"),
            std::string::npos)
      << render.output;
  // Axes that span no volume (x and y the same) are drawn as stored, and said so.
  test::write_text(dir / "d.nhdr", "NRRD0004\ntype: float\ndimension: 3\nspace: left-posterior-superior\n"
                                   "sizes: 20 16 12\nspace directions: (1,0,0) (1,0,0) (0,0,1)\n"
                                   "endian: little\nencoding: raw\ndata file: s.raw\n");
  const auto flat = test::run_command(test::tfwb_exe() + " render " + test::quoted(dir / "d.nhdr") + " --size 16x16 -o " +
                                      test::quoted(dir / "d.png") + " 2>&1");
  ASSERT_EQ(flat.exit_code, 0) << flat.output;
  EXPECT_NE(flat.output.find(": drawn as stored: the file's axes span no volume"), std::string::npos) << flat.output;
}

}  // namespace
}  // namespace tfwb
