#include "widgets/strict_json.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <optional>
#include <vector>

#include "classify/error.h"

namespace tfwb {
namespace {

using json = nlohmann::json;

// Builds the DOM like nlohmann's own SAX-DOM parser, but refuses duplicate keys (which
// nlohmann would silently resolve) and keeps the path of every open container for messages.
class StrictSax : public nlohmann::json_sax<json> {
 public:
  json root;
  std::optional<std::pair<std::string, std::string>> duplicate;  // path, key
  std::optional<std::pair<std::size_t, std::string>> syntax;     // byte offset, message

  bool null() override { return add(json(nullptr)); }
  bool boolean(bool v) override { return add(json(v)); }
  bool number_integer(number_integer_t v) override { return add(json(v)); }
  bool number_unsigned(number_unsigned_t v) override { return add(json(v)); }
  bool number_float(number_float_t v, const string_t&) override { return add(json(v)); }
  bool string(string_t& v) override { return add(json(v)); }
  bool binary(binary_t&) override { return false; }  // JSON text has no binary values
  bool start_object(std::size_t) override { return open(json::object()); }
  bool start_array(std::size_t) override { return open(json::array()); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }

  bool key(string_t& k) override {
    json& object = *stack_.back();
    if (object.contains(k)) {
      duplicate = std::pair{path() + "/" + json_pointer_segment(k), k};
      return false;
    }
    key_ = k;
    return true;
  }

  bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& ex) override {
    // nlohmann's message reads "[json.exception.parse_error.101] parse error at line 1, column 2:
    // syntax error while parsing value - invalid literal; last read: 'x'": keep what follows the
    // position, which we state ourselves.
    std::string what = ex.what();
    if (const auto bracket = what.find("] "); bracket != std::string::npos) what = what.substr(bracket + 2);
    if (const auto colon = what.find(": "); colon != std::string::npos && what.rfind("parse error", 0) == 0)
      what = what.substr(colon + 2);
    syntax = std::pair{position, what};
    return false;
  }

 private:
  std::vector<json*> stack_;
  std::vector<std::string> segments_;  // path segment of each open container below the root
  std::string key_;

  std::string path() const {
    std::string p;
    for (const std::string& s : segments_) p += "/" + s;
    return p;
  }

  // Places v into the open container (or as the root); returns where it went.
  json* place(json&& v) {
    if (stack_.empty()) {
      root = std::move(v);
      return &root;
    }
    json& parent = *stack_.back();
    if (parent.is_array()) {
      parent.push_back(std::move(v));
      return &parent.back();
    }
    json& slot = parent[key_];
    slot = std::move(v);
    return &slot;
  }
  bool add(json&& v) {
    place(std::move(v));
    return true;
  }
  bool open(json&& container) {
    std::string segment;
    if (!stack_.empty())
      segment = stack_.back()->is_array() ? std::to_string(stack_.back()->size()) : json_pointer_segment(key_);
    json* p = place(std::move(container));
    if (!stack_.empty()) segments_.push_back(segment);
    stack_.push_back(p);
    return true;
  }
  bool close() {
    stack_.pop_back();
    if (!segments_.empty() && stack_.size() == segments_.size()) segments_.pop_back();
    return true;
  }
};

// nlohmann reports the offset just past the offending token; its first character is more useful.
std::size_t token_start(const std::string& text, std::size_t past_end) {
  if (text.empty()) return 0;
  std::size_t p = std::min(past_end, text.size()) - (past_end > 0 ? 1 : 0);
  const auto word = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '+' || c == '-'; };
  if (text[p] == '"') {  // a string: back to its opening quote (one not escaped by a backslash)
    for (std::size_t q = p; q-- > 0;) {
      if (text[q] != '"') continue;
      std::size_t slashes = 0;
      while (q >= slashes + 1 && text[q - slashes - 1] == '\\') ++slashes;
      if (slashes % 2 == 0) return q;
    }
    return p;
  }
  if (word(text[p]))  // a number or literal
    while (p > 0 && word(text[p - 1])) --p;
  return p;
}

}  // namespace

std::string line_column_position(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return line_position(line) + ", column " + std::to_string(column);
}

std::string json_pointer_segment(std::string_view key) {
  std::string s;
  for (char c : key) {
    if (c == '~') s += "~0";
    else if (c == '/') s += "~1";
    else s += c;
  }
  return s;
}

json parse_strict_json(const std::string& text, const std::string& source) {
  StrictSax sax;
  const bool ok = json::sax_parse(text, &sax, json::input_format_t::json, /*strict=*/true);
  if (sax.duplicate) throw Error(source, sax.duplicate->first, "the key '" + sax.duplicate->second + "' appears twice");
  if (sax.syntax) {
    throw Error(source, line_column_position(text, token_start(text, sax.syntax->first)),
                "malformed JSON: " + sax.syntax->second);
  }
  if (!ok) throw Error(source, "", "malformed JSON");
  return std::move(sax.root);
}

namespace {
void format_into(const nlohmann::ordered_json& v, std::size_t group, std::size_t indent, std::string& out) {
  const std::string pad(indent, ' '), inner(indent + 2, ' ');
  if (v.is_object()) {
    if (v.empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    std::size_t k = 0;
    for (const auto& [key, member] : v.items()) {
      out += inner + nlohmann::ordered_json(key).dump() + ": ";
      format_into(member, group, indent + 2, out);
      out += ++k < v.size() ? ",\n" : "\n";
    }
    out += pad + "}";
    return;
  }
  if (v.is_array()) {
    if (v.empty()) {
      out += "[]";
      return;
    }
    const bool scalars = std::none_of(v.begin(), v.end(), [](const auto& e) { return e.is_structured(); });
    if (scalars && (group == 0 || v.size() <= 2 * group)) {
      out += "[";
      for (std::size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + v[i].dump();
      out += "]";
      return;
    }
    out += "[\n";
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (scalars) {
        if (i % group == 0) out += inner;
        out += v[i].dump();
        out += i + 1 == v.size() ? "\n" : ((i + 1) % group == 0 ? ",\n" : ", ");
      } else {
        out += inner;
        format_into(v[i], group, indent + 2, out);
        out += i + 1 < v.size() ? ",\n" : "\n";
      }
    }
    out += pad + "]";
    return;
  }
  out += v.dump();
}
}  // namespace

std::string format_json(const nlohmann::ordered_json& value, std::size_t group) {
  std::string out;
  format_into(value, group, 0, out);
  out += "\n";
  return out;
}

std::string json_type_phrase(const json& v) {
  switch (v.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string (\"" + v.get<std::string>().substr(0, 40) + "\")";
    case json::value_t::boolean: return v.get<bool>() ? "true" : "false";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: return "the integer " + v.dump();
    case json::value_t::number_float: return "the number " + v.dump();
    case json::value_t::binary: return "binary data";
    case json::value_t::discarded: break;
  }
  return "nothing";
}

void JsonNode::fail(const std::string& message) const { throw Error(*source_, position(), message); }

void JsonNode::expect_object(const std::vector<const char*>& required, const std::vector<const char*>& optional) const {
  if (!value_->is_object()) fail("expected an object, got " + json_type_phrase(*value_));
  for (const char* k : required)
    if (!value_->contains(k))
      throw Error(*source_, path_ + "/" + json_pointer_segment(k), std::string("the required field '") + k + "' is missing");
  const auto known = [&](const std::string& k) {
    for (const auto* keys : {&required, &optional})
      for (const char* name : *keys)
        if (k == name) return true;
    return false;
  };
  for (const auto& [k, v] : value_->items()) {
    if (known(k)) continue;
    std::string expected;
    for (const auto* keys : {&required, &optional})
      for (const char* name : *keys) expected += (expected.empty() ? "" : ", ") + std::string(name);
    throw Error(*source_, path_ + "/" + json_pointer_segment(k), "unknown field '" + k + "' (expected: " + expected + ")");
  }
}

void JsonNode::expect_member(const char* key) const {
  if (!value_->is_object()) fail("expected an object, got " + json_type_phrase(*value_));
  if (!value_->contains(key))
    throw Error(*source_, path_ + "/" + json_pointer_segment(key), std::string("the required field '") + key + "' is missing");
}

bool JsonNode::has(const char* key) const { return value_->is_object() && value_->contains(key); }

JsonNode JsonNode::operator[](const char* key) const {
  return JsonNode(value_->at(key), path_ + "/" + json_pointer_segment(key), *source_);
}

void JsonNode::expect_array() const {
  if (!value_->is_array()) fail("expected an array, got " + json_type_phrase(*value_));
}

void JsonNode::expect_array(std::size_t n) const {
  expect_array();
  if (value_->size() != n)
    fail("expected an array of " + std::to_string(n) + " elements, got " + std::to_string(value_->size()));
}

std::size_t JsonNode::size() const { return value_->size(); }

JsonNode JsonNode::at(std::size_t index) const {
  return JsonNode((*value_)[index], path_ + "/" + std::to_string(index), *source_);
}

double JsonNode::number() const {
  if (!value_->is_number()) fail("expected a number, got " + json_type_phrase(*value_));
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("the number is not finite");  // cannot come from JSON text; kept for safety
  return v;
}

namespace {
std::string format_number(double v) { return json(v).dump(); }
}  // namespace

double JsonNode::number(double lo, double hi) const {
  const double v = number();
  if (v < lo || v > hi)
    fail(format_number(v) + " is outside the allowed range [" + format_number(lo) + ", " + format_number(hi) + "]");
  return v;
}

std::uint64_t JsonNode::integer(std::uint64_t lo, std::uint64_t hi) const {
  if (value_->is_number_unsigned() || (value_->is_number_integer() && value_->get<std::int64_t>() >= 0)) {
    const auto v = value_->get<std::uint64_t>();
    if (v < lo || v > hi)
      fail(std::to_string(v) + " is outside the allowed range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  if (value_->is_number_integer())
    fail(value_->dump() + " is outside the allowed range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  fail("expected an integer, got " + json_type_phrase(*value_));
}

bool JsonNode::boolean() const {
  if (!value_->is_boolean()) fail("expected true or false, got " + json_type_phrase(*value_));
  return value_->get<bool>();
}

std::string JsonNode::string() const {
  if (!value_->is_string()) fail("expected a string, got " + json_type_phrase(*value_));
  return value_->get<std::string>();
}

std::string JsonNode::choice(std::initializer_list<const char*> choices) const {
  return choice(std::span<const char* const>(choices.begin(), choices.size()));
}

std::string JsonNode::choice(std::span<const char* const> choices) const {
  std::string list;
  for (const char* c : choices) list += (list.empty() ? "\"" : ", \"") + std::string(c) + "\"";
  if (!value_->is_string()) fail("expected one of " + list + ", got " + json_type_phrase(*value_));
  const std::string s = value_->get<std::string>();
  for (const char* c : choices)
    if (s == c) return s;
  fail("\"" + s + "\" is not one of " + list);
}

}  // namespace tfwb
