#pragma once
// The lighting of a TF document's render settings (presets, the workbench, `tfwb render`):
// model, light direction (eye space), colour, blur angle and phase asymmetry, sanitized as
// widgets/render_settings.h says. The command line's own lighting options are app/lighting_args.h.
#include "render/frame_settings.h"
#include "widgets/render_settings.h"

namespace tfwb {

void apply_render_lighting(const RenderSettings& render, FrameSettings& settings);

}  // namespace tfwb
