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
//
// A large volume's reduced frame can still take seconds (512^3, shaded 2D TF, llvmpipe: 2.5 s).
// `load` >= 1 reduces it further, as ParaView's and VTK's interactive frames are reduced to a
// desired update rate: a frame costs about pixels x samples, so the pixels and the sample rate
// each fall by sqrt(load), down to 64 pixels a side (or the reduced frame's own, when smaller)
// and 1/32 sample per voxel (or 8 slices of an explicit count). next_interactive_load steers it
// from the last reduced frame's drawing time towards a target.
#include "render/frame_settings.h"

namespace tfwb {

inline constexpr double kMaxInteractiveLoad = 1024.0;

FrameSettings interactive_settings(const FrameSettings& full, double load = 1.0);

// The load for the next reduced frame, given the last one's `load` and its drawing time: the
// cost taken as inversely proportional to the load, corrected by (frame_ms / target_ms)^0.75 (a
// damped step, so that noise in the times does not make it swing), within [1, kMaxInteractiveLoad].
double next_interactive_load(double load, double frame_ms, double target_ms);

}  // namespace tfwb
