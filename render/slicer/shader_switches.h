#pragma once
// The values of the slice shaders' three many-valued switches, MODE, SLAB_PASS and
// CORRECTED_TF_READ (render/slicer/shaders/slice/inputs.glsl), declared once: shader_defines()
// (render/slicer/frame_plan.h) sets each switch to one of these names, and their numbers are
// prepended to every program as #define lines (shader_switch_values()). No value is 0, so a
// switch a program leaves undefined matches none of them.
#include <array>
#include <string>
#include <string_view>

namespace tfwb {

struct ShaderSwitchValue {
  std::string_view name;
  int value;
};

inline constexpr std::array kShaderSwitchValues{
    ShaderSwitchValue{"MODE_POST", 1}, ShaderSwitchValue{"MODE_PREINT", 2}, ShaderSwitchValue{"MODE_PRECLASS", 3},
    ShaderSwitchValue{"MODE_MIP", 4}, ShaderSwitchValue{"MODE_ISO", 5},
    ShaderSwitchValue{"SLAB_WHOLE", 1}, ShaderSwitchValue{"SLAB_EXIT", 2}, ShaderSwitchValue{"SLAB_INTERIOR", 3},
    ShaderSwitchValue{"SLAB_ENTRY", 4},
    ShaderSwitchValue{"CORRECTED_TF_NONE", 1}, ShaderSwitchValue{"CORRECTED_TF_INTERPOLATED", 2},
    ShaderSwitchValue{"CORRECTED_TF_NEAREST", 3},
};

// "#define MODE_POST 1\n..." for every value.
inline std::string shader_switch_values() {
  std::string text;
  for (const ShaderSwitchValue& v : kShaderSwitchValues)
    text += "#define " + std::string(v.name) + " " + std::to_string(v.value) + "\n";
  return text;
}

}  // namespace tfwb
