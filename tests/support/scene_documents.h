#pragma once
// TF documents the document-scene tests share: a 1D ramp, a 2D triangle with quick tables, and
// an edit that moves the triangle (the document's revision changes, as the editor's edits do).
#include <variant>

#include "widgets/edit_action.h"
#include "widgets/tf_document.h"

namespace tfwb::test {

// A plain 1D opacity ramp from s = 0.2 to 0.9.
inline TfDocument ramp_document() {
  TfDocument doc;
  doc.channels.opacity = {{0.2, {0.0, 0.0, 0.0}}, {0.9, {0.7, 0.7, 0.7}}};
  return doc;
}

// The default document and a triangle at s = 0.75, with 64 x 16 tables (quick to build).
inline TfDocument triangle_document() {
  TfDocument doc = default_document();
  apply(doc, SetResolution{TableResolution{.entries_1d = 64, .value_bins = 64, .gradient_bins = 16}});
  apply(doc, AddWidget{Widget{.shape = Triangle2D{.apex_s = 0.75, .top_width = 0.3}, .style = {.opacity = 0.8}}});
  return doc;
}

inline void move_triangle(TfDocument& doc, double apex_s) {
  Widget w = doc.widgets.back();
  std::get<Triangle2D>(w.shape).apex_s = apex_s;
  apply(doc, SetWidget{w});
}

}  // namespace tfwb::test
