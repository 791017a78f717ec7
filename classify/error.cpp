#include "classify/error.h"

namespace tfwb {
namespace {
std::string format_error(const std::string& file, const std::string& position,
                         const std::string& message) {
  // "file: position: message"; without a file (a command-line option, say) "position: message".
  std::string text = file;
  if (!position.empty()) text.append(text.empty() ? "" : ": ").append(position);
  text.append(text.empty() ? "" : ": ").append(message);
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
