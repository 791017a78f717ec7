// libFuzzer target: the MetaImage header parser on the input, then the whole reader on the input
// as a .mha file (LOCAL data raw, zlib or text; detached names resolve beside it).
#include <cstddef>
#include <cstdint>
#include <span>

#include "classify/error.h"
#include "classify/io/metaimage_header.h"
#include "classify/io/metaimage_reader.h"
#include "fuzz/targets/fuzz_input_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    tfwb::parse_metaimage_header(std::span(reinterpret_cast<const std::byte*>(data), size), "fuzz.mha");
  } catch (const tfwb::Error&) {
  }
  try {
    tfwb::read_metaimage(tfwb::fuzz::write_input(data, size, "input.mha"));
  } catch (const tfwb::Error&) {
  }
  return 0;
}
