// libFuzzer target: the NIfTI-1 header decoder on the input, then the whole reader on the input
// as a .nii file (plain or gzip, recognised by its magic bytes).
#include <cstddef>
#include <cstdint>
#include <span>

#include "classify/error.h"
#include "classify/io/nifti_header.h"
#include "classify/io/nifti_reader.h"
#include "fuzz/targets/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const auto header = tfwb::decode_nifti1_header(std::span(reinterpret_cast<const std::byte*>(data), size), "fuzz.nii");
    (void)tfwb::nifti1_layout(header, "fuzz.nii");
  } catch (const tfwb::Error&) {
  }
  try {
    tfwb::read_nifti(tfwb::fuzz::write_input(data, size, "input.nii"));
  } catch (const tfwb::Error&) {
  }
  return 0;
}
