// libFuzzer target: the VTK XML image data reader (pugixml, ascii/base64/appended data, zlib, LZ4 and LZMA blocks) on the input as a .vti file.
#include <cstddef>
#include <cstdint>

#include "classify/error.h"
#include "classify/io/vti_reader.h"
#include "fuzz/targets/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    tfwb::read_vti(tfwb::fuzz::write_input(data, size, "input.vti"), {});
  } catch (const tfwb::Error&) {
  }
  return 0;
}
