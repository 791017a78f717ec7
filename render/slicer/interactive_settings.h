#pragma once
// The reduced frame drawn while a person drags (a camera, a widget, a slider): what the
// workbench shows during interaction and `tfwb render --progressive` measures.
//   - half the width and height (at least 1 pixel), shown upscaled to the full size;
//   - a quarter of the sample rate, at most 0.5 samples per voxel (a quarter of an explicit
//     count, at least 1), drawn as many to a slice as the full frame asks (samples_per_slab);
//   - preint drawn as post: the pre-integration table belongs to the full rate's slab length
//     and would have to be rebuilt for the reduced one, and for every changed TF;
//   - trilinear reconstruction: a cubic filter (FrameSettings::filter) costs 8 to 64 texture
//     reads a sample, the still frame shows it.
// Everything else (camera, shading, lighting, TF) stays as in the full frame.
#include "render/frame_settings.h"

namespace tfwb {

FrameSettings interactive_settings(const FrameSettings& full);

}  // namespace tfwb
