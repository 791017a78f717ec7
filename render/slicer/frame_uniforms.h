#pragma once
// The uniforms every pass of a frame shares, set on one program for the rays it follows (the
// eye's, or the light's in the light pass).
#include "render/frame_settings.h"
#include "render/gl/gl_api.h"
#include "render/slicer/frame_plan.h"

namespace tfwb {

void set_frame_uniforms(const GlApi& gl, GLuint program, const FramePlan& plan, const FrameSettings& settings,
                        const LoadedScene& loaded, const CameraFrame& rays);

}  // namespace tfwb
