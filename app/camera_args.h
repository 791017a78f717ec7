#pragma once
// The image size and camera options that `tfwb render` and `tfwb export paraview` share, and
// their translation into a frame's size and camera; every refusal names its option. The camera
// is in the volume's world space (docs/orientation.md): apply_volume_orientation puts the volume's
// box into it once the volume is loaded.
#include <CLI/CLI.hpp>

#include <string>

#include "classify/volume.h"
#include "render/frame_settings.h"

namespace tfwb::app {

struct CameraArgs {
  std::string size = "512x512";
  double azimuth = 30.0, elevation = 20.0, zoom = 1.0;
  std::string view;          // "", one of +x -x +y -y +z -z, or an anatomical view (anterior ...)
  double fov = 0.0;          // > 0: perspective with this field of view in degrees
  double eye_distance = 0.0;  // perspective: the eye this far from the box centre (mm)
};

// Adds --size, --azimuth, --elevation, --zoom, --view (with `view_help`), --perspective and
// --eye-distance to `command`.
void add_camera_options(CLI::App& command, CameraArgs& args, const std::string& view_help);

// Sets settings' width, height and camera. Throws tfwb::Error naming the option: a size outside
// parse_size's range, an unknown view, a non-finite angle, a zoom that is not positive and
// finite, a field of view outside (0, 170), an eye distance without --perspective or not positive.
// An anatomical view is only checked for its name here: apply_volume_orientation places it.
void apply_camera_args(const CameraArgs& args, FrameSettings& settings);

// Sets settings.camera.box_axes from the volume's orientation and resolves an anatomical --view in
// its space. Throws tfwb::Error naming the volume and --view when the view is anatomical and the
// volume has no anatomical space. Returns a note when the axes were orthonormalised, else "".
std::string apply_volume_orientation(const CameraArgs& args, const Volume& volume, FrameSettings& settings);

}  // namespace tfwb::app
