// libFuzzer target: the NRRD header parser on the input, then the whole reader (attached data,
// raw, gzip, ascii, hex, byte and line skips) on the input as a .nrrd file.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "classify/error.h"
#include "classify/io/nrrd_header.h"
#include "classify/io/nrrd_reader.h"
#include "fuzz/targets/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    tfwb::parse_nrrd_header(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.nrrd");
  } catch (const tfwb::Error&) {
  }
  try {
    tfwb::read_nrrd(tfwb::fuzz::write_input(data, size, "input.nrrd"));
  } catch (const tfwb::Error&) {
  }
  return 0;
}
