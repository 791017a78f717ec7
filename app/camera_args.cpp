#include "app/camera_args.h"

#include <cmath>

#include "app/cli_parse.h"
#include "classify/error.h"
#include "render/anatomical_view.h"

namespace tfwb::app {

void add_camera_options(CLI::App& command, CameraArgs& args, const std::string& view_help) {
  command.add_option("--size", args.size, "Image size WIDTHxHEIGHT")->capture_default_str();
  auto* az = command.add_option("--azimuth", args.azimuth, "Camera azimuth in degrees")->capture_default_str();
  auto* el = command.add_option("--elevation", args.elevation, "Camera elevation in degrees")->capture_default_str();
  command.add_option("--zoom", args.zoom, "Magnification (1 fits the volume's bounding sphere)")->capture_default_str();
  command.add_option("--view", args.view, view_help)->excludes(az)->excludes(el);
  command.add_option("--perspective", args.fov, "Perspective projection with this field of view in degrees");
  command.add_option("--eye-distance", args.eye_distance,
                     "Perspective: the eye this many mm from the box centre (inside the box when small)");
}

void apply_camera_args(const CameraArgs& a, FrameSettings& settings) {
  std::tie(settings.width, settings.height) = parse_size(a.size);
  if (!a.view.empty()) {
    const auto v = is_anatomical_view(a.view) ? axis_view("-y") : axis_view(a.view);  // placed later
    if (!v)
      throw Error("", "--view", "--view expects +x, -x, +y, -y, +z, -z or an anatomical view (" +
                                    std::string(anatomical_view_names()) + "), got '" + a.view + "'");
    settings.camera = *v;
  } else {
    if (!std::isfinite(a.azimuth)) throw Error("", "--azimuth", "--azimuth must be a finite angle in degrees");
    if (!std::isfinite(a.elevation)) throw Error("", "--elevation", "--elevation must be a finite angle in degrees");
    settings.camera.azimuth_deg = a.azimuth;
    settings.camera.elevation_deg = a.elevation;
  }
  if (!(a.zoom > 0.0) || !std::isfinite(a.zoom)) throw Error("", "--zoom", "--zoom must be positive and finite");
  settings.camera.zoom = a.zoom;
  if (a.fov != 0.0) {
    if (!(a.fov > 0.0 && a.fov < 170.0)) throw Error("", "--perspective", "--perspective expects a field of view in (0, 170) degrees");
    settings.camera.projection = Projection::Perspective;
    settings.camera.fov_deg = a.fov;
  }
  if (a.eye_distance != 0.0) {
    if (a.fov == 0.0) throw Error("", "--eye-distance", "--eye-distance needs --perspective");
    if (!(a.eye_distance > 0.0) || !std::isfinite(a.eye_distance))
      throw Error("", "--eye-distance", "--eye-distance must be a positive distance in mm");
    settings.camera.eye_distance_mm = a.eye_distance;
  }
}

std::string apply_volume_orientation(const CameraArgs& a, const Volume& volume, FrameSettings& settings) {
  const VolumeMetadata& m = volume.metadata();
  const BoxOrientation o = box_orientation(m);
  settings.camera.box_axes = o.axes;
  if (is_anatomical_view(a.view)) {
    const auto v = anatomical_view(a.view, m.space);
    if (!v)
      throw Error(volume.source(), "--view",
                  "--view " + a.view +
                      " needs a volume with an anatomical orientation (LPS or RAS space), and this volume has no orientation" +
                      (m.space.empty() ? std::string() : " in an anatomical space (its space is '" + m.space + "')"));
    settings.camera.axis = v->axis;
  }
  if (o.shear_deg > 0.0 || o.degenerate) return volume.source() + ": " + orientation_summary(o, m.space);
  return {};
}

}  // namespace tfwb::app
