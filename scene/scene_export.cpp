#include "scene/scene_export.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <random>
#include <set>
#include <span>
#include <sstream>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/nrrd_writer.h"
#include "classify/render_mode.h"
#include "render/image/image_io.h"
#include "render/optics.h"

namespace tfwb {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

const char* const kFiles[] = {"field.nrrd", "tf.json", "camera.json", "reference.pfm", "reference_alpha.pfm"};

// FNV-1a over the bytes of everything the reference depends on: a mismatch between an export
// and the scene it is used for is caught, not measured.
class Fingerprint {
 public:
  void add(std::span<const std::byte> bytes) {
    for (const std::byte b : bytes) hash_ = (hash_ ^ static_cast<std::uint64_t>(b)) * 0x100000001b3ull;
  }
  template <class T>
  void add_value(const T& value) {
    add(std::as_bytes(std::span(&value, 1)));
  }
  std::string hex() const {
    std::ostringstream out;
    out << std::hex;
    out.width(16);
    out.fill('0');
    out << hash_;
    return out.str();
  }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ull;
};

CameraFrame frame_of(const SceneData& scene, const FrameSettings& settings) {
  return make_camera_frame(settings.camera, scene.volume->extent_mm(), scene.volume->spacing_mm, settings.width,
                           settings.height);
}

// Not the mode: post, preint and preclass share the reference (the post-classified integral).
std::string scene_fingerprint(const SceneData& scene, const FrameSettings& settings, double reference_step_voxels) {
  Fingerprint f;
  const ScalarField& field = *scene.volume;
  f.add_value(field.dims);
  f.add_value(field.spacing_mm);
  std::vector<float> storage;
  f.add(std::as_bytes(field.samples(storage)));
  for (const TfSample& e : scene.tf_1d->entries) {
    f.add_value(e.color);
    f.add_value(e.alpha);
    f.add_value(e.shading);
  }
  f.add_value(scene.tf_1d->l0);
  const CameraFrame frame = frame_of(scene, settings);
  for (const glm::dvec3& v : {frame.eye, frame.target, frame.forward, frame.up}) f.add_value(v);
  f.add_value(frame.projection);
  f.add_value(frame.half_width);
  f.add_value(frame.half_height);
  f.add_value(settings.width);
  f.add_value(settings.height);
  f.add_value(reference_step_voxels);
  f.add_value(frame_filter(settings));  // a cubic's reference is another image
  f.add_value(settings.shading);
  if (settings.shading) {
    const ShadingSettings& b = settings.local_shading;
    for (const double v : {b.ambient, b.diffuse, b.specular, b.shininess}) f.add_value(v);
    f.add_value(b.light_in_view);
    f.add_value(scene.gradient_max(0.0));
  }
  return f.hex();
}

Json vec3(const glm::dvec3& v) { return Json::array({v.x, v.y, v.z}); }

// One node per line: s, r, g, b, alpha, each the exact double of the table's float.
std::string tf_json(const TfTable1D& tf) {
  std::string text = "{\n  \"format\": \"tfwb-tf-1d\",\n  \"l0_mm\": " + Json(tf.l0).dump() +
                     ",\n  \"columns\": [\"s\", \"r\", \"g\", \"b\", \"alpha\"],\n  \"nodes\": [\n";
  const std::size_t n = tf.entries.size();
  for (std::size_t i = 0; i < n; ++i) {
    const TfSample& e = tf.entries[i];
    const double s = static_cast<double>(i) / static_cast<double>(n - 1);  // tf_table.h's nodes
    const Json node = Json::array({s, double(e.color[0]), double(e.color[1]), double(e.color[2]), double(e.alpha)});
    text += "    " + node.dump() + (i + 1 < n ? ",\n" : "\n");
  }
  return text + "  ]\n}\n";
}

std::string camera_json(const SceneData& scene, const FrameSettings& settings, double reference_step_voxels) {
  const ScalarField& field = *scene.volume;
  const CameraFrame frame = frame_of(scene, settings);
  const glm::dvec3 extent = field.extent_mm();
  Json j;
  j["format"] = "tfwb-scene-export";
  j["version"] = 1;
  j["projection"] = frame.projection == Projection::Orthographic ? "orthographic" : "perspective";
  j["position_mm"] = vec3(frame.eye);
  j["focal_point_mm"] = vec3(frame.target);
  j["view_up"] = vec3(frame.up);
  // VTK's conventions: half the image height in mm, or the vertical full angle.
  if (frame.projection == Projection::Orthographic)
    j["parallel_scale_mm"] = frame.half_height;
  else
    j["view_angle_deg"] = 2.0 * std::atan(frame.half_height) * 180.0 / std::numbers::pi;
  j["near_mm"] = frame.near_mm;
  j["far_mm"] = frame.far_mm;
  j["width"] = settings.width;
  j["height"] = settings.height;
  j["dims"] = Json::array({field.dims[0], field.dims[1], field.dims[2]});
  j["spacing_mm"] = vec3(field.spacing_mm);
  j["box_extent_mm"] = vec3(extent);
  j["box_origin_mm"] = vec3(-0.5 * extent);  // tfwb centres the box at the world origin
  j["first_voxel_centre_mm"] = vec3(-0.5 * extent + 0.5 * field.spacing_mm);
  j["mode"] = mode_name(settings.mode);
  const ShadingSettings& b = settings.local_shading;
  Json shading;
  shading["enabled"] = settings.shading;
  shading["ambient"] = b.ambient;
  shading["diffuse"] = b.diffuse;
  shading["specular"] = b.specular;
  shading["shininess"] = b.shininess;
  shading["light_direction_eye"] = vec3(glm::normalize(b.light_in_view));  // x right, y up, z toward the viewer
  shading["light_direction_world"] = vec3(light_direction(frame, b));      // toward the light
  shading["g_max"] = scene.gradient_max(0.0);
  j["shading"] = shading;
  j["reference_step_voxels"] = reference_step_voxels;
  j["fingerprint"] = scene_fingerprint(scene, settings, reference_step_voxels);
  return j.dump(2) + "\n";
}

// The field as a float32 volume whose origin is the first voxel centre in tfwb's world space.
Volume field_volume(const ScalarField& field) {
  const glm::dvec3 origin = -0.5 * field.extent_mm() + 0.5 * field.spacing_mm;
  Volume v(field.dims, ScalarType::F32, {field.spacing_mm.x, field.spacing_mm.y, field.spacing_mm.z},
           {origin.x, origin.y, origin.z}, "exported field");
  field.read(0, field.size(), v.mutable_voxels<float>().data());
  return v;
}

void write_files(const fs::path& dir, const SceneData& scene, const FrameSettings& settings, const RgbaImage& reference,
                 double reference_step_voxels) {
  write_nrrd(field_volume(*scene.volume), (dir / "field.nrrd").string());
  write_file_atomic(dir / "tf.json", tf_json(*scene.tf_1d));
  write_file_atomic(dir / "camera.json", camera_json(scene, settings, reference_step_voxels));
  write_pfm(dir / "reference.pfm", reference);
  write_pfm_alpha(dir / "reference_alpha.pfm", reference);
}

// An existing folder is replaced only when it holds nothing but an export's files.
void check_replaceable(const fs::path& dir) {
  if (!fs::exists(dir)) return;
  if (!fs::is_directory(dir)) throw Error(dir.string(), "", "exists and is not a folder; give --export-scene a folder");
  const std::set<std::string> ours(std::begin(kFiles), std::end(kFiles));
  for (const auto& entry : fs::directory_iterator(dir))
    if (!ours.count(entry.path().filename().string()))
      throw Error(dir.string(), "", "holds other files than a scene export (" + entry.path().filename().string() +
                                        "); give --export-scene a new folder");
}

fs::path sibling(const fs::path& dir, const std::string& tag) {
  std::random_device random;
  return dir.parent_path() / (dir.filename().string() + "." + tag + "-" + std::to_string(random()));
}

Json read_json(const fs::path& path) {
  const std::vector<std::byte> bytes = read_file_bytes(path);
  try {
    return Json::parse(reinterpret_cast<const char*>(bytes.data()), reinterpret_cast<const char*>(bytes.data()) + bytes.size());
  } catch (const Json::exception& e) {
    throw Error(path.string(), "", std::string("is not valid JSON (") + e.what() + "); export the scene again");
  }
}

}  // namespace

void check_exportable(const SceneData& scene, const FrameSettings& settings, const std::string& option) {
  if (!scene.tf_1d)
    throw Error("", option, option + " needs a 1D TF (the peers' ray casters take 1D TFs); this TF is 2D: use --tf ramp, "
                            "--tf ml-peaks or a preset without 2D widgets or paint");
  if (!classifies(settings.mode))
    throw Error("", option, option + " exports emission-absorption scenes (--mode " + mode_names("or", classifies) +
                                "), not " + mode_name(settings.mode));
  if (settings.global_light.enabled())
    throw Error("", option, option + " exports scenes without volumetric lighting; add --lighting none");
  if (settings.shading && (!settings.local_shading.extra_lights.empty() || settings.local_shading.environment))
    throw Error("", option, option + " exports scenes shaded by the key light alone (the peers' mappers take one light "
                                     "and no reflection map); leave out --extra-light and --environment");
  if (settings.clip.enabled())
    throw Error("", option, option + " exports the whole volume: leave out --crop and --clip-plane");
  if (glm::determinant(settings.camera.box_axes) < 0.0)
    throw Error("", option, option + " writes the field in its index frame, and this volume's axes are a mirror of its "
                                "space: a peer's camera (right = forward x up) would draw the mirror image");
}

void export_scene(const fs::path& dir_arg, const SceneData& scene, const FrameSettings& settings,
                  const RgbaImage& reference, double reference_step_voxels) {
  check_exportable(scene, settings, "--export-scene");
  const fs::path dir = fs::absolute(dir_arg).lexically_normal();
  const fs::path target = dir.has_filename() ? dir : dir.parent_path();
  if (!fs::is_directory(target.parent_path()))
    throw Error(target.string(), "", "its parent folder does not exist; create it first");
  check_replaceable(target);
  const fs::path temp = sibling(target, "tmp");
  try {
    fs::create_directory(temp);
    write_files(temp, scene, settings, reference, reference_step_voxels);
    if (fs::exists(target)) {
      const fs::path old = sibling(target, "old");
      fs::rename(target, old);
      fs::rename(temp, target);
      fs::remove_all(old);
    } else {
      fs::rename(temp, target);
    }
  } catch (const fs::filesystem_error& e) {
    std::error_code ignored;
    fs::remove_all(temp, ignored);
    throw Error(target.string(), "", std::string("could not write the scene export: ") + e.code().message());
  } catch (...) {
    std::error_code ignored;
    fs::remove_all(temp, ignored);
    throw;
  }
}

RgbaImage load_exported_reference(const fs::path& dir, const SceneData& scene, const FrameSettings& settings,
                                  double reference_step_voxels) {
  check_exportable(scene, settings, "--reference-from");
  const fs::path camera_path = dir / "camera.json";
  const Json camera = read_json(camera_path);
  const auto fingerprint = camera.find("fingerprint");
  if (fingerprint == camera.end() || !fingerprint->is_string())
    throw Error(camera_path.string(), "/fingerprint", "missing; this is not a tfwb scene export");
  if (fingerprint->get<std::string>() != scene_fingerprint(scene, settings, reference_step_voxels))
    throw Error(camera_path.string(), "/fingerprint",
                "the export was made for another scene (field, TF, camera, size, shading or reference step differ); "
                "export this scene with --export-scene first");
  RgbaImage image = read_pfm(dir / "reference.pfm");
  const RgbaImage alpha = read_pfm(dir / "reference_alpha.pfm");
  if (image.width != settings.width || image.height != settings.height || alpha.width != image.width ||
      alpha.height != image.height)
    throw Error((dir / "reference.pfm").string(), "", "its size is not the image size asked for; export the scene again");
  for (std::size_t i = 0; i < image.pixel_count(); ++i) image.pixels[4 * i + 3] = alpha.pixels[4 * i];
  return image;
}

}  // namespace tfwb
