#pragma once
// The fixed parts of `tfwb export paraview`'s files: the body of render.py (which reads the
// settings written above it), README.txt, and a 2D TF as ParaView 5.11 TransferFunction2D boxes.
#include <string>
#include <vector>

#include "classify/tf/tf_table.h"
#include "classify/volume.h"

namespace tfwb {

// A double in 17 significant digits: Python and ParaView's state reader read it back exactly.
std::string round_trip_number(double v);

// render.py: a header, `settings` (Python assignments), then the code that draws them.
std::string paraview_script_text(const std::string& settings);

// README.txt: how to run render.py, which volume it reads, and what did not carry over.
std::string paraview_readme_text(const std::string& volume_line, const std::vector<std::string>& notes);

struct ParaViewBoxes {
  std::vector<double> values;  // x, y, w, h, r, g, b, a per box
  std::string python;          // BOXES_2D = [the values, a box per line]
  TfTable1D fallback_1d;   // per value, the most opaque entry over the gradient (ParaView's 1D functions)
  std::vector<std::string> notes;
};

// The 2D table covered by boxes on a coarse grid of (value, gradient magnitude) cells, each the
// cell's mean colour and opacity; cells with no opacity get no box. x in data units over
// `window`, y in data units per mm (g = 1 at g_max).
ParaViewBoxes paraview_boxes(const TfTable2D& tf, const ValueWindow& window, double g_max);

}  // namespace tfwb
