#pragma once
// The texture units of the slice shaders, declared once: the C++ side binds by TextureUnit, and
// the GLSL side's `layout(binding = UNIT_...)` takes the numbers from #define lines made from
// this table (texture_unit_defines(), prepended to every program), so the two cannot drift.
#include <array>
#include <string>
#include <string_view>

#include "render/gl/gl_api.h"

namespace tfwb {

enum TextureUnit : GLuint {
  kScalarUnit = 0, kGradientUnit, kTfColorUnit, kTfExtraUnit, kPreintUnit, kPreint3DUnit,
  kLightBufferUnit, kLightMapUnit, kPreintIndirectUnit, kPreintIndirect3DUnit, kCompositedUnit, kCorrectedTfUnit,
  kPreintIntegralsUnit, kPreintIntegralsIndirectUnit, kYAxisUnit, kFilterCoefficientsUnit, kEnvironmentUnit,
  kTextureUnitCount
};

struct TextureUnitEntry {
  TextureUnit unit;
  std::string_view define;   // the macro the GLSL binding names
  std::string_view sampler;  // the sampler bound there
};

inline constexpr std::array<TextureUnitEntry, kTextureUnitCount> kTextureUnits{{
    {kScalarUnit, "UNIT_SCALAR", "scalar_volume"},
    {kGradientUnit, "UNIT_GRADIENT", "gradient_volume"},
    {kTfColorUnit, "UNIT_TF_COLOR", "tf_color"},
    {kTfExtraUnit, "UNIT_TF_EXTRA", "tf_extra"},
    {kPreintUnit, "UNIT_PREINT", "preint_table"},
    {kPreint3DUnit, "UNIT_PREINT_3D", "preint_table_3d"},
    {kLightBufferUnit, "UNIT_LIGHT_BUFFER", "light_buffer"},
    {kLightMapUnit, "UNIT_LIGHT_MAP", "light_map"},
    {kPreintIndirectUnit, "UNIT_PREINT_INDIRECT", "preint_indirect"},
    {kPreintIndirect3DUnit, "UNIT_PREINT_INDIRECT_3D", "preint_indirect_3d"},
    {kCompositedUnit, "UNIT_COMPOSITED", "composited"},
    {kCorrectedTfUnit, "UNIT_CORRECTED_TF", "corrected_tf"},
    {kPreintIntegralsUnit, "UNIT_PREINT_INTEGRALS", "preint_integrals"},
    {kPreintIntegralsIndirectUnit, "UNIT_PREINT_INTEGRALS_INDIRECT", "preint_integrals_indirect"},
    {kYAxisUnit, "UNIT_Y_AXIS", "y_axis_volume"},
    {kFilterCoefficientsUnit, "UNIT_FILTER_COEFFICIENTS", "filter_coefficients"},
    {kEnvironmentUnit, "UNIT_ENVIRONMENT", "environment_map"},
}};

// Every entry at the index of its unit: the table lists each unit once.
constexpr bool texture_units_in_order() {
  for (std::size_t i = 0; i < kTextureUnits.size(); ++i)
    if (kTextureUnits[i].unit != i) return false;
  return true;
}
static_assert(texture_units_in_order(), "kTextureUnits must list the units in order, each once");

// "#define UNIT_SCALAR 0\n..." for every unit.
inline std::string texture_unit_defines() {
  std::string text;
  for (const TextureUnitEntry& e : kTextureUnits)
    text += "#define " + std::string(e.define) + " " + std::to_string(static_cast<unsigned>(e.unit)) + "\n";
  return text;
}

}  // namespace tfwb
