#pragma once
// Colours for widgets that classify here places, so that successive ones can be told apart: the
// qualitative "Tableau 10" palette (Tableau Software's default categorical colours, as
// matplotlib ships them: matplotlib/_color_data.py TABLEAU_COLORS, tab:blue ... tab:cyan).
#include <array>
#include <cstddef>

#include "widgets/tf_document.h"

namespace tfwb {

inline constexpr std::array<Rgb, 10> kTableau10{{
    {31 / 255.0, 119 / 255.0, 180 / 255.0},   // #1f77b4 blue
    {255 / 255.0, 127 / 255.0, 14 / 255.0},   // #ff7f0e orange
    {44 / 255.0, 160 / 255.0, 44 / 255.0},    // #2ca02c green
    {214 / 255.0, 39 / 255.0, 40 / 255.0},    // #d62728 red
    {148 / 255.0, 103 / 255.0, 189 / 255.0},  // #9467bd purple
    {140 / 255.0, 86 / 255.0, 75 / 255.0},    // #8c564b brown
    {227 / 255.0, 119 / 255.0, 194 / 255.0},  // #e377c2 pink
    {127 / 255.0, 127 / 255.0, 127 / 255.0},  // #7f7f7f grey
    {188 / 255.0, 189 / 255.0, 34 / 255.0},   // #bcbd22 olive
    {23 / 255.0, 190 / 255.0, 207 / 255.0},   // #17becf cyan
}};

// The colour for a new widget in `doc`: the first palette colour no widget of the document has,
// or, once all ten are taken, the palette's entry for the number of widgets (cycling).
Rgb next_placement_color(const TfDocument& doc);

}  // namespace tfwb
