#pragma once
// Base64 (RFC 4648, with padding) for the binary parts of tfwb's JSON formats (the preset's
// paint layer).
#include <cstdint>
#include <string>
#include <vector>

#include "widgets/strict_json.h"

namespace tfwb {

std::string base64_encode(const std::vector<std::uint8_t>& bytes);
// Strict: length a multiple of 4, only the alphabet, '=' only as the last one or two characters;
// anything else fails at `where`.
std::vector<std::uint8_t> base64_decode(const std::string& text, const JsonNode& where);

}  // namespace tfwb
