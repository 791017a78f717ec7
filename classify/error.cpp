#include "classify/error.h"

namespace tfwb {
namespace {
std::string format_error(const std::string& file, const std::string& position,
                         const std::string& message) {
  std::string text = file.empty() ? std::string("tfwb") : file;
  if (!position.empty()) text.append(": ").append(position);
  text.append(": ").append(message);
  return text;
}
}  // namespace

Error::Error(std::string file, std::string position, std::string message)
    : std::runtime_error(format_error(file, position, message)),
      file_(std::move(file)),
      position_(std::move(position)),
      message_(std::move(message)) {}

std::string line_position(std::size_t line_number) { return "line " + std::to_string(line_number); }

}  // namespace tfwb
