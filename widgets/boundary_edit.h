#pragma once
// Boundary opacity (classify/analysis/boundary_tf.h) as an ordinary edit of a TF document, so
// that a person edits it like anything else, undoes it in one step and saves it in presets:
//   2D: a SetPaintLayer with the paint layer at the document's 2D resolution, alpha(v, g) in
//       each cell, its colour the document's colour channel at s, indirect attenuation half the
//       opacity (grey, as the default TF), shading 1;
//   1D: a SetChannel of the opacity channel, alpha(v) at the 1D table's nodes (runs of equal
//       values shortened to their ends: the same piecewise-linear function).
// The histogram volume is taken over the document's value window (or the volume's min..max)
// with g_max of the analysis, the numbers the renderer normalizes with, so that s and g of the
// TF mean what they meant for the histogram.
#include <vector>

#include "classify/analysis/boundary_tf.h"
#include "classify/analysis/derivative_analysis.h"
#include "widgets/edit_action.h"
#include "widgets/tf_document.h"

namespace tfwb {

enum class BoundaryForm { OneD, TwoD };

struct BoundaryEdit {
  EditAction edit;          // SetPaintLayer (2D) or SetChannel (1D)
  BoundaryProfile profile;  // sigma, the boundary values, g(v), h(v), p(v)
  std::vector<BoundaryCrossing> crossings_2d;  // where p(v, g) crosses 0, with their voxels
};

// The profile make_boundary_edit() uses, from the same cached histogram volume: sigma and the
// boundary values before an emphasis is chosen (its width defaults to a multiple of sigma).
// Throws Error naming the volume's source when it has no boundaries.
BoundaryProfile boundary_profile_for(const TfDocument& doc, DerivativeAnalysis& analysis);

// The default emphasis width: kDefaultWidthSigmas sigma, the tent then covering |p| < sigma.
inline constexpr double kDefaultWidthSigmas = 2.0;

// Throws Error (a volume without boundaries, naming its source) or std::invalid_argument (an
// emphasis with a problem: emphasis_problem()).
BoundaryEdit make_boundary_edit(const TfDocument& doc, DerivativeAnalysis& analysis, const BoundaryEmphasis& emphasis,
                                BoundaryForm form);

// The pieces, for tests: opacity at nodes into a paint layer or opacity control points.
PaintLayer boundary_paint_layer(const std::vector<float>& alpha, std::size_t width, std::size_t height,
                                const TfChannels1D& channels);
std::vector<ControlPoint> boundary_opacity_points(const std::vector<float>& alpha);

// The document a boundary TF starts from: the default document's colour channel, nothing else.
TfDocument boundary_base_document();
// boundary_base_document() with the window the histogram spanned and the edit applied (an edit
// made from boundary_base_document(), whose colours the paint layer took).
TfDocument boundary_document(const BoundaryEdit& edit);

}  // namespace tfwb
