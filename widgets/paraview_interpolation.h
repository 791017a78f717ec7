#pragma once
// How ParaView (VTK's vtkColorTransferFunction and vtkPiecewiseFunction) evaluates a colour map
// and an opacity function between their nodes, re-derived from VTK's documentation, so that
// importing a ParaView preset can sample it into tfwb's piecewise-linear RGB control points.
//
// Colour spaces (ParaView's "ColorSpace"): between two nodes at normalized position t in [0, 1]
//   RGB        (1 - t) c1 + t c2
//   HSV        linear in (h, s, v); with HSVWrap the hue takes the short way round the circle
//   Lab        linear in CIELAB (sRGB companding, D65 white 0.9505, 1.0, 1.089, as vtkMath)
//   Diverging  Moreland's diverging map: linear in Msh (polar Lab); two saturated colours more
//              than 0.33 pi apart in hue get an unsaturated midpoint of M = max(M1, M2, 88), and
//              the hue of an unsaturated end is spun from the saturated one (Moreland 2009)
//   Step       the colour of the node on the right, c2, for all t > 0
// Beyond the first / last node the function is constant (VTK's clamping).
// Opacity nodes carry (x, alpha, midpoint, sharpness): t is first remapped so that t = midpoint
// gives the average of the two values, then sharpness 0 is linear, sharpness 1 a step at the
// midpoint, and between them a Hermite curve with tangents (1 - sharpness) (y2 - y1) on a t
// squeezed by the exponent 1 + 10 sharpness (vtkPiecewiseFunction's documented shape).
#include <vector>

#include "widgets/widget.h"

namespace tfwb {

enum class PvColorSpace { Rgb, Hsv, Lab, Diverging, Step };

struct PvColorNode {
  double x = 0.0;
  Rgb rgb{0.0, 0.0, 0.0};
};
struct PvOpacityNode {
  double x = 0.0;
  double alpha = 0.0;
  double midpoint = 0.5;
  double sharpness = 0.0;
};

// Colour between nodes a and b at t in [0, 1] (t = 0: a, t = 1: b).
Rgb pv_color_between(const Rgb& a, const Rgb& b, double t, PvColorSpace space, bool hsv_wrap);
// Opacity between nodes a and b at t in [0, 1]; a's midpoint and sharpness shape the segment.
double pv_opacity_between(const PvOpacityNode& a, const PvOpacityNode& b, double t);

// Where x lies in [x1, x2] as t in [0, 1], linearly or in log10(x); 1 when x2 <= x1.
double pv_segment_position(double x, double x1, double x2, bool log_scale);

// The whole functions at x (nodes sorted by x). With log_scale the position inside a segment is
// measured in log10(x) (ParaView's UseLogScale; all x must then be positive).
Rgb pv_color_at(const std::vector<PvColorNode>& nodes, double x, PvColorSpace space, bool hsv_wrap, bool log_scale);
double pv_opacity_at(const std::vector<PvOpacityNode>& nodes, double x, bool log_scale);

// Colour conversions as vtkMath: sRGB in [0, 1] <-> CIELAB, RGB <-> HSV (all in [0, 1]).
// lab_to_srgb scales an out-of-gamut result down by its largest channel and clamps below 0.
Rgb srgb_to_lab(const Rgb& rgb);
Rgb lab_to_srgb(const Rgb& lab);
Rgb rgb_to_hsv(const Rgb& rgb);
Rgb hsv_to_rgb(const Rgb& hsv);

}  // namespace tfwb
