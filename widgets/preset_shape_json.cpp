#include "widgets/preset_shape_json.h"

#include <array>
#include <string>
#include <vector>

namespace tfwb {
namespace {

// Writes each field under its key.
struct FieldWriter {
  nlohmann::ordered_json& out;
  void number(const char* key, const char*, double v, const FieldRange&) { out[key] = v; }
  void flag(const char* key, const char*, bool v) { out[key] = v; }
  template <class E, std::size_t N>
  void choice(const char* key, const char*, E v, const std::array<const char*, N>& names) {
    out[key] = names[static_cast<std::size_t>(v)];
  }
};

// Collects the keys.
struct FieldKeys {
  std::vector<const char*>& keys;
  void number(const char* key, const char*, double, const FieldRange&) { keys.push_back(key); }
  void flag(const char* key, const char*, bool) { keys.push_back(key); }
  template <class E, std::size_t N>
  void choice(const char* key, const char*, E, const std::array<const char*, N>&) {
    keys.push_back(key);
  }
};

// Reads each field from its key.
struct FieldReader {
  const JsonNode& node;
  void number(const char* key, const char*, double& v, const FieldRange&) { v = node[key].number(); }
  void flag(const char* key, const char*, bool& v) { v = node[key].boolean(); }
  template <class E, std::size_t N>
  void choice(const char* key, const char*, E& v, const std::array<const char*, N>& names) {
    const std::string name = node[key].choice(std::vector<const char*>(names.begin(), names.end()));
    for (std::size_t i = 0; i < N; ++i)
      if (name == names[i]) v = static_cast<E>(i);
  }
};

}  // namespace

nlohmann::ordered_json shape_to_json(const WidgetShape& shape) {
  nlohmann::ordered_json out = nlohmann::ordered_json::object();
  out["kind"] = shape_name(shape);
  FieldWriter writer{out};
  visit_fields(shape, writer);
  return out;
}

WidgetShape shape_from_json(const JsonNode& node) {
  node.expect_member("kind");
  std::vector<const char*> kinds;
  for (const ShapeInfo& s : registered_shapes()) kinds.push_back(s.name);
  WidgetShape shape = find_shape(node["kind"].choice(kinds))->make_default();
  std::vector<const char*> keys{"kind"};
  FieldKeys collect{keys};
  visit_fields(shape, collect);
  node.expect_object(keys, {});  // exactly the fields of this kind
  FieldReader reader{node};
  visit_fields(shape, reader);
  return shape;
}

}  // namespace tfwb
