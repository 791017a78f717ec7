// libFuzzer target: the VolVis SLC reader (header, icon, run-length slices) on the input as a .slc file.
#include <cstddef>
#include <cstdint>

#include "classify/error.h"
#include "classify/io/slc_reader.h"
#include "fuzz/targets/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    tfwb::read_slc(tfwb::fuzz::write_input(data, size, "input.slc"));
  } catch (const tfwb::Error&) {
  }
  return 0;
}
