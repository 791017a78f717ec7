#pragma once
// How numbers and free text go into the names, descriptions, comments and notes of a ParaView
// preset exchange (paraview_preset.cpp, paraview_preset_read.cpp, paraview_preset_export.cpp).
#include <cstddef>
#include <string>

#include <nlohmann/json.hpp>

namespace tfwb::paraview_detail {

// A number as JSON writes it (shortest round trip).
inline std::string format_number(double v) { return nlohmann::json(v).dump(); }

// `s` with control characters as spaces, cut to at most `max_bytes` bytes without splitting a
// UTF-8 sequence.
inline std::string one_line(std::string s, std::size_t max_bytes) {
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = ' ';
  if (s.size() > max_bytes) {
    std::size_t cut = max_bytes;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;  // keep UTF-8 whole
    s.resize(cut);
  }
  return s;
}

}  // namespace tfwb::paraview_detail
