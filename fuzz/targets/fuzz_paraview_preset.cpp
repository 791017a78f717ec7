// libFuzzer target: the ParaView colour-map preset importer (a list of presets or one).
#include <cstddef>
#include <cstdint>
#include <string>

#include "classify/error.h"
#include "widgets/paraview_preset.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    tfwb::import_paraview_preset(std::string(reinterpret_cast<const char*>(data), size), "fuzz.json");
  } catch (const tfwb::Error&) {
  }
  return 0;
}
