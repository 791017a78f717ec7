// libFuzzer target: the workbench's script parser (app/gui/script.cpp), which expands each line
// into frames before any window opens.
#include <cstddef>
#include <cstdint>
#include <string>

#include "app/gui/script.h"
#include "classify/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    tfwb::app::gui::parse_script(std::string(reinterpret_cast<const char*>(data), size), "fuzz.txt");
  } catch (const tfwb::Error&) {
  }
  return 0;
}
