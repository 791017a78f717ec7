#include "app/gui/domain_canvas.h"

namespace tfwb::app::gui {

void draw_handle(ImDrawList* draw, ImVec2 at, bool selected) {
  const ImVec2 lo(at.x - kHandleHalfPx, at.y - kHandleHalfPx), hi(at.x + kHandleHalfPx, at.y + kHandleHalfPx);
  draw->AddRectFilled(lo, hi, selected ? IM_COL32(255, 170, 0, 255) : IM_COL32(255, 255, 255, 255));
  draw->AddRect(lo, hi, IM_COL32(0, 0, 0, 255));
}

void draw_domain_polyline(ImDrawList* draw, const DomainCanvas& canvas, const std::vector<Vec2>& points, ImU32 colour,
                          float thickness, bool closed) {
  std::vector<ImVec2> screen;
  screen.reserve(points.size());
  for (const Vec2& p : points) screen.push_back(canvas.to_screen(p));
  draw->AddPolyline(screen.data(), static_cast<int>(screen.size()), colour, closed ? ImDrawFlags_Closed : ImDrawFlags_None,
                    thickness);
}

std::vector<std::uint8_t> grey_to_rgba(const unsigned char* grey, int width, int height) {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
  for (std::size_t i = 0; i < static_cast<std::size_t>(width) * static_cast<std::size_t>(height); ++i) {
    rgba[4 * i + 0] = rgba[4 * i + 1] = rgba[4 * i + 2] = grey[i];
    rgba[4 * i + 3] = 255;
  }
  return rgba;
}

}  // namespace tfwb::app::gui
