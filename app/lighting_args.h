#pragma once
// The lighting options of `tfwb render` (half-angle shadows and translucency, docs/rendering.md
// "Lighting") and the translation of a TF document's lighting settings into a frame's, which
// the command line and the workbench share.
#include <CLI/CLI.hpp>

#include <set>
#include <string>
#include <vector>

#include "render/frame_settings.h"
#include "scene/render_lighting.h"
#include "widgets/render_settings.h"

namespace tfwb::app {

struct LightingArgs {
  std::string lighting = "none";  // none | shadows | translucent
  std::string light_dir;          // "x,y,z" in eye space, toward the light
  std::string light_color;        // "r,g,b"
  std::string light_map;          // PNG
  double blur_angle_deg = 30.0;
  double phase_g = 0.0;
  double light_buffer_scale = 1.0;
  double light_distance_mm = 0.0;  // > 0: a point light
  std::vector<std::string> extra_lights;  // each "x,y,z" or "x,y,z,r,g,b": more lights for local shading
  std::string environment;                // PNG or PFM: the reflection map
  double reflectivity = 0.4;              // the reflection map's weight
  std::set<std::string> given;     // the options set on the command line
};

// Adds --lighting, --light-dir, --light-color, --light-map, --blur-angle, --phase-g,
// --light-buffer-scale, --light-distance, --extra-light, --environment and --reflectivity to
// `command`.
void add_lighting_options(CLI::App& command, LightingArgs& args);
// Records which of them the command line set (call from the command's callback).
void note_given_lighting_options(const CLI::App& command, LightingArgs& args);

// The options given on the command line, over what `settings` holds. Reads the light map and
// the environment map.
// Throws tfwb::Error naming the option (or the light map's file) and what is wrong.
void apply_lighting_args(const LightingArgs& args, FrameSettings& settings);

}  // namespace tfwb::app
