// The render settings' clipping controls: a crop box in voxels and one clip plane (normal and
// offset in mm from the volume's centre along its index axes), as tfwb render's --crop and
// --clip-plane (render/frame_settings.h ClipSettings). They belong to the view, not the TF.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <imgui.h>

#include "app/clip_args.h"
#include "app/gui/panels.h"
#include "app/gui/workbench.h"
#include "render/clip.h"

namespace tfwb::app::gui {

namespace {

void apply_crop_voxels(Workbench& wb) {
  const Volume& volume = wb.analysis->volume();
  const auto& dims = volume.dims();
  const auto& sp = volume.spacing_mm();
  std::array<std::size_t, 3> begin{}, end{};
  for (int a = 0; a < 3; ++a) {
    int& lo = wb.view.crop_voxels[2 * a];
    int& hi = wb.view.crop_voxels[2 * a + 1];
    hi = std::clamp(hi, 1, static_cast<int>(dims[a]));
    lo = std::clamp(lo, 0, hi - 1);
    begin[a] = static_cast<std::size_t>(lo);
    end[a] = static_cast<std::size_t>(hi);
  }
  set_crop_voxels(wb.view.clip, begin, end, dims, {sp[0], sp[1], sp[2]});
}

}  // namespace

void run_clip_action(Workbench& wb, const std::string& name, const std::string& value) {
  ClipSettings& clip = wb.view.clip;
  if (name == "crop") {
    if (value == "off") {
      clip.crop = false;
      return;
    }
    const VoxelBox box = checked_crop(value, wb.analysis->volume().dims(), "");
    for (int a = 0; a < 3; ++a) {
      wb.view.crop_voxels[2 * a] = static_cast<int>(box.begin[a]);
      wb.view.crop_voxels[2 * a + 1] = static_cast<int>(box.end[a]);
    }
    apply_crop_voxels(wb);
    return;
  }
  if (value == "off") {
    clip.plane = false;
    return;
  }
  const glm::dvec4 plane = parse_clip_plane(value, "");
  set_clip_plane(clip, glm::dvec3(plane), plane.w);
}

void draw_clip_settings(Workbench& wb) {
  ClipSettings& clip = wb.view.clip;
  const auto& dims = wb.analysis->volume().dims();
  if (!clip.crop && wb.view.crop_voxels == std::array<int, 6>{})  // the whole volume to start from
    wb.view.crop_voxels = {0, int(dims[0]), 0, int(dims[1]), 0, int(dims[2])};
  bool crop = clip.crop;
  if (ImGui::Checkbox("crop", &crop)) {
    clip.crop = crop;
    if (crop) apply_crop_voxels(wb);
  }
  record_item(wb, "crop");
  if (clip.crop) {
    static constexpr const char* kAxes[] = {"x voxels", "y voxels", "z voxels"};
    for (int a = 0; a < 3; ++a) {
      if (ImGui::DragIntRange2(kAxes[a], &wb.view.crop_voxels[2 * a], &wb.view.crop_voxels[2 * a + 1], 1.f, 0,
                               int(dims[a])))
        apply_crop_voxels(wb);
      record_item(wb, kAxes[a], ImGui::CalcItemWidth());
    }
  }
  bool plane = clip.plane;
  if (ImGui::Checkbox("clip plane", &plane)) {
    if (plane) set_clip_plane(clip, glm::length(clip.plane_normal) > 0.0 ? clip.plane_normal : glm::dvec3(0, 0, 1), clip.plane_offset);
    clip.plane = plane;
  }
  record_item(wb, "clip plane");
  if (clip.plane) {
    float n[3] = {float(clip.plane_normal.x), float(clip.plane_normal.y), float(clip.plane_normal.z)};
    float d = float(clip.plane_offset);
    const bool normal_changed = ImGui::DragFloat3("plane normal", n, 0.01f, -1.f, 1.f, "%.2f");
    const bool offset_changed = ImGui::DragFloat("plane offset", &d, 0.5f, -1e4f, 1e4f, "%.1f mm");
    const glm::dvec3 normal(n[0], n[1], n[2]);
    if ((normal_changed || offset_changed) && glm::length(normal) > 0.0) set_clip_plane(clip, normal, d);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("keeps the points p with n . p <= offset (mm from the volume's centre)");
  }
}

}  // namespace tfwb::app::gui
