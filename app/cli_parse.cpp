#include "app/cli_parse.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "classify/error.h"
#include "classify/io/text_parse.h"
#include "render/frame_settings.h"

namespace tfwb::app {

std::pair<int, int> parse_size(const std::string& text, const std::string& option) {
  const auto x = text.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument(text);
    std::size_t used_w = 0, used_h = 0;
    const int w = std::stoi(text.substr(0, x), &used_w), h = std::stoi(text.substr(x + 1), &used_h);
    if (used_w != x || used_h != text.size() - x - 1 || w <= 0 || h <= 0 || w > 16384 || h > 16384)
      throw std::invalid_argument(text);
    return {w, h};
  } catch (const std::logic_error&) {
    throw Error("", option, option + " expects WIDTHxHEIGHT with both in 1..16384, got '" + text + "'");
  }
}

std::vector<std::string> split_list(const std::string& text, const std::string& option) {
  std::vector<std::string> items;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty() || item.find(' ') != std::string::npos)
      throw Error("", option, option + " expects a comma-separated list without spaces or empty items, got '" + text + "'");
    items.push_back(item);
  }
  if (items.empty()) throw Error("", option, option + " needs at least one item");
  return items;
}

std::vector<double> parse_positive_numbers(const std::string& text, const std::string& option) {
  std::vector<double> numbers;
  for (const std::string& item : split_list(text, option)) {
    std::size_t used = 0;
    double v = 0.0;
    try {
      v = std::stod(item, &used);
    } catch (const std::logic_error&) {
      used = 0;
    }
    if (used != item.size() || !(v > 0.0) || !std::isfinite(v))
      throw Error("", option, option + " expects positive numbers, got '" + item + "'");
    numbers.push_back(v);
  }
  return numbers;
}

Rgbf parse_background(const std::string& text) {
  Rgbf c{};
  std::stringstream in(text);
  std::string item;
  int n = 0;
  while (std::getline(in, item, ',')) {
    std::stringstream one(item);
    float v = -1.f;
    if (n == 3 || !(one >> v) || !(one >> std::ws).eof() || !(v >= 0.f && v <= 1.f))
      throw Error("", "--background", "--background expects r,g,b with each in [0, 1], got '" + text + "'");
    c[n++] = v;
  }
  if (n != 3) throw Error("", "--background", "--background expects r,g,b with each in [0, 1], got '" + text + "'");
  return c;
}

// "X0:X1,Y0:Y1,Z0:Z1", whole non-negative voxel indices.
VoxelBox parse_crop(const std::string& text, const std::string& option) {
  const std::string usage = "expects X0:X1,Y0:Y1,Z0:Z1 (voxel indices, each range half-open: first:last "
                            "keeps first .. last - 1), got '" + text + "'";
  VoxelBox box;
  std::stringstream in(text);
  std::string range;
  std::size_t axis = 0;
  while (std::getline(in, range, ',')) {
    const std::size_t colon = range.find(':');
    if (axis == 3 || colon == std::string::npos) throw Error("", option, usage);
    const auto first = parse_int64(range.substr(0, colon));
    const auto last = parse_int64(range.substr(colon + 1));
    if (!first || !last || *first < 0 || *last < 0) throw Error("", option, usage);
    box.begin[axis] = static_cast<std::size_t>(*first);
    box.end[axis] = static_cast<std::size_t>(*last);
    ++axis;
  }
  if (axis != 3 || text.empty() || text.back() == ',') throw Error("", option, usage);
  return box;
}

int parse_samples_per_slab(const std::string& text) {
  if (text == "auto") return kAutomaticSamplesPerSlab;
  int m = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), m);
  if (ec != std::errc() || end != text.data() + text.size() || m < 1 || m > kMaxSamplesPerSlab)
    throw Error("", "--samples-per-slab",
                "--samples-per-slab expects auto or 1 to " + std::to_string(kMaxSamplesPerSlab) + ", got '" + text + "'");
  return m;
}

}  // namespace tfwb::app
