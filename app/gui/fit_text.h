#pragma once
// Text and controls that fit the panel they are drawn in: text shortened with an ellipsis (the
// whole text in a tooltip), items that go on the next line when the line is full, widths taken
// from the space left, and the check that records what still does not fit (Workbench::clipped_items,
// which dump_state reports and the layout test expects empty at 1000x700 and up).
#include <imgui.h>

#include <span>
#include <string>
#include <vector>

#include "app/gui/workbench.h"

namespace tfwb::app::gui {

// `text` as it fits `max_width` pixels: whole, or cut with "..." at its end ("" when not even the
// ellipsis fits).
std::string ellipsized(const std::string& text, float max_width);

// An ImGui text item shortened to the space left on its line, the whole text in a tooltip when it
// was shortened. `colour` alpha 0: the style's text colour.
void text_fitted(const std::string& text, ImVec4 colour = ImVec4(0.f, 0.f, 0.f, 0.f));
// A selectable row showing `text` shortened to the row's width (the whole text in a tooltip when
// shortened); `id` tells rows of the same text in different lists apart. True when clicked.
bool selectable_fitted(const std::string& text, const char* id, bool selected);
// A checkbox whose label is shortened to the space left on its line (the whole label in a
// tooltip when shortened); `id` identifies it.
bool checkbox_fitted(const std::string& label, const char* id, bool* value);
// A combo's preview shortened to its frame (the next item's width less the arrow); a combo of
// `items` showing the chosen one so, whole in a tooltip when shortened. True when one was picked.
std::string combo_preview(const char* preview);
bool combo_fitted(const char* label, int* index, std::span<const char* const> items);
// Wrapped text in a colour (ImGui::TextWrapped has none).
void text_wrapped_coloured(ImVec4 colour, const std::string& text);
void text_wrapped_disabled(const std::string& text);

// Records `what` (a sentence naming the panel and the item) as not fitting, once a frame.
void record_clipped(Workbench& wb, const std::string& what);

// Draw-list text at `at`, shortened to end before `max_x`; the drawn rectangle is checked against
// `within` (the panel's part it belongs to) and recorded as `name` in clipped_items when it leaves
// it. Returns the text's rectangle.
PixelRect draw_text_fitted(Workbench& wb, ImDrawList* draw, ImVec2 at, ImU32 colour, const std::string& text, float max_x,
                           const PixelRect& within, const char* name);

// A line of fields (a status line) in at most `max_rows` rows of `width` pixels, the fields
// separated by two blanks and kept whole: all of them when they fit, else without the least
// important ones (the highest `drop_rank` first). The fields keep their order.
struct TextField {
  std::string text;
  int drop_rank = 0;  // 0: kept the longest
};
std::vector<std::string> fit_fields(const std::vector<TextField>& fields, float width, int max_rows);

// Widths of items on a line: a checkbox or radio button, a button (small or not: the same width),
// a slider's or combo's frame `frame_width` with its label on the right.
float check_width(const char* label);
float button_width(const char* label);
float labelled_width(float frame_width, const char* label);
// Before an item (or a group) `width` pixels wide that follows the last one: on the same line when
// it fits there (`spacing` pixels after the last, < 0: the style's), else on the next line.
void same_line_if_fits(float width, float spacing = -1.f);
// The width of a frame whose label goes on its right: what the line has left after the label,
// at most `max_width`, at least `min_width`.
float frame_width_for(const char* label, float max_width, float min_width = 48.f);

// Checks what the current window drew this frame (call before ImGui::End or EndPopup): anything
// that reached beyond its visible rectangle (to the right; below it too when the window does not
// scroll), and the window itself beyond the display, is recorded in clipped_items as `panel`.
void check_panel_fits(Workbench& wb, const char* panel);

}  // namespace tfwb::app::gui
