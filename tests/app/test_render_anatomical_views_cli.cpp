// tfwb render --view anterior ... superior: 3D Slicer's anatomical views in the volume's own
// space, LPS or RAS alike, and the refusals of views a volume cannot have.
#include <gtest/gtest.h>

#include <string>

#include "classify/io/nifti_writer.h"
#include "classify/io/nrrd_writer.h"
#include "render/image/image_io.h"
#include "support/oriented_volumes.h"
#include "support/test_support.h"

namespace tfwb {
namespace {

// One blob at the patient's left, anterior and superior of the box centre, stored in `space`
// with identity axes (RAS: left is -x, anterior +y; LPS: left +x, anterior -y).
Volume blob_at_left_anterior_superior(const std::string& space) {
  const double lps = space == "LPS" ? 1.0 : -1.0;
  const double cx = 12.0 + 6.0 * lps, cy = 12.0 - 6.0 * lps, cz = 18.0;
  Volume v({24, 24, 24}, ScalarType::F32);
  auto voxels = v.mutable_voxels<float>();
  for (std::size_t k = 0; k < 24; ++k)
    for (std::size_t j = 0; j < 24; ++j)
      for (std::size_t i = 0; i < 24; ++i) {
        const double d2 = (i + 0.5 - cx) * (i + 0.5 - cx) + (j + 0.5 - cy) * (j + 0.5 - cy) + (k + 0.5 - cz) * (k + 0.5 - cz);
        voxels[v.index(i, j, k)] = static_cast<float>(std::exp(-d2 / 8.0));
      }
  v.mutable_metadata().space = space;
  return v;
}

struct Expected {
  const char* view;
  int x;  // +1: the blob right of the image centre, -1 left
  int y;  // +1: below the centre, -1 above
};
// left-anterior-superior blob: anterior view shows the patient's left on the image's right,
// superior looks down with anterior up and the patient's left on the image's left.
constexpr Expected kExpected[] = {{"anterior", 1, -1}, {"posterior", -1, -1}, {"left", -1, -1},
                                  {"right", 1, -1},    {"superior", -1, -1},  {"inferior", 1, -1}};

void expect_blob_sides(const std::filesystem::path& volume, const test::TempDir& dir) {
  for (const Expected& e : kExpected) {
    const std::filesystem::path out = dir / "v.pfm";
    const auto r = test::run_command(test::tfwb_exe() + " render " + test::quoted(volume) +
                                     " --size 40x40 --tf ramp --background 0,0,0 --view " +
                                     e.view + " --float " + test::quoted(out) + " -o " + test::quoted(dir / "v.png") +
                                     " 2>&1");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const test::Centroid c = test::light_centroid(read_pfm(out));
    EXPECT_GT(e.x * (c.x - 20.0), 4.0) << volume.filename() << " " << e.view << ": blob at x " << c.x;
    EXPECT_GT(e.y * (c.y - 20.0), 4.0) << volume.filename() << " " << e.view << ": blob at y " << c.y;
  }
}

TEST(RenderAnatomicalViewsCli, NiftiInRasPutsThePatientsSidesWhereSlicerDoes) {
  test::TempDir dir;
  write_nifti(blob_at_left_anterior_superior("RAS"), (dir / "las.nii").string());
  expect_blob_sides(dir / "las.nii", dir);
}

TEST(RenderAnatomicalViewsCli, NrrdInLpsPutsThePatientsSidesWhereSlicerDoes) {
  test::TempDir dir;
  write_nrrd(blob_at_left_anterior_superior("LPS"), (dir / "las.nrrd").string());
  expect_blob_sides(dir / "las.nrrd", dir);
}

TEST(RenderAnatomicalViewsCli, AnAnatomicalViewOfAVolumeWithoutOrientationIsRefused) {
  const auto r = test::run_command(test::render_cmd("--size 16x16 --view anterior -o /dev/null"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--view anterior needs a volume with an anatomical orientation"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("synthetic:sphere:32"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("has no orientation"), std::string::npos) << r.output;
}

TEST(RenderAnatomicalViewsCli, AnUnknownViewNameListsTheAnatomicalOnes) {
  const auto r = test::run_command(test::render_cmd("--size 16x16 --view front -o /dev/null"));
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.output.find("--view expects +x, -x, +y, -y, +z, -z or an anatomical view (anterior posterior left right "
                          "superior inferior), got 'front'"),
            std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace tfwb
