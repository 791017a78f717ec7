// libFuzzer target: the legacy VTK reader (ASCII and BINARY STRUCTURED_POINTS, FIELD and COLOR_SCALARS sections) on the input as a .vtk file.
#include <cstddef>
#include <cstdint>

#include "classify/error.h"
#include "classify/io/vtk_legacy_reader.h"
#include "fuzz/targets/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    tfwb::read_vtk_legacy(tfwb::fuzz::write_input(data, size, "input.vtk"), {});
  } catch (const tfwb::Error&) {
  }
  return 0;
}
