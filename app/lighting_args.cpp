#include "app/lighting_args.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
#include <vector>

#include "classify/error.h"
#include "classify/render_mode.h"
#include "render/image/image_io.h"

namespace tfwb::app {
namespace {

// "a,b,c" into three finite numbers, or an error naming the option.
glm::dvec3 parse_triple(const std::string& text, const char* option, const char* what) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    std::stringstream one(item);
    double v = 0.0;
    if (!(one >> v) || !(one >> std::ws).eof() || !std::isfinite(v)) values.assign(4, 0.0);
    else values.push_back(v);
  }
  if (values.size() != 3)
    throw Error("", option, std::string(option) + " expects " + what + ", got '" + text + "'");
  return {values[0], values[1], values[2]};
}

}  // namespace

void add_lighting_options(CLI::App& command, LightingArgs& args) {
  command
      .add_option("--lighting", args.lighting,
                  "none | shadows | translucent (half-angle slicing; " + mode_names("and", lightable) + ")")
      ->capture_default_str();
  command.add_option("--light-dir", args.light_dir,
                     "Direction toward the light x,y,z in eye space (x right, y up, z toward the viewer)");
  command.add_option("--light-color", args.light_color, "Light colour r,g,b (linear, >= 0; default 1,1,1)");
  command.add_option("--light-map", args.light_map, "PNG of the light's intensity across its view (a spotlight mask)");
  command.add_option("--blur-angle", args.blur_angle_deg, "Translucent: apex angle of the indirect light's blur cone, degrees [0, 90]")
      ->capture_default_str();
  command.add_option("--phase-g", args.phase_g, "Translucent: Henyey-Greenstein asymmetry g in [-0.99, 0.99]")
      ->capture_default_str();
  command.add_option("--light-buffer-scale", args.light_buffer_scale,
                     "Light buffer side = s * the image's larger side, s in (0, 8]")
      ->capture_default_str();
  command.add_option("--light-distance", args.light_distance_mm,
                     "A point light this many mm from the volume's centre along --light-dir (0: directional)");
}

void note_given_lighting_options(const CLI::App& command, LightingArgs& args) {
  for (const char* option : {"--lighting", "--light-dir", "--light-color", "--light-map", "--blur-angle", "--phase-g",
                             "--light-buffer-scale", "--light-distance"})
    if (command.count(option) > 0) args.given.insert(option);
}

void apply_lighting_args(const LightingArgs& args, FrameSettings& settings) {
  const auto given = [&](const char* option) { return args.given.count(option) > 0; };
  GlobalLightSettings& light = settings.global_light;
  if (given("--lighting")) {
    const auto model = parse_lighting_model(args.lighting);
    if (!model) throw Error("", "--lighting", "--lighting expects none, shadows or translucent, got '" + args.lighting + "'");
    light.model = *model;
  }
  if (given("--light-dir")) {
    const glm::dvec3 d = parse_triple(args.light_dir, "--light-dir", "a direction x,y,z");
    // Scaled by its largest component first, so that 1e308,1e308,0 is a direction, not an overflow.
    const double largest = std::max({std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)});
    if (!(largest > 0.0)) throw Error("", "--light-dir", "--light-dir must not be the zero vector");
    settings.local_shading.light_in_view = glm::normalize(d / largest);
  }
  if (given("--light-color")) {
    const glm::dvec3 c = parse_triple(args.light_color, "--light-color", "r,g,b with each >= 0");
    if (!(c.r >= 0.0 && c.g >= 0.0 && c.b >= 0.0) || std::max({c.r, c.g, c.b}) > 1000.0)
      throw Error("", "--light-color", "--light-color expects r,g,b with each in [0, 1000], got '" + args.light_color + "'");
    light.color = c;
  }
  if (given("--blur-angle")) {
    if (!(args.blur_angle_deg >= 0.0 && args.blur_angle_deg <= 90.0))
      throw Error("", "--blur-angle", "--blur-angle must be in [0, 90] degrees");
    light.blur_angle_deg = args.blur_angle_deg;
  }
  if (given("--phase-g")) {
    if (!(args.phase_g >= -0.99 && args.phase_g <= 0.99)) throw Error("", "--phase-g", "--phase-g must be in [-0.99, 0.99]");
    light.phase_g = args.phase_g;
  }
  if (given("--light-buffer-scale")) {
    if (!(args.light_buffer_scale > 0.0 && args.light_buffer_scale <= 8.0))
      throw Error("", "--light-buffer-scale", "--light-buffer-scale must be in (0, 8]");
    light.light_buffer_scale = args.light_buffer_scale;
  }
  if (given("--light-distance")) {
    if (!(args.light_distance_mm >= 0.0) || !std::isfinite(args.light_distance_mm))
      throw Error("", "--light-distance", "--light-distance must be 0 (directional) or a distance in mm");
    light.point_distance_mm = args.light_distance_mm;
  }
  const bool needs_light = given("--light-map") || (given("--light-distance") && light.point_distance_mm > 0.0);
  if (needs_light && !light.enabled())
    throw Error("", given("--light-map") ? "--light-map" : "--light-distance",
                std::string(given("--light-map") ? "--light-map" : "--light-distance") +
                    " needs --lighting shadows or translucent");
  if (given("--light-map")) light.light_map = std::make_shared<const RgbaImage>(read_png(args.light_map));
}

}  // namespace tfwb::app
