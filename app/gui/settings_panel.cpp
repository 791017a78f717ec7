// Render settings, bound to the document's RenderSettings (saved with presets): mode, shading
// (Blinn-Phong weighted by the surface scalar, which can be switched off), lighting with its
// light direction arcball, blur angle and phase g, up to three more lights for shading, slice
// rate, background, iso value; and the value window and the camera.
#include <imgui.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>
#include <string>
#include <vector>

#include "app/gui/arcball.h"
#include "app/gui/fit_text.h"
#include "app/gui/panels.h"
#include "app/gui/workbench_actions.h"
#include "classify/reconstruction_filter.h"
#include "classify/render_mode.h"

namespace tfwb::app::gui {
namespace {

// The gesture opens before the edit: a slider's click already sets a value, one undo step with
// the drag that follows.
void settings_item(Workbench& wb, bool changed, const RenderSettings& r) {
  if (ImGui::IsItemActivated()) wb.editor.begin_gesture();
  if (changed) apply_edit(wb, SetRenderSettings{r});
  if (ImGui::IsItemDeactivated()) wb.editor.end_gesture();
}

// The combo's items: the modes' labels in the table's order.
const std::vector<const char*>& mode_labels() {
  static const std::vector<const char*> labels = [] {
    std::vector<const char*> list;
    for (const RenderModeInfo& info : kRenderModes) list.push_back(info.label);
    return list;
  }();
  return labels;
}

// The filter combo's items: the filters' labels in the table's order.
constexpr std::array<const char*, kReconstructionFilters.size()> kFilterLabels = [] {
  std::array<const char*, kReconstructionFilters.size()> labels{};
  for (std::size_t i = 0; i < kReconstructionFilters.size(); ++i) labels[i] = kReconstructionFilters[i].label;
  return labels;
}();

constexpr const char* kLightingLabels[] = {"none (local shading)", "shadows", "translucent"};

int mode_index(RenderMode mode) { return static_cast<int>(&mode_info(mode) - kRenderModes.data()); }

const std::string& lighting_note() {
  static const std::string note = "half-angle slicing, in the " + mode_names("and", lightable) + " modes";
  return note;
}

// The value window (data units) the TF's s axis spans, with the volume's range and the file's own.
void draw_value_window(Workbench& wb) {
  const ValueWindow full = wb.analysis->default_window();
  const ValueWindow window = wb.value_window();
  float lo_hi[2] = {static_cast<float>(window.lo), static_cast<float>(window.hi)};
  const float speed = static_cast<float>((full.hi - full.lo) / 500.0);
  if (ImGui::DragFloat2("value window", lo_hi, speed > 0.f ? speed : 0.01f, 0.f, 0.f, "%.4g")) {
    if (lo_hi[1] > lo_hi[0]) apply_edit(wb, SetWindow{ValueWindow{lo_hi[0], lo_hi[1]}});
  }
  track_item_gesture(wb);
  same_line_if_fits(button_width("volume range"));
  if (ImGui::SmallButton("volume range")) apply_edit(wb, SetWindow{std::nullopt});
  // The display window the file itself suggests (DICOM window centre / width), when it has one.
  if (const auto& suggested = wb.analysis->volume().metadata().suggested_window) {
    if (ImGui::SmallButton("file's window")) apply_edit(wb, SetWindow{*suggested});
    record_item(wb, "file_window");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%.6g .. %.6g, the window the file suggests", suggested->lo, suggested->hi);
  }
}

// The reconstruction filter (classify/reconstruction_filter.h).
void draw_filter(Workbench& wb, RenderSettings r) {
  int filter = static_cast<int>(r.filter);
  if (combo_fitted("filter", &filter, kFilterLabels)) {
    r.filter = kReconstructionFilters[static_cast<std::size_t>(filter)].filter;
    apply_edit(wb, SetRenderSettings{r});
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("How s is reconstructed between the voxels: trilinear (fastest), a cubic B-spline through the\n"
                      "voxels (smooth values and normals, 8 to 32 texture reads) or Catmull-Rom (64 reads); dragging\n"
                      "draws trilinear, the still frame the filter; preclass interpolates its classified voxels");
}

// Local shading's lights besides the key light (unshadowed), each with its arcball, colour and a
// button that removes it.
void draw_extra_lights(Workbench& wb, RenderSettings r) {
  for (std::size_t i = 0; i < r.extra_lights.size(); ++i) {
    ImGui::PushID(static_cast<int>(i));
    RenderLight& light = r.extra_lights[i];
    {
      const bool changed = light_arcball("##extra_light", light.direction, 24.f);
      record_item(wb, ("extra_light_" + std::to_string(i)).c_str());
      settings_item(wb, changed, r);
    }
    ImGui::SameLine();
    ImGui::BeginGroup();
    ImGui::Text("light %zu toward (%.2f, %.2f, %.2f)", i + 2, light.direction[0], light.direction[1], light.direction[2]);
    float color[3] = {float(light.color[0]), float(light.color[1]), float(light.color[2])};
    {
      const bool changed = ImGui::ColorEdit3("colour", color, ImGuiColorEditFlags_NoInputs);
      light.color = {color[0], color[1], color[2]};
      settings_item(wb, changed, r);
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("remove")) {
      RenderSettings fewer = wb.doc().render;
      fewer.extra_lights.erase(fewer.extra_lights.begin() + static_cast<std::ptrdiff_t>(i));
      apply_edit(wb, SetRenderSettings{fewer});
    }
    ImGui::EndGroup();
    ImGui::PopID();
  }
}

// Beside the key light's colour: a button that adds a light while there are fewer than
// kMaxRenderExtraLights.
void draw_add_light(Workbench& wb) {
  if (wb.doc().render.extra_lights.size() >= kMaxRenderExtraLights) return;
  same_line_if_fits(button_width("add light"));
  if (ImGui::SmallButton("add light")) {
    RenderSettings more = wb.doc().render;
    more.extra_lights.push_back({{0.7, 0.0, 0.7}, {1.0, 1.0, 1.0}});  // from the right, a fill light
    apply_edit(wb, SetRenderSettings{more});
  }
  record_item(wb, "add_light");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Up to %zu more lights for shading, unshadowed (the key light casts the shadows)",
                      kMaxRenderExtraLights);
}

}  // namespace

void draw_render_settings(Workbench& wb) {
  RenderSettings r = wb.doc().render;
  // The frames take what the panel leaves beside the longest label, 170 pixels at most.
  ImGui::PushItemWidth(frame_width_for("samples per voxel", 170.f, 60.f));
  int mode = mode_index(r.mode);
  if (combo_fitted("mode", &mode, mode_labels())) {
    r.mode = kRenderModes[static_cast<std::size_t>(mode)].mode;
    apply_edit(wb, SetRenderSettings{r});
  }
  same_line_if_fits(check_width("shading"));
  bool shading = r.shading;
  if (ImGui::Checkbox("shading", &shading)) {
    r.shading = shading;
    apply_edit(wb, SetRenderSettings{r});
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Blinn-Phong, weighted by the surface scalar S = 1 - (1 - g)^2 and each widget's shading weight");
  same_line_if_fits(check_width("faux shading"));
  bool faux = wb.doc().faux_shading;
  if (ImGui::Checkbox("faux shading", &faux)) apply_edit(wb, SetFauxShading{faux});
  // Under "shading", greyed while shading is off (it changes nothing then).
  ImGui::Indent();
  ImGui::BeginDisabled(!r.shading);
  bool surface = r.surface_scalar;
  if (ImGui::Checkbox("surface scalar", &surface)) {
    r.surface_scalar = surface;
    apply_edit(wb, SetRenderSettings{r});
  }
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("On: shading weight x S = 1 - (1 - g)^2, homogeneous regions stay unshaded.\n"
                      "Off: the shading weight alone, fully shaded wherever it is 1 (iso always shades fully)");
  ImGui::EndDisabled();
  ImGui::Unindent();
  if (r.mode == RenderMode::Iso) {
    float iso = static_cast<float>(r.iso_value);
    const bool changed = ImGui::SliderFloat("iso value s", &iso, 0.f, 1.f, "%.3f");
    r.iso_value = iso;
    settings_item(wb, changed, r);
  }
  float rate = static_cast<float>(r.slices_per_voxel);
  {
    const bool changed = ImGui::SliderFloat("samples per voxel", &rate, 0.25f, 8.f, "%.2f", ImGuiSliderFlags_Logarithmic);
    record_item(wb, "slices_per_voxel", ImGui::CalcItemWidth());
    r.slices_per_voxel = std::clamp(static_cast<double>(rate), 0.01, 64.0);
    settings_item(wb, changed, r);
  }
  float bg[3] = {float(r.background[0]), float(r.background[1]), float(r.background[2])};
  {
    const bool changed = ImGui::ColorEdit3("background", bg);
    r.background = {bg[0], bg[1], bg[2], 1.0};
    settings_item(wb, changed, r);
  }

  ImGui::Separator();
  int lighting = static_cast<int>(r.lighting);
  if (combo_fitted("lighting", &lighting, kLightingLabels)) {
    r.lighting = static_cast<Lighting>(lighting);
    apply_edit(wb, SetRenderSettings{r});
  }
  if (r.lighting != Lighting::None)
    text_wrapped_coloured(ImVec4(1.f, 0.75f, 0.45f, 1.f), lighting_note());
  ImGui::BeginGroup();
  {
    const bool changed = light_arcball("##light", r.light_direction, 42.f);
    record_item(wb, "light_direction");
    settings_item(wb, changed, r);
  }
  ImGui::EndGroup();
  ImGui::SameLine();
  ImGui::BeginGroup();
  ImGui::TextWrapped("light toward (%.2f, %.2f, %.2f)", r.light_direction[0], r.light_direction[1], r.light_direction[2]);
  text_wrapped_disabled("eye space; drag the ball to turn it");
  float blur = static_cast<float>(r.blur_angle_deg), phase = static_cast<float>(r.phase_g);
  // Beside the ball: the sliders take what is left of the line.
  ImGui::PushItemWidth(frame_width_for("blur angle", ImGui::CalcItemWidth(), 60.f));
  {
    const bool changed = ImGui::SliderFloat("blur angle", &blur, 0.f, 90.f, "%.1f deg");
    record_item(wb, "blur_angle_deg", ImGui::CalcItemWidth());
    r.blur_angle_deg = blur;
    settings_item(wb, changed, r);
  }
  {
    const bool changed = ImGui::SliderFloat("phase g", &phase, -0.99f, 0.99f, "%.2f");
    record_item(wb, "phase_g", ImGui::CalcItemWidth());
    r.phase_g = phase;
    settings_item(wb, changed, r);
  }
  float light[3] = {float(r.light_color[0]), float(r.light_color[1]), float(r.light_color[2])};
  {
    const bool changed = ImGui::ColorEdit3("light colour", light, ImGuiColorEditFlags_NoInputs);
    r.light_color = {light[0], light[1], light[2]};
    settings_item(wb, changed, r);
  }
  draw_add_light(wb);
  ImGui::PopItemWidth();
  ImGui::EndGroup();
  draw_extra_lights(wb, r);

  ImGui::Separator();
  draw_value_window(wb);
  draw_clip_settings(wb);

  bool perspective = wb.view.camera.projection == Projection::Perspective;
  if (ImGui::Checkbox("perspective", &perspective))
    wb.view.camera.projection = perspective ? Projection::Perspective : Projection::Orthographic;
  if (perspective) {
    same_line_if_fits(labelled_width(120.f, "field of view"));
    float fov = static_cast<float>(wb.view.camera.fov_deg);
    ImGui::SetNextItemWidth(frame_width_for("field of view", 120.f));
    if (ImGui::SliderFloat("field of view", &fov, 5.f, 120.f, "%.0f deg")) wb.view.camera.fov_deg = fov;
  }
  same_line_if_fits(button_width("reset view (R)"));
  if (ImGui::SmallButton("reset view (R)")) reset_view(wb);
  draw_filter(wb, wb.doc().render);  // the document's, not the sliders' float-rounded copy
  ImGui::PopItemWidth();
}

namespace {

// The tabs' labels, and the shorter ones the tab bar shows where the long ones do not fit (the ids
// after ### stay; the long label is the short one's tooltip).
struct TabLabels {
  const char* long_label;
  const char* short_label;
};
constexpr TabLabels kTabs[] = {{"Probe###probe", "Probe###probe"},
                               {"Render settings###render", "Render###render"},
                               {"Boundaries###boundaries", "Edges###boundaries"},
                               {"Suggest###suggest", "Suggest###suggest"},
                               {"Gallery###gallery", "Gallery###gallery"}};

bool use_short_tab_labels() {
  const ImGuiStyle& style = ImGui::GetStyle();
  float width = -style.ItemInnerSpacing.x;
  for (const TabLabels& t : kTabs)
    width += ImGui::CalcTextSize(t.long_label, nullptr, true).x + 2.f * style.FramePadding.x + style.ItemInnerSpacing.x;
  return width > ImGui::GetContentRegionAvail().x;
}

}  // namespace

void draw_settings_and_probe(Workbench& wb, const PixelRect& rect) {
  ImGui::SetNextWindowPos(ImVec2(rect.x0, rect.y0));
  ImGui::SetNextWindowSize(ImVec2(rect.width(), rect.height()));
  ImGui::Begin("Settings and probe", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoTitleBar);
  const bool short_labels = use_short_tab_labels();
  const auto label = [&](std::size_t i) { return short_labels ? kTabs[i].short_label : kTabs[i].long_label; };
  const auto tooltip = [&](std::size_t i) {
    const char* full = kTabs[i].long_label;
    if (short_labels && std::strcmp(full, kTabs[i].short_label) != 0 && ImGui::IsItemHovered())
      ImGui::SetTooltip("%.*s", static_cast<int>(std::strcspn(full, "#")), full);
  };
  if (ImGui::BeginTabBar("settings tabs")) {
    const bool probe_new = wb.probe && wb.probe->count != wb.probe_tab_shown_for;
    const bool probe_shown = ImGui::BeginTabItem(label(0), nullptr, probe_new ? ImGuiTabItemFlags_SetSelected : 0);
    tooltip(0);
    if (probe_shown) {
      draw_probe_panel(wb);
      ImGui::EndTabItem();
    }
    if (probe_new) wb.probe_tab_shown_for = wb.probe->count;
    const bool settings_shown = ImGui::BeginTabItem(label(1));
    tooltip(1);
    record_item(wb, "render_settings");
    if (settings_shown) {
      draw_render_settings(wb);
      ImGui::EndTabItem();
    }
    const bool boundaries_shown = ImGui::BeginTabItem(label(2));
    tooltip(2);
    record_item(wb, "boundaries");
    if (boundaries_shown) {
      draw_boundary_panel(wb);
      ImGui::EndTabItem();
    }
    const bool suggest_shown = ImGui::BeginTabItem(label(3));
    tooltip(3);
    record_item(wb, "suggest");
    if (suggest_shown) {
      draw_suggest_panel(wb);
      ImGui::EndTabItem();
    }
    const bool gallery_shown = ImGui::BeginTabItem(label(4));
    tooltip(4);
    record_item(wb, "gallery");
    if (gallery_shown) {
      draw_gallery_panel(wb);
      ImGui::EndTabItem();
    }
    ImGui::EndTabBar();
  }
  check_panel_fits(wb, "settings panel");
  ImGui::End();
}

}  // namespace tfwb::app::gui
