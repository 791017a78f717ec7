#pragma once
// Strict JSON reading (and the one pretty-printer) for tfwb's file formats (presets, ParaView colour maps): the text must be
// one JSON value (RFC 8259), object keys must be unique, numbers must fit a double, and a
// malformed file is reported with its line and column. Values are then checked against a schema
// with JsonNode, whose errors name the JSON path (RFC 6901) of the offending value.
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace tfwb {

// Parses `text`; throws Error(source, "line L, column C", what is wrong) for malformed JSON and
// Error(source, json path, ...) for a duplicate key.
nlohmann::json parse_strict_json(const std::string& text, const std::string& source);

// "line L, column C" (both from 1) of the byte at `offset` in `text`.
std::string line_column_position(std::string_view text, std::size_t offset);

// A JSON pointer segment: '~' -> "~0", '/' -> "~1".
std::string json_pointer_segment(std::string_view key);

// A value together with where it is, for schema checks. Every accessor throws
// Error(source, path, message) when the value is not what the schema says.
class JsonNode {
 public:
  JsonNode(const nlohmann::json& value, std::string path, const std::string& source)
      : value_(&value), path_(std::move(path)), source_(&source) {}

  const nlohmann::json& value() const { return *value_; }
  const std::string& path() const { return path_; }          // "" for the root
  const std::string& source() const { return *source_; }
  std::string position() const { return path_.empty() ? "/" : path_; }
  [[noreturn]] void fail(const std::string& message) const;

  // An object with exactly these keys: every `required` one, any of `optional`, nothing else.
  void expect_object(std::initializer_list<const char*> required,
                     std::initializer_list<const char*> optional = {}) const {
    expect_object(std::vector<const char*>(required), std::vector<const char*>(optional));
  }
  void expect_object(const std::vector<const char*>& required, const std::vector<const char*>& optional) const;
  void expect_member(const char* key) const;  // an object that has this key (others are not checked)
  bool has(const char* key) const;  // object member present
  JsonNode operator[](const char* key) const;  // object member (must exist: expect_object first)

  void expect_array() const;
  void expect_array(std::size_t size) const;  // exactly `size` elements
  std::size_t size() const;  // array elements
  JsonNode at(std::size_t index) const;  // array element

  bool is_null() const { return value_->is_null(); }
  double number() const;                      // any JSON number (all are finite)
  double number(double lo, double hi) const;  // ... inside [lo, hi]
  std::uint64_t integer(std::uint64_t lo, std::uint64_t hi) const;  // a JSON integer in [lo, hi]
  bool boolean() const;
  std::string string() const;
  // One of `choices`; the message lists them.
  std::string choice(std::initializer_list<const char*> choices) const;
  std::string choice(std::span<const char* const> choices) const;

 private:
  const nlohmann::json* value_;
  std::string path_;
  const std::string* source_;
};

// Pretty-prints `value` with two-space indentation and keys in their insertion order. Arrays of
// scalars stay on one line when they have at most 2 * group elements, else `group` per line
// (group 0: always one line). Numbers print in the shortest form that reads back to the same
// double (nlohmann's dump), so formatting a parsed text again gives the same bytes.
std::string format_json(const nlohmann::ordered_json& value, std::size_t group = 4);

// "a string", "an array", ... for messages.
std::string json_type_phrase(const nlohmann::json& value);

}  // namespace tfwb
