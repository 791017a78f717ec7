#pragma once
// Texture units, as slice.frag.glsl and saturated_mask.frag.glsl bind them.
#include "render/gl/gl_api.h"

namespace tfwb {

enum TextureUnit : GLuint {
  kScalarUnit = 0, kGradientUnit, kTfColorUnit, kTfExtraUnit, kPreintUnit, kClassifiedUnit, kPreint3DUnit,
  kLightBufferUnit, kLightMapUnit, kPreintIndirectUnit, kPreintIndirect3DUnit, kCompositedUnit, kCorrectedTfUnit, kPreintIntegralsUnit,
  kPreintIntegralsIndirectUnit
};

}  // namespace tfwb
