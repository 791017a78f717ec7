#pragma once
// A ParaView 5.11 state file (.pvsm) that holds only the transfer functions of one point-data
// array: the colour map (vtkPVLookupTable), its opacity function and its 2D transfer function
// (TransferFunction2D boxes), registered under the names ParaView gives them ("<array>.PVLookupTable",
// "<array>.PiecewiseFunction", "<array>.TransferFunction2D"). File > Load State (or LoadState() in
// pvpython) registers them; a volume coloured by that array then uses them. ParaView 5.11 has no
// preset format for 2D transfer functions: its state is where it keeps and loads them.
#include <array>
#include <string>
#include <vector>

namespace tfwb {

struct ParaViewTfState {
  std::string array;                       // the point-data array they are registered for
  std::vector<double> rgb_points;          // x, r, g, b per point (data units)
  std::vector<double> opacity_points;      // x, alpha, midpoint, sharpness per point
  std::vector<double> boxes;               // x, y, width, height, r, g, b, alpha per box
  std::array<double, 4> range{};           // the 2D function's value lo, hi, gradient lo, hi
  std::array<int, 2> table_size{256, 128}; // the 2D table ParaView builds from the boxes
};

// The state's XML text. Throws std::invalid_argument when a list's length is not a multiple of
// its tuple size or the array name is empty (the caller's bug, not the user's input).
std::string paraview_tf_state_text(const ParaViewTfState& state);

}  // namespace tfwb
