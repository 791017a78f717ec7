// The render view: the last frame the view's frames drew to its end (app/gui/view_frames.cpp:
// reduced while a drag is in progress, slow frames in steps while the view shows the last one),
// camera interaction (orbit, zoom, pan, reset), probing, orientation labels and the status line
// (which frame is shown, what is being drawn, pre-integration in the background).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "app/gui/fit_text.h"
#include "app/gui/panels.h"
#include "app/gui/view_camera.h"
#include "app/gui/workbench_actions.h"
#include "classify/render_mode.h"
#include "render/gl/gl_context.h"
#include "render/gl/gl_error.h"
#include "render/gl/render_target.h"

namespace tfwb::app::gui {
namespace {

glm::dvec3 box_extent_mm(const Volume& v) {
  const auto& d = v.dims();
  const auto& s = v.spacing_mm();
  return {d[0] * s[0], d[1] * s[1], d[2] * s[2]};
}

void draw_premultiplied(const ImDrawList*, const ImDrawCmd* cmd) {
  blend_premultiplied(*static_cast<const GlContext*>(cmd->UserCallbackData));
}

// Where a point of the volume's physical frame appears in the view (pixels from its top left).
std::optional<ImVec2> project(const Workbench& wb, const Vec3d& p_mm, const PixelRect& rect) {
  const Volume& v = wb.analysis->volume();
  const glm::dvec3 extent = box_extent_mm(v);
  const int w = std::max(1, static_cast<int>(rect.width())), h = std::max(1, static_cast<int>(rect.height()));
  const CameraFrame f = make_camera_frame(oriented_camera(wb.view.camera, v.metadata()), extent,
                                          glm::dvec3(v.spacing_mm()[0], v.spacing_mm()[1], v.spacing_mm()[2]), w, h);
  glm::dvec3 world;
  for (int a = 0; a < 3; ++a) world[a] = p_mm[a] - v.origin_mm()[a] - 0.5 * extent[a] + 0.5 * v.spacing_mm()[a];
  const glm::dvec4 clip = f.projection_matrix() * f.view() * glm::dvec4(world, 1.0);
  if (!(clip.w > 0.0)) return std::nullopt;
  return ImVec2(static_cast<float>((clip.x / clip.w + 1.0) * 0.5 * w), static_cast<float>((1.0 - clip.y / clip.w) * 0.5 * h));
}

// The patient directions at the view's edges, and buttons for the six anatomical views in the
// top right corner (volumes in LPS or RAS space only); the bottom label above the status line
// (`status_h` high).
void draw_orientation(Workbench& wb, const PixelRect& r, ImDrawList* draw, float status_h) {
  const VolumeMetadata& m = wb.analysis->volume().metadata();
  const EdgeLabels labels = edge_labels(wb.view.camera, m.space);
  if (labels.left.empty()) return;
  const ImU32 colour = IM_COL32(255, 230, 120, 255);
  const float cx = 0.5f * (r.x0 + r.x1), cy = 0.5f * (r.y0 + r.y1);
  const auto text = [&](const std::string& t, float x, float y) {
    const ImVec2 size = ImGui::CalcTextSize(t.c_str());
    draw->AddText(ImVec2(x - 0.5f * size.x, y - 0.5f * size.y), colour, t.c_str());
  };
  text(labels.left, r.x0 + 12.f, cy);
  text(labels.right, r.x1 - 12.f, cy);
  text(labels.top, cx, r.y0 + 12.f);
  text(labels.bottom, cx, r.y1 - status_h - 12.f);
  static constexpr const char* kViews[] = {"anterior", "posterior", "left", "right", "superior", "inferior"};
  static constexpr const char* kLetters[] = {"A", "P", "L", "R", "S", "I"};
  const ImVec2 keep = ImGui::GetCursorScreenPos();
  for (int i = 0; i < 6; ++i) {
    ImGui::SetCursorScreenPos(ImVec2(r.x1 - 6.f - (6 - i) * 24.f, r.y0 + 28.f));
    ImGui::PushID(i);
    if (ImGui::SmallButton(kLetters[i])) set_anatomical_view(wb.view.camera, kViews[i], m);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s view", kViews[i]);
    ImGui::PopID();
  }
  ImGui::SetCursorScreenPos(keep);
}

// Frame time, slices and samples (rate and spacing) and quality along the view's bottom: one line,
// without its least telling fields where the view is narrow (the whole line in a tooltip then), two
// lines where even the mode, the frame time and the quality do not fit one. Returns the bar's height.
float draw_status_line(Workbench& wb, const PixelRect& r, ImDrawList* draw) {
  const RenderViewState& view = wb.view;
  const FrameSettings& s = view.last_settings;
  char frame[64], tables[64] = "", slices[64], rate[64], size[32];
  std::snprintf(frame, sizeof frame, "frame %.0f ms", view.frame_ms);
  if (view.prepare_ms >= 1.0 || view.upload_ms >= 1.0)
    std::snprintf(tables, sizeof tables, "(+ %.0f ms tables, %.0f ms upload)", view.prepare_ms, view.upload_ms);
  std::snprintf(slices, sizeof slices, "%d slices x %d samples", view.info.slice_count, view.info.samples_per_slab);
  std::snprintf(rate, sizeof rate, "(%.2f / voxel, %.3f mm)", s.slices_per_voxel,
                view.info.slice_spacing_mm / view.info.samples_per_slab);
  std::snprintf(size, sizeof size, "%dx%d", s.width, s.height);
  char drawing[64] = "";  // a frame drawn in steps (app/gui/view_frames.cpp) and how far it is
  if (view.in_steps && view.in_steps->uploading)
    std::snprintf(drawing, sizeof drawing, "sending the volume to OpenGL");
  else if (view.in_steps)
    std::snprintf(drawing, sizeof drawing, "drawing %s %.0f %%", view.in_steps->reduced ? "preview" : "full quality",
                  100.0 * view.renderer->frame_progress());
  const std::string mode = std::string(mode_name(view.drawn_mode)) +
                           (!s.shading ? "" : s.surface_scalar ? " shaded" : " shaded (no surface scalar)");
  const std::vector<TextField> fields = {{mode, 0},
                                         {view.table_pending ? "pre-integrating..." : "", 1},
                                         {frame, 2},
                                         {tables, 7},
                                         {slices, 4},
                                         {rate, 6},
                                         {size, 5},
                                         {view.full_quality ? "" : "(interactive)", 3},
                                         {drawing, 1}};
  constexpr int kEssentialRank = 3;
  std::string all, essential;
  for (const TextField& f : fields) {
    if (f.text.empty()) continue;
    all += (all.empty() ? "" : "  ") + f.text;
    if (f.drop_rank <= kEssentialRank) essential += (essential.empty() ? "" : "  ") + f.text;
  }
  const float line_h = ImGui::GetTextLineHeight(), width = r.width() - 12.f;
  const std::vector<std::string> rows = fit_fields(fields, width, ImGui::CalcTextSize(essential.c_str()).x <= width ? 1 : 2);
  const float bar_h = static_cast<float>(rows.size()) * line_h + 6.f;
  draw->AddRectFilled(ImVec2(r.x0, r.y1 - bar_h), ImVec2(r.x1, r.y1), IM_COL32(0, 0, 0, 150));
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  if (rows.size() == 1 && rows.front() != all && PixelRect{r.x0, r.y1 - bar_h, r.x1, r.y1}.contains(mouse.x, mouse.y))
    ImGui::SetTooltip("%s", all.c_str());
  for (std::size_t i = 0; i < rows.size(); ++i)
    draw_text_fitted(wb, draw, ImVec2(r.x0 + 6.f, r.y1 - bar_h + 3.f + static_cast<float>(i) * line_h), IM_COL32(230, 230, 230, 255),
                     rows[i], r.x1 - 6.f, r, "render view status line");
  return bar_h;
}

// Notes at the top of the view (lighting in an unlit mode, why a frame failed), wrapped to its width.
void draw_notes(const Workbench& wb, const PixelRect& r, ImDrawList* draw) {
  const RenderViewState& view = wb.view;
  float note_y = r.y0 + 4.f;
  const auto note = [&](const std::string& text, ImU32 colour) {
    const float wrap = std::max(r.width() - 12.f, 1.f);
    draw->AddText(nullptr, 0.f, ImVec2(r.x0 + 6.f, note_y), colour, text.c_str(), nullptr, wrap);
    note_y += ImGui::CalcTextSize(text.c_str(), nullptr, false, wrap).y + 2.f;
  };
  if (wb.doc().render.lighting != Lighting::None && !lightable(view.drawn_mode)) {
    static const std::string unlit =
        "lighting: shadows and translucency are drawn in " + mode_names("and", lightable) + "; this mode is unlit";
    note(unlit, IM_COL32(255, 200, 120, 255));
  }
  if (!view.error.empty()) note(view.error, IM_COL32(255, 90, 90, 255));
}

}  // namespace

void draw_render_view(Workbench& wb, const PixelRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.x0, rect.y0));
  ImGui::SetNextWindowSize(ImVec2(rect.width(), rect.height()));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0.f, 0.f));
  ImGui::Begin("Render view", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse | ImGuiWindowFlags_NoBringToFrontOnFocus);
  ImGui::PopStyleVar();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 size = ImGui::GetContentRegionAvail();
  wb.render_view_rect = {origin.x, origin.y, origin.x + std::max(size.x, 1.f), origin.y + std::max(size.y, 1.f)};
  const PixelRect& r = wb.render_view_rect;
  ImDrawList* draw = ImGui::GetWindowDrawList();

  // Background, then the premultiplied image over it.
  const auto& bg = wb.doc().render.background;
  draw->AddRectFilled(ImVec2(r.x0, r.y0), ImVec2(r.x1, r.y1),
                      ImGui::GetColorU32(ImVec4(float(bg[0]), float(bg[1]), float(bg[2]), 1.f)));
  RenderViewState& view = wb.view;
  if (view.has_image && view.shown) {
    const RenderTarget& target = *view.shown;
    const GlContext* context = wb.window;
    draw->AddCallback(draw_premultiplied, const_cast<GlContext*>(context));
    // GL's row 0 is the bottom one: flip the texture vertically.
    draw->AddImage(reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(target.texture_name())), ImVec2(r.x0, r.y0),
                   ImVec2(r.x1, r.y1), ImVec2(0.f, 1.f), ImVec2(1.f, 0.f));
    draw->AddCallback(ImDrawCallback_ResetRenderState, nullptr);
  }

  // Input: left drag orbits (shift: pans), middle drag pans, the wheel zooms, a click probes,
  // and P held probes under the pointer.
  ImGui::InvisibleButton("##view", ImVec2(r.width(), r.height()),
                         ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonMiddle);
  const ImGuiIO& io = ImGui::GetIO();
  const bool hovered = ImGui::IsItemHovered();
  const bool active = ImGui::IsItemActive();
  const glm::dvec3 extent = box_extent_mm(wb.analysis->volume());
  const int w = static_cast<int>(r.width()), h = static_cast<int>(r.height());
  bool dragging = false;
  if (active && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    dragging = true;
    if (io.KeyShift) pan(view.camera, io.MouseDelta.x, io.MouseDelta.y, extent, w, h);
    else orbit(view.camera, io.MouseDelta.x, io.MouseDelta.y);
  }
  if (active && ImGui::IsMouseDragging(ImGuiMouseButton_Middle)) {
    dragging = true;
    pan(view.camera, io.MouseDelta.x, io.MouseDelta.y, extent, w, h);
  }
  if (hovered && io.MouseWheel != 0.f) zoom(view.camera, io.MouseWheel);
  const double mx = io.MousePos.x - r.x0, my = io.MousePos.y - r.y0;
  const float threshold = io.MouseDragThreshold;
  if (ImGui::IsItemDeactivated() && ImGui::IsMouseReleased(ImGuiMouseButton_Left) &&
      io.MouseDragMaxDistanceSqr[ImGuiMouseButton_Left] < threshold * threshold)
    probe_view_pixel(wb, mx, my);  // a click, not a drag
  const int probe_key = 'P';
  if (hovered && !io.WantTextInput && ImGui::IsKeyDown(probe_key) &&
      (io.MouseDelta.x != 0.f || io.MouseDelta.y != 0.f || ImGui::IsKeyPressed(probe_key, false)))
    probe_view_pixel(wb, mx, my);
  if (dragging) view.interacting = true;

  // The probed feature, where it is in the current view.
  if (wb.probe && wb.probe->result.first_feature) {
    const auto& sample = wb.probe->result.samples[*wb.probe->result.first_feature];
    if (const auto p = project(wb, sample.position_mm, r)) {
      const ImVec2 c(r.x0 + p->x, r.y0 + p->y);
      draw->AddCircle(c, 7.f, IM_COL32(255, 210, 0, 255), 20, 2.f);
      draw->AddLine(ImVec2(c.x - 12.f, c.y), ImVec2(c.x - 4.f, c.y), IM_COL32(255, 210, 0, 255), 2.f);
      draw->AddLine(ImVec2(c.x + 4.f, c.y), ImVec2(c.x + 12.f, c.y), IM_COL32(255, 210, 0, 255), 2.f);
    }
  }

  const float bar_h = draw_status_line(wb, r, draw);
  draw_notes(wb, r, draw);
  draw_orientation(wb, r, draw, bar_h);
  check_panel_fits(wb, "render view");
  ImGui::End();
}

}  // namespace tfwb::app::gui
