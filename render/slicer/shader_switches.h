#pragma once
// The values of the slice shaders' three many-valued switches, MODE, SLAB_PASS and
// CORRECTED_TF_READ (render/slicer/shaders/slice/inputs.glsl), declared once: shader_defines()
// (render/slicer/frame_plan.h) sets each switch to one of these names, and their numbers are
// prepended to every program as #define lines (shader_switch_values()). No value is 0, so a
// switch a program leaves undefined matches none of them. MODE's values come from the modes
// table (classify/render_mode.h): MODE_<NAME> for each mode, numbered in the table's order.
#include <array>
#include <cctype>
#include <string>
#include <string_view>

#include "classify/render_mode.h"

namespace tfwb {

struct ShaderSwitchValue {
  std::string_view name;
  int value;
};

inline constexpr std::array kShaderSwitchValues{
    ShaderSwitchValue{"SLAB_WHOLE", 1}, ShaderSwitchValue{"SLAB_EXIT", 2}, ShaderSwitchValue{"SLAB_INTERIOR", 3},
    ShaderSwitchValue{"SLAB_ENTRY", 4},
    ShaderSwitchValue{"CORRECTED_TF_NONE", 1}, ShaderSwitchValue{"CORRECTED_TF_INTERPOLATED", 2},
    ShaderSwitchValue{"CORRECTED_TF_NEAREST", 3},
};

// The name MODE takes for `mode`: "MODE_" and the mode's name in capitals ("MODE_POST").
inline std::string shader_mode_value(RenderMode mode) {
  std::string name = "MODE_";
  for (const char* c = mode_name(mode); *c; ++c) name += static_cast<char>(std::toupper(static_cast<unsigned char>(*c)));
  return name;
}

// "#define MODE_POST 1\n..." for every value.
inline std::string shader_switch_values() {
  std::string text;
  for (const RenderModeInfo& m : kRenderModes)
    text += "#define " + shader_mode_value(m.mode) + " " + std::to_string(static_cast<int>(m.mode) + 1) + "\n";
  for (const ShaderSwitchValue& v : kShaderSwitchValues)
    text += "#define " + std::string(v.name) + " " + std::to_string(v.value) + "\n";
  return text;
}

}  // namespace tfwb
