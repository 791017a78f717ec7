#pragma once
// The image size and camera options that `tfwb render` and `tfwb export paraview` share, and
// their translation into a frame's size and camera; every refusal names its option.
#include <CLI/CLI.hpp>

#include <string>

#include "render/frame_settings.h"

namespace tfwb::app {

struct CameraArgs {
  std::string size = "512x512";
  double azimuth = 30.0, elevation = 20.0, zoom = 1.0;
  std::string view;          // "" or one of +x -x +y -y +z -z
  double fov = 0.0;          // > 0: perspective with this field of view in degrees
  double eye_distance = 0.0;  // perspective: the eye this far from the box centre (mm)
};

// Adds --size, --azimuth, --elevation, --zoom, --view (with `view_help`), --perspective and
// --eye-distance to `command`.
void add_camera_options(CLI::App& command, CameraArgs& args, const std::string& view_help);

// Sets settings' width, height and camera. Throws tfwb::Error naming the option: a size outside
// parse_size's range, an unknown view, a non-finite angle, a zoom that is not positive and
// finite, a field of view outside (0, 170), an eye distance without --perspective or not positive.
void apply_camera_args(const CameraArgs& args, FrameSettings& settings);

}  // namespace tfwb::app
