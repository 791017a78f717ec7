// Colours for placed widgets: the first free Tableau 10 colour.
#include "widgets/placement_palette.h"

#include <algorithm>

namespace tfwb {

Rgb next_placement_color(const TfDocument& doc) {
  for (const Rgb& c : kTableau10)
    if (std::none_of(doc.widgets.begin(), doc.widgets.end(), [&](const Widget& w) { return w.style.color == c; })) return c;
  return kTableau10[doc.widgets.size() % kTableau10.size()];
}

}  // namespace tfwb
