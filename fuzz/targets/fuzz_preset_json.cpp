// libFuzzer target: tfwb's preset JSON parser (every member's type and range checked).
#include <cstddef>
#include <cstdint>
#include <string>

#include "classify/error.h"
#include "widgets/preset_json.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    tfwb::preset_from_json(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  } catch (const tfwb::Error&) {
  }
  return 0;
}
