#pragma once
// The renderer's exception for failures of the graphics system itself (no context, a shader that
// does not compile, an incomplete framebuffer): not bad user input, so not tfwb::Error.
#include <stdexcept>
#include <string>

namespace tfwb {

class GlError : public std::runtime_error {
 public:
  explicit GlError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace tfwb
