#include "classify/io/text_parse.h"

#include <charconv>

namespace tfwb {
namespace {
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f'; }
char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

// std::from_chars rejects a leading '+'; the formats we read allow one.
std::string_view without_plus(std::string_view token) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+') token.remove_prefix(1);
  return token;
}
}  // namespace

std::string_view trim(std::string_view text) {
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

std::vector<std::string_view> split_words(std::string_view text) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && is_space(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !is_space(text[i])) ++i;
    if (i > start) words.push_back(text.substr(start, i - start));
  }
  return words;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (lower(a[i]) != lower(b[i])) return false;
  return true;
}

std::string join_list(const std::vector<std::string_view>& items, std::string_view separator,
                      std::string_view last_separator) {
  std::string text;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) text += i + 1 == items.size() ? last_separator : separator;
    text += items[i];
  }
  return text;
}

bool iends_with(std::string_view text, std::string_view suffix) {
  return text.size() >= suffix.size() && iequals(text.substr(text.size() - suffix.size()), suffix);
}

std::optional<double> parse_double(std::string_view token) {
  token = without_plus(token);
  if (token.empty()) return std::nullopt;
  double value = 0.0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return value;
}

std::optional<std::int64_t> parse_int64(std::string_view token) {
  token = without_plus(token);
  if (token.empty()) return std::nullopt;
  std::int64_t value = 0;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (ec != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return value;
}

std::optional<NumberedRange> numbered_range(std::int64_t first, std::int64_t last, std::int64_t step) {
  if (step == 0 || (last != first && (last > first) != (step > 0))) return std::nullopt;
  // Differences and magnitudes in unsigned arithmetic, where INT64_MIN - INT64_MAX and
  // |INT64_MIN| are representable.
  const auto u = [](std::int64_t v) { return static_cast<std::uint64_t>(v); };
  const std::uint64_t span = last >= first ? u(last) - u(first) : u(first) - u(last);
  const std::uint64_t stride = step > 0 ? u(step) : std::uint64_t{0} - u(step);
  const std::uint64_t steps = span / stride;
  return NumberedRange{steps == UINT64_MAX ? UINT64_MAX : steps + 1, span % stride == 0};
}

std::string magnitude_digits(std::int64_t number) {
  const auto u = static_cast<std::uint64_t>(number);
  return std::to_string(number < 0 ? std::uint64_t{0} - u : u);
}

std::int64_t numbered_value(std::int64_t first, std::int64_t step, std::uint64_t i) {
  // Modulo 2^64, whose result is the int64 between first and last.
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(first) + i * static_cast<std::uint64_t>(step));
}

std::string quote_token(std::string_view token) {
  constexpr std::size_t kMax = 60;
  std::string text = "'";
  for (char c : token.substr(0, kMax)) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 32 && u < 127) {
      text.push_back(c);
    } else {
      static const char* hex = "0123456789abcdef";
      text.append("\\x").push_back(hex[u >> 4]);
      text.push_back(hex[u & 15]);
    }
  }
  if (token.size() > kMax) text.append("...");
  text.append("'");
  return text;
}

}  // namespace tfwb
