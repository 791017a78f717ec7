#include "app/lighting_args.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <memory>
#include <sstream>
#include <vector>

#include "classify/error.h"
#include "classify/render_mode.h"
#include "render/environment_map.h"
#include "render/image/image_io.h"

namespace tfwb::app {
namespace {

// "a,b,c,..." into finite numbers, as many as one of `counts` says, or an error naming the option.
std::vector<double> parse_numbers(const std::string& text, const char* option, const char* what,
                                  std::initializer_list<std::size_t> counts) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  bool bad = false;
  while (std::getline(in, item, ',')) {
    std::stringstream one(item);
    double v = 0.0;
    if (!(one >> v) || !(one >> std::ws).eof() || !std::isfinite(v)) bad = true;
    values.push_back(v);
  }
  if (bad || std::find(counts.begin(), counts.end(), values.size()) == counts.end())
    throw Error("", option, std::string(option) + " expects " + what + ", got '" + text + "'");
  return values;
}

glm::dvec3 parse_triple(const std::string& text, const char* option, const char* what) {
  const std::vector<double> v = parse_numbers(text, option, what, {3});
  return {v[0], v[1], v[2]};
}

// A direction scaled by its largest component first, so that 1e308,1e308,0 is a direction, not
// an overflow; the zero vector is an error naming the option.
glm::dvec3 unit_direction(const glm::dvec3& d, const char* option) {
  const double largest = std::max({std::fabs(d.x), std::fabs(d.y), std::fabs(d.z)});
  if (!(largest > 0.0)) throw Error("", option, std::string(option) + " must not be the zero vector");
  return glm::normalize(d / largest);
}

// A light colour: each component in [0, 1000].
glm::dvec3 light_color(const glm::dvec3& c, const char* option, const std::string& text) {
  if (!(c.r >= 0.0 && c.g >= 0.0 && c.b >= 0.0) || std::max({c.r, c.g, c.b}) > 1000.0)
    throw Error("", option, std::string(option) + " expects r,g,b with each in [0, 1000], got '" + text + "'");
  return c;
}

// --extra-light "x,y,z" (a white light) or "x,y,z,r,g,b".
ShadingLight parse_extra_light(const std::string& text) {
  const char* option = "--extra-light";
  const std::vector<double> v = parse_numbers(text, option, "x,y,z or x,y,z,r,g,b", {3, 6});
  ShadingLight light;
  light.direction_in_view = unit_direction({v[0], v[1], v[2]}, option);
  if (v.size() == 6) light.color = light_color({v[3], v[4], v[5]}, option, text);
  return light;
}

// --extra-light, --environment and --reflectivity: local shading's more lights and reflection map.
void apply_shading_light_args(const LightingArgs& args, ShadingSettings& shading) {
  const auto given = [&](const char* option) { return args.given.count(option) > 0; };
  if (given("--extra-light")) {
    if (args.extra_lights.size() > kMaxExtraLights)
      throw Error("", "--extra-light", "--extra-light is given " + std::to_string(args.extra_lights.size()) +
                                           " times; local shading takes at most " + std::to_string(kMaxExtraLights) +
                                           " lights besides the key light (--light-dir)");
    shading.extra_lights.clear();
    for (const std::string& text : args.extra_lights) shading.extra_lights.push_back(parse_extra_light(text));
  }
  if (given("--reflectivity")) {
    if (!(args.reflectivity >= 0.0 && args.reflectivity <= 100.0))
      throw Error("", "--reflectivity", "--reflectivity must be in [0, 100]");
    if (!given("--environment")) throw Error("", "--reflectivity", "--reflectivity needs --environment FILE");
    shading.reflectivity = args.reflectivity;
  }
  if (given("--environment"))
    shading.environment = std::make_shared<const EnvironmentMap>(read_environment_map(args.environment));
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
  command.add_option("--extra-light", args.extra_lights,
                     "One more light for shading, x,y,z in eye space or x,y,z,r,g,b (repeat: up to 3 besides --light-dir; "
                     "unshadowed)")
      ->allow_extra_args(false);  // one light per --extra-light: a value after it is the next argument
  command.add_option("--environment", args.environment,
                     "Reflection map (PNG or PFM): a latitude-longitude image (2:1, +z up) or a cube map as a "
                     "horizontal cross (4:3)");
  command.add_option("--reflectivity", args.reflectivity, "Weight of the reflection map's light in shading, >= 0")
      ->capture_default_str();
}

void note_given_lighting_options(const CLI::App& command, LightingArgs& args) {
  for (const char* option : {"--lighting", "--light-dir", "--light-color", "--light-map", "--blur-angle", "--phase-g",
                             "--light-buffer-scale", "--light-distance", "--extra-light", "--environment", "--reflectivity"})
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
    settings.local_shading.light_in_view =
        unit_direction(parse_triple(args.light_dir, "--light-dir", "a direction x,y,z"), "--light-dir");
  }
  if (given("--light-color")) {
    light.color = light_color(parse_triple(args.light_color, "--light-color", "r,g,b with each >= 0"), "--light-color",
                              args.light_color);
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
  apply_shading_light_args(args, settings.local_shading);
  // Unshaded frames would draw the same image with them: say so rather than ignore them.
  for (const char* option : {"--extra-light", "--environment"})
    if (given(option) && !is_shaded(settings))
      throw Error("", option,
                  std::string(option) + " lights shaded frames only; add --shade (or a preset with shading on)");
}

}  // namespace tfwb::app
