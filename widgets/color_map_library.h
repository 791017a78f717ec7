#pragma once
// The colour-map library: ParaView's common colour maps (presets/colormaps/paraview_common.json,
// exported from ParaView 5.11's built-in presets by scripts/export_paraview_colormaps.py and
// compiled into the library), listed by their ParaView names, each given as colour control
// points over s in [0, 1] (the document's value window). The points come from the ParaView
// preset import (paraview_preset.h) with the map's range stretched onto [0, 1]: maps defined in
// Lab, Diverging or HSV are sampled into RGB points within kPvColorTolerance of ParaView's
// interpolation, RGB maps keep their points.
#include <string>
#include <vector>

#include "widgets/control_points.h"

namespace tfwb {

// The names, in the library's order ("Cool to Warm", "Viridis (matplotlib)", ...).
const std::vector<std::string>& color_map_names();

// The map's colour channel points over s in [0, 1]. Throws Error("colour map library", "",
// ...) listing the names when there is no map called `name`.
const std::vector<ControlPoint>& color_map_points(const std::string& name);

// The map's colour at s in [0, 1] (clamped).
Rgb color_map_color(const std::string& name, double s);

// The shipped JSON text (one ParaView preset array).
const std::string& color_map_library_json();

}  // namespace tfwb
