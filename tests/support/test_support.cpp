#include "support/test_support.h"

#include <stdexcept>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <random>
#include <sys/wait.h>

namespace tfwb::test {

std::filesystem::path shared_data_dir() {
  std::filesystem::path dir = TFWB_SHARED_DATA_DIR;
  if (const char* env = std::getenv("TFWB_DATA_DIR")) dir = env;
  std::error_code ec;
  return std::filesystem::is_directory(dir, ec) ? std::filesystem::canonical(dir) : std::filesystem::path();
}

TempDir::TempDir() {
  std::random_device rd;
  path_ = std::filesystem::temp_directory_path() / ("tfwb-test-" + std::to_string(rd()) + std::to_string(rd()));
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

CommandResult run_command(const std::string& command_line) {
  CommandResult result;
  const std::string full = command_line + " 2>&1";
  std::FILE* pipe = popen(full.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer;
  std::size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::string tfwb_exe() { return TFWB_TFWB_EXE; }
std::string teem_unu() {
  const std::string path = TFWB_TEEM_UNU;
  return path.find("NOTFOUND") == std::string::npos ? path : std::string();
}

std::optional<double> number_after(const std::string& text, const std::string& label) {
  const auto at = text.find(label);
  if (at == std::string::npos) return std::nullopt;
  try {
    return std::stod(text.substr(at + label.size()));
  } catch (const std::logic_error&) {
    return std::nullopt;
  }
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string quoted(const std::filesystem::path& path) {
  std::string q(1, '\'');  // built up, not "'" + ... + "'" (a false -Wrestrict of GCC 12)
  q += path.string();
  q += '\'';
  return q;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::string render_cmd(const std::string& args) { return tfwb_exe() + " render synthetic:sphere:32 " + args + " 2>&1"; }

}  // namespace tfwb::test
