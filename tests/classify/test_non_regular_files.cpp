// A FIFO (or a socket or device) where a file is expected blocked the reader forever: as a
// volume, as NRRD's detached data file, MetaImage's ElementDataFile, a raw file or a preset.
// Each is refused at once, naming the path (MetaImage names its header's line and the data file).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <string>

#include "classify/error.h"
#include "classify/io/metaimage_reader.h"
#include "classify/io/nrrd_reader.h"
#include "classify/io/volume_io.h"
#include "support/test_support.h"
#include "widgets/preset_json.h"

using namespace tfwb;

namespace {

std::string fifo(const test::TempDir& dir, const std::string& name) {
  const std::string path = (dir / name).string();
  if (mkfifo(path.c_str(), 0600) != 0) ADD_FAILURE() << "cannot make the FIFO " << path;
  return path;
}

template <class Read>
void expect_refused(const Read& read, const std::string& path) {
  try {
    read();
    ADD_FAILURE() << path << " was read";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();  // as the file, or in the sentence
    EXPECT_NE(std::string(e.what()).find("is not a regular file"), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(NonRegularFiles, AFifoAsAVolumeIsRefused) {
  test::TempDir dir;
  const std::string path = fifo(dir, "pipe.nrrd");
  expect_refused([&] { load_volume(path); }, path);
  const std::string nifti = fifo(dir, "pipe.nii");
  expect_refused([&] { load_volume(nifti); }, nifti);
  const std::string raw = fifo(dir, "pipe.raw");
  RawOptions options;
  options.dims = {2, 2, 2};
  expect_refused([&] { load_volume(raw, {.raw = options, .read = {}}); }, raw);
}

TEST(NonRegularFiles, AFifoAsADetachedDataFileIsRefused) {
  test::TempDir dir;
  const std::string data = fifo(dir, "data.raw");
  test::write_text(dir / "h.nhdr", "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\ndata file: data.raw\n");
  expect_refused([&] { read_nrrd((dir / "h.nhdr").string()); }, data);
  test::write_text(dir / "h.mhd", "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n"
                                  "ElementDataFile = data.raw\n");
  expect_refused([&] { read_metaimage((dir / "h.mhd").string()); }, data);
}

TEST(NonRegularFiles, AFifoAsAPresetIsRefused) {
  test::TempDir dir;
  const std::string path = fifo(dir, "preset.json");
  expect_refused([&] { load_preset(path); }, path);
}
