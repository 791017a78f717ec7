#pragma once
// The 2D editor's tools: select, one per registered 2D shape (widgets/shapes/shape_registry.h),
// and the paint brush; their names (scripts, dump_state), labels and number keys.
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include "widgets/shapes/shape_registry.h"

namespace tfwb::app::gui {

struct Tool {
  enum class Kind { Select, Create, Brush };
  Kind kind = Kind::Select;
  const ShapeInfo* shape = nullptr;  // Kind::Create: the 2D shape a click or drag creates
  bool operator==(const Tool&) const = default;
};

inline Tool select_tool() { return {}; }
inline Tool brush_tool() { return {Tool::Kind::Brush, nullptr}; }

// In toolbar order: select, each registered 2D shape, brush.
std::vector<Tool> tools_2d();
// "select", "brush" or the shape's registered name / its label.
const char* tool_name(const Tool& tool);
const char* tool_label(const Tool& tool);
std::optional<Tool> tool_named(std::string_view name);
// The number keys (1 .. 9) and their tools: 1 select, 6 brush (as always), the 2D shapes on the
// other digits in registry order.
std::vector<std::pair<int, Tool>> tool_keys();

}  // namespace tfwb::app::gui
