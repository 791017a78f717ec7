// Lookups in the render mode table (classify/render_mode.h).
#include "classify/render_mode.h"

#include <vector>

#include "classify/io/text_parse.h"

namespace tfwb {

std::optional<RenderMode> parse_mode(std::string_view name) {
  for (const RenderModeInfo& info : kRenderModes)
    if (name == info.name) return info.mode;
  return std::nullopt;
}

std::string mode_list(std::string_view separator, std::string_view last_separator, bool (*keep)(RenderMode)) {
  std::vector<std::string_view> names;
  for (const RenderModeInfo& info : kRenderModes)
    if (!keep || keep(info.mode)) names.push_back(info.name);
  return join_list(names, separator, last_separator);
}

std::string mode_names(std::string_view conjunction, bool (*keep)(RenderMode)) {
  std::string last = " ";  // built piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + temporary
  last += conjunction;
  last += ' ';
  return mode_list(", ", last, keep);
}

}  // namespace tfwb
