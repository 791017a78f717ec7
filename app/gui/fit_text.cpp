// Text and controls that fit their panel (fit_text.h): ellipses with tooltips, line flow, widths
// from the space left, and the check of what a window drew against its visible rectangle.
#include "app/gui/fit_text.h"

#include <imgui_internal.h>

#include <algorithm>
#include <cstdio>

namespace tfwb::app::gui {
namespace {

constexpr const char* kEllipsis = "...";
constexpr float kSlackPx = 1.5f;  // a window's border may cover the last pixel of what fills it

float label_text_width(const char* label) { return ImGui::CalcTextSize(label, nullptr, /*hide_text_after_double_hash=*/true).x; }

}  // namespace

void record_clipped(Workbench& wb, const std::string& what) {
  if (std::find(wb.clipped_items.begin(), wb.clipped_items.end(), what) == wb.clipped_items.end())
    wb.clipped_items.push_back(what);
}

std::string ellipsized(const std::string& text, float max_width) {
  if (ImGui::CalcTextSize(text.c_str()).x <= max_width) return text;
  const float ellipsis = ImGui::CalcTextSize(kEllipsis).x;
  std::size_t n = text.size();
  while (n > 0) {
    --n;
    while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;  // not inside a UTF-8 sequence
    if (ImGui::CalcTextSize(text.data(), text.data() + n).x + ellipsis <= max_width) return text.substr(0, n) + kEllipsis;
  }
  return ellipsis <= max_width ? kEllipsis : "";
}

void text_fitted(const std::string& text, ImVec4 colour) {
  const std::string shown = ellipsized(text, ImGui::GetContentRegionAvail().x);
  if (colour.w > 0.f) ImGui::TextColored(colour, "%s", shown.c_str());
  else ImGui::TextUnformatted(shown.c_str());
  if (shown != text && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text.c_str());
}

bool selectable_fitted(const std::string& text, const char* id, bool selected) {
  const std::string shown = ellipsized(text, ImGui::GetContentRegionAvail().x);
  const bool clicked = ImGui::Selectable((shown + "##" + id + text).c_str(), selected);
  if (shown != text && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text.c_str());
  return clicked;
}

bool checkbox_fitted(const std::string& label, const char* id, bool* value) {
  const float box = ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x;
  const std::string shown = ellipsized(label, ImGui::GetContentRegionAvail().x - box);
  const bool changed = ImGui::Checkbox((shown + "##" + id).c_str(), value);
  if (shown != label && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", label.c_str());
  return changed;
}

std::string combo_preview(const char* preview) {
  const ImGuiStyle& style = ImGui::GetStyle();
  return ellipsized(preview, ImGui::CalcItemWidth() - ImGui::GetFrameHeight() - 2.f * style.FramePadding.x);
}

bool combo_fitted(const char* label, int* index, std::span<const char* const> items) {
  const char* current = *index >= 0 && static_cast<std::size_t>(*index) < items.size() ? items[static_cast<std::size_t>(*index)] : "";
  const std::string preview = combo_preview(current);
  bool picked = false;
  if (ImGui::BeginCombo(label, preview.c_str())) {
    for (std::size_t i = 0; i < items.size(); ++i)
      if (ImGui::Selectable(items[i], static_cast<int>(i) == *index) && static_cast<int>(i) != *index) {
        *index = static_cast<int>(i);
        picked = true;
      }
    ImGui::EndCombo();
  }
  if (preview != current && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", current);
  return picked;
}

void text_wrapped_coloured(ImVec4 colour, const std::string& text) {
  ImGui::PushStyleColor(ImGuiCol_Text, colour);
  ImGui::TextWrapped("%s", text.c_str());
  ImGui::PopStyleColor();
}

void text_wrapped_disabled(const std::string& text) { text_wrapped_coloured(ImGui::GetStyle().Colors[ImGuiCol_TextDisabled], text); }

PixelRect draw_text_fitted(Workbench& wb, ImDrawList* draw, ImVec2 at, ImU32 colour, const std::string& text, float max_x,
                           const PixelRect& within, const char* name) {
  const std::string shown = ellipsized(text, max_x - at.x);
  const ImVec2 size = ImGui::CalcTextSize(shown.c_str());
  const PixelRect r{at.x, at.y, at.x + size.x, at.y + size.y};
  if (!shown.empty()) draw->AddText(at, colour, shown.c_str());
  if (shown != text && r.contains(ImGui::GetIO().MousePos.x, ImGui::GetIO().MousePos.y)) ImGui::SetTooltip("%s", text.c_str());
  if (shown.empty() || r.x0 < within.x0 - kSlackPx || r.y0 < within.y0 - kSlackPx || r.x1 > within.x1 + kSlackPx ||
      r.y1 > within.y1 + kSlackPx)
    record_clipped(wb, std::string(name) + ": '" + text + "' does not fit");
  return r;
}

std::vector<std::string> fit_fields(const std::vector<TextField>& fields, float width, int max_rows) {
  int max_rank = 0;
  for (const TextField& f : fields) max_rank = std::max(max_rank, f.drop_rank);
  for (int kept_rank = max_rank;; --kept_rank) {
    std::vector<std::string> rows(1);
    for (const TextField& f : fields) {
      if (f.drop_rank > kept_rank || f.text.empty()) continue;
      const std::string joined = rows.back().empty() ? f.text : rows.back() + "  " + f.text;
      if (rows.back().empty() || ImGui::CalcTextSize(joined.c_str()).x <= width) rows.back() = joined;
      else rows.push_back(f.text);
    }
    if (static_cast<int>(rows.size()) <= max_rows || kept_rank <= 0) return rows;
  }
}

float check_width(const char* label) {
  return ImGui::GetFrameHeight() + ImGui::GetStyle().ItemInnerSpacing.x + label_text_width(label);
}

float button_width(const char* label) { return label_text_width(label) + 2.f * ImGui::GetStyle().FramePadding.x; }

float labelled_width(float frame_width, const char* label) {
  const float text = label_text_width(label);
  return frame_width + (text > 0.f ? ImGui::GetStyle().ItemInnerSpacing.x + text : 0.f);
}

void same_line_if_fits(float width, float spacing) {
  const float right = ImGui::GetWindowPos().x + ImGui::GetWindowContentRegionMax().x;
  const float gap = spacing >= 0.f ? spacing : ImGui::GetStyle().ItemSpacing.x;
  if (ImGui::GetItemRectMax().x + gap + width <= right) ImGui::SameLine(0.f, gap);
}

float frame_width_for(const char* label, float max_width, float min_width) {
  const float text = label_text_width(label);
  const float label_px = text > 0.f ? ImGui::GetStyle().ItemInnerSpacing.x + text : 0.f;
  return std::clamp(ImGui::GetContentRegionAvail().x - label_px, std::min(min_width, max_width), max_width);
}

void check_panel_fits(Workbench& wb, const char* panel) {
  const ImGuiWindow* w = ImGui::GetCurrentWindowRead();
  const ImRect& visible = w->InnerClipRect;
  char text[256];
  const float right = std::max(w->DC.CursorMaxPos.x, w->DC.IdealMaxPos.x);
  if (right > visible.Max.x + kSlackPx) {
    std::snprintf(text, sizeof text, "%s: drawn to x %.0f, visible to x %.0f", panel, right, visible.Max.x);
    record_clipped(wb, text);
  }
  // A window without a scroll bar shows only what lies above its bottom.
  if ((w->Flags & ImGuiWindowFlags_NoScrollbar) && w->DC.CursorMaxPos.y > visible.Max.y + kSlackPx) {
    std::snprintf(text, sizeof text, "%s: drawn to y %.0f, visible to y %.0f", panel, w->DC.CursorMaxPos.y, visible.Max.y);
    record_clipped(wb, text);
  }
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  if (w->Pos.x < -0.5f || w->Pos.y < -0.5f || w->Pos.x + w->Size.x > display.x + 0.5f || w->Pos.y + w->Size.y > display.y + 0.5f) {
    std::snprintf(text, sizeof text, "%s: the window (%.0f, %.0f) .. (%.0f, %.0f) leaves the display", panel, w->Pos.x, w->Pos.y,
                  w->Pos.x + w->Size.x, w->Pos.y + w->Size.y);
    record_clipped(wb, text);
  }
}

}  // namespace tfwb::app::gui
