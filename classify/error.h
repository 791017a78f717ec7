#pragma once
// The one exception type of tfwb's loaders and parsers: it names the file, the position in it
// (a line, a byte offset, a JSON path; empty when the whole file is meant) and a sentence a
// user can act on. The command line prints what() and exits non-zero.
#include <stdexcept>
#include <string>

namespace tfwb {

class Error : public std::runtime_error {
 public:
  Error(std::string file, std::string position, std::string message);

  const std::string& file() const { return file_; }
  const std::string& position() const { return position_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_, position_, message_;
};

// "line 12" etc., for the position argument.
std::string line_position(std::size_t line_number);

}  // namespace tfwb
