// libFuzzer target: the DICOM reader (GDCM parses, tfwb groups, places and decodes) on the input
// as the one file of a folder, read as a file and as the folder.
#include <cstddef>
#include <cstdint>

#include "classify/error.h"
#include "classify/io/dicom_reader.h"
#include "fuzz/targets/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = tfwb::fuzz::write_input(data, size, "input.dcm");
  try {
    tfwb::read_dicom(path, {});
  } catch (const tfwb::Error&) {
  }
  try {
    tfwb::read_dicom(tfwb::fuzz::input_folder().string(), {});
  } catch (const tfwb::Error&) {
  }
  return 0;
}
