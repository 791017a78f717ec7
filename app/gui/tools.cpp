#include "app/gui/tools.h"

#include <algorithm>

namespace tfwb::app::gui {

std::vector<Tool> tools_2d() {
  std::vector<Tool> tools{select_tool()};
  for (const ShapeInfo& s : registered_shapes())
    if (s.dimensions == 2) tools.push_back({Tool::Kind::Create, &s});
  tools.push_back(brush_tool());
  return tools;
}

const char* tool_name(const Tool& tool) {
  switch (tool.kind) {
    case Tool::Kind::Select: return "select";
    case Tool::Kind::Brush: return "brush";
    case Tool::Kind::Create: return tool.shape->name;
  }
  return "select";
}

const char* tool_label(const Tool& tool) {
  switch (tool.kind) {
    case Tool::Kind::Select: return "Select";
    case Tool::Kind::Brush: return "Brush";
    case Tool::Kind::Create: return tool.shape->label;
  }
  return "Select";
}

std::optional<Tool> tool_named(std::string_view name) {
  for (const Tool& t : tools_2d())
    if (name == tool_name(t)) return t;
  return std::nullopt;
}

std::vector<std::pair<int, Tool>> tool_keys() {
  std::vector<std::pair<int, Tool>> keys{{1, select_tool()}, {6, brush_tool()}};
  int digit = 2;
  for (const Tool& t : tools_2d()) {
    if (t.kind != Tool::Kind::Create) continue;
    if (digit == 6) ++digit;
    if (digit > 9) break;
    keys.push_back({digit++, t});
  }
  std::sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return keys;
}

}  // namespace tfwb::app::gui
