// `tfwb export paraview`'s files: render.py for pvbatch / pvpython and README.txt (scene/paraview_export.h).
#include "scene/paraview_export.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <span>
#include <sstream>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/vti_writer.h"
#include "render/camera.h"
#include "render/optics.h"
#include "scene/paraview_script.h"

namespace tfwb {
namespace {

std::string num(double v) { return round_trip_number(v); }  // scene/paraview_script.h

namespace fs = std::filesystem;

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return text;
}

std::string vec(const glm::dvec3& v) {
  std::ostringstream out;
  out << '[' << num(v.x) << ", " << num(v.y) << ", " << num(v.z) << ']';
  return out.str();
}

// Python string literal (the script's paths and names).
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\\' || c == '\'') out += '\\';
    out += c;
  }
  return out + "'";
}

bool axes_are_identity(const Volume& volume) {
  const auto& a = volume.metadata().axes;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (std::abs(a[i][j] - (i == j ? 1.0 : 0.0)) > 1e-12) return false;
  return true;
}

// The frame the script's camera is in: tfwb's box frame (the volume's index frame, centred), with x
// negated where the box's axes are a mirror of world space, so that ParaView's camera (whose
// right is forward x up) sees what tfwb draws; the .vti is then written mirrored in x to match.
CameraFrame paraview_frame(const ScalarField& field, const FrameSettings& settings) {
  CameraFrame frame = make_camera_frame(settings.camera, field.extent_mm(), field.spacing_mm, settings.width, settings.height);
  if (frame.mirrored) {
    for (glm::dvec3* v : {&frame.eye, &frame.target, &frame.forward, &frame.right, &frame.up}) v->x = -v->x;
    frame.mirrored = false;
  }
  return frame;
}

// Voxel i of each x row moved to nx - 1 - i.
void mirror_x(Volume& volume) {
  const std::size_t nx = volume.dims()[0], size = scalar_size(volume.type()), row = nx * size;
  const std::span<std::byte> bytes = volume.mutable_bytes();
  for (std::size_t start = 0; start < bytes.size(); start += row)
    for (std::size_t i = 0; i < nx / 2; ++i)
      std::swap_ranges(bytes.begin() + start + i * size, bytes.begin() + start + (i + 1) * size,
                       bytes.begin() + start + (nx - 1 - i) * size);
}

// The 1D TF's table entries as ParaView's RGBPoints (x, r, g, b) and Points (x, alpha, 0.5, 0)
// over data values: entry i at s_i = i / (n - 1), x = lo + s_i (hi - lo).
std::string tf_1d_lines(const TfTable1D& tf, const ValueWindow& window) {
  std::ostringstream rgb, alpha;
  const std::size_t n = tf.entries.size();
  for (std::size_t i = 0; i < n; ++i) {
    const TfSample& e = tf.entries[i];
    const double x = window.lo + (window.hi - window.lo) * double(i) / double(n - 1);
    rgb << "    " << num(x) << ", " << num(e.color[0]) << ", " << num(e.color[1]) << ", " << num(e.color[2]) << ",\n";
    alpha << "    " << num(x) << ", " << num(e.alpha) << ", 0.5, 0.0,\n";
  }
  return "RGB_POINTS = [\n" + rgb.str() + "]\nOPACITY_POINTS = [\n" + alpha.str() + "]\n";
}

std::string settings_lines(const ParaViewExportInput& input, const SceneData& scene, const FrameSettings& settings,
                           const std::string& data_file, const std::string& array) {
  const ScalarField& field = *scene.volume;
  const CameraFrame frame = paraview_frame(field, settings);
  const ShadingSettings& b = settings.local_shading;
  std::ostringstream s;
  s << "DATA_FILE = " << quoted(data_file) << "\n"
    << "ARRAY = " << quoted(array) << "  # '' = the file's first point-data array\n"
    << "WINDOW = [" << num(input.window.lo) << ", " << num(input.window.hi) << "]  # s = 0 and s = 1 in data units\n"
    << "L0_MM = " << num(scene.tf_1d ? scene.tf_1d->l0 : field.min_spacing_mm())
    << "  # the TF's opacities are per this length: ScalarOpacityUnitDistance\n"
    << "SPACING = " << vec(field.spacing_mm) << "  # mm\n"
    << "SIZE = [" << settings.width << ", " << settings.height << "]\n"
    << "BACKGROUND = [" << num(input.background[0]) << ", " << num(input.background[1]) << ", "
    << num(input.background[2]) << "]\n"
    << "# The camera relative to the volume's centre (tfwb centres its box at the origin), in mm, in the\n"
    << "# volume's index frame (x mirrored in volume.vti and here when its axes are a mirror).\n"
    << "PROJECTION = " << quoted(frame.projection == Projection::Orthographic ? "orthographic" : "perspective") << "\n"
    << "POSITION = " << vec(frame.eye) << "\n"
    << "FOCAL_POINT = " << vec(frame.target) << "\n"
    << "VIEW_UP = " << vec(frame.up) << "\n"
    << "PARALLEL_SCALE = " << num(frame.half_height) << "  # half the image height in mm (orthographic)\n"
    << "VIEW_ANGLE = " << num(2.0 * std::atan(frame.half_height) * 180.0 / std::numbers::pi)
    << "  # the vertical full angle in degrees (perspective)\n"
    << "SHADE = " << (settings.shading ? "True" : "False") << "\n"
    << "AMBIENT, DIFFUSE, SPECULAR, SHININESS = " << num(b.ambient) << ", " << num(b.diffuse) << ", "
    << num(b.specular) << ", " << num(b.shininess) << "\n"
    << "LIGHT_TOWARD = " << vec(light_direction(frame, b)) << "  # unit, from the scene toward the light\n";
  return s.str();
}

}  // namespace

bool paraview_reads_as_is(const std::string& path) {
  const std::string name = lower(fs::path(path).filename().string());
  for (const char* suffix : {".vti", ".nrrd", ".nhdr", ".vtk", ".mhd", ".mha"}) {
    const std::string s = suffix;
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) return true;
  }
  return false;
}

ParaViewExportFiles paraview_export_files(const ParaViewExportInput& input, const SceneData& scene,
                                          const FrameSettings& settings) {
  ParaViewExportFiles files;
  const Volume& volume = *input.volume;
  // The original file when ParaView reads it with the same values and in the same index frame.
  files.writes_volume = input.volume_path.empty() || !paraview_reads_as_is(input.volume_path) ||
                        !axes_are_identity(volume) || volume.scale() != 1.0 || volume.offset() != 0.0;
  const std::string data_file = files.writes_volume ? "volume.vti" : fs::absolute(input.volume_path).string();
  const std::string array = files.writes_volume ? "" : input.array;

  std::string tf_lines;
  if (scene.tf_1d) {
    tf_lines = tf_1d_lines(*scene.tf_1d, input.window) + "BOXES_2D = []\n";
  } else {
    const ParaViewBoxes boxes = paraview_boxes(*scene.tf_2d, input.window, scene.gradient_max(1.0));
    tf_lines = tf_1d_lines(boxes.fallback_1d, input.window) + boxes.python;
    files.notes.insert(files.notes.end(), boxes.notes.begin(), boxes.notes.end());
  }
  if (settings.shading && settings.surface_scalar)
    files.notes.push_back("the surface-scalar blend (shading weighted by 1 - (1 - g)^2) is not in ParaView: it shades every sample fully");
  if (settings.global_light.enabled())
    files.notes.push_back(std::string("half-angle ") + lighting_model_name(settings.global_light.model) +
                          " lighting is not in ParaView's volume mapper: the script draws the scene without it");
  if (settings.shading && !settings.local_shading.extra_lights.empty())
    files.notes.push_back("the script lights the volume with the key light only: the " +
                          std::to_string(settings.local_shading.extra_lights.size()) + " extra light(s) are not exported");
  if (settings.shading && settings.local_shading.environment)
    files.notes.push_back("the reflection map is not in ParaView's volume mapper: the script shades without it");
  files.render_py = paraview_script_text(settings_lines(input, scene, settings, data_file, array) + tf_lines);
  files.readme = paraview_readme_text(files.writes_volume ? "volume.vti (written here: " +
                                                                 (input.volume_path.empty() ? volume.source() : input.volume_path) +
                                                                 " is not a file ParaView reads as tfwb does)"
                                                           : data_file,
                                      files.notes);
  return files;
}

ParaViewExportFiles write_paraview_export(const fs::path& dir, const ParaViewExportInput& input, const SceneData& scene,
                                          const FrameSettings& settings) {
  ParaViewExportFiles files = paraview_export_files(input, scene, settings);
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw Error(dir.string(), "", "exists and is not a folder; give -o a folder");
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir.string(), "", "could not create the folder: " + ec.message());
  if (files.writes_volume) {
    Volume copy = *input.volume;
    // ParaView draws the index frame, the camera carried into it (paraview_frame).
    copy.mutable_metadata().axes = VolumeMetadata{}.axes;
    if (glm::determinant(settings.camera.box_axes) < 0.0) mirror_x(copy);
    write_vti(copy, (dir / "volume.vti").string());
  }
  write_file_atomic(dir / "render.py", files.render_py);
  write_file_atomic(dir / "README.txt", files.readme);
  return files;
}

}  // namespace tfwb
