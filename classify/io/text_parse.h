#pragma once
// Small, strict text helpers for the readers of text headers: trimming, splitting into words,
// case-insensitive comparison, and number parsing where the whole token must be the number
// (no trailing characters, no locale) so "12abc" or "1,5" is an error rather than 12 or 1.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tfwb {

// Removes spaces, tabs, CR and LF at both ends.
std::string_view trim(std::string_view text);

// Splits at runs of spaces and tabs; no empty words.
std::vector<std::string_view> split_words(std::string_view text);

bool iequals(std::string_view a, std::string_view b);
// "a, b or c": the items with `separator` between them and `last_separator` before the last.
std::string join_list(const std::vector<std::string_view>& items, std::string_view separator,
                      std::string_view last_separator);
// Whether `text` ends with `suffix`, compared case-insensitively (file names: "HEAD.NII.GZ").
bool iends_with(std::string_view text, std::string_view suffix);

// A decimal or exponent number ("4", "-0.5", "4.000000e+000", "+2"); also inf and nan,
// which callers that need finite values must reject themselves.
std::optional<double> parse_double(std::string_view token);

// A decimal integer ("42", "-1", "+7") that fits into int64.
std::optional<std::int64_t> parse_int64(std::string_view token);

// The numbers first, first + step, ... up to last, as a numbered file pattern gives them (NRRD's
// "data file: NAME first last step", MetaImage's "ElementDataFile = NAME first last step"),
// counted without overflow for any int64 values: how many there are (saturating at
// UINT64_MAX) and whether the last one is `last` exactly. Nothing when step is 0 or the steps
// go away from last.
struct NumberedRange {
  std::uint64_t count = 0;
  bool ends_at_last = false;
};
std::optional<NumberedRange> numbered_range(std::int64_t first, std::int64_t last, std::int64_t step);
// The decimal digits of |number|, without a sign; INT64_MIN included, whose magnitude no int64 holds.
std::string magnitude_digits(std::int64_t number);
// The i-th of them, first + i * step, for i < count (which keeps it between first and last).
std::int64_t numbered_value(std::int64_t first, std::int64_t step, std::uint64_t i);

// Puts a token into single quotes for messages: bytes outside printable ASCII as \xNN, and
// shortened to 60 characters.
std::string quote_token(std::string_view token);

}  // namespace tfwb
