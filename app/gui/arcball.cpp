#include "app/gui/arcball.h"

#include <imgui.h>

#include <glm/gtc/quaternion.hpp>

#include <cmath>

namespace tfwb::app::gui {

glm::dvec3 arcball_point(double u, double v) {
  const double r2 = u * u + v * v;
  if (r2 <= 1.0) return {u, v, std::sqrt(1.0 - r2)};
  const double r = std::sqrt(r2);
  return {u / r, v / r, 0.0};
}

glm::dvec3 arcball_rotate(const glm::dvec3& direction, const glm::dvec3& from, const glm::dvec3& to) {
  const glm::dvec3 a = glm::normalize(from), b = glm::normalize(to);
  const glm::dvec3 axis = glm::cross(a, b);
  const double sine = glm::length(axis), cosine = glm::dot(a, b);
  if (sine < 1e-12) return glm::normalize(direction);  // no turn (the antipode cannot be reached in one drag step)
  const glm::dquat q = glm::angleAxis(std::atan2(sine, cosine), axis / sine);
  return glm::normalize(q * direction);
}

bool light_arcball(const char* id, std::array<double, 3>& direction, float radius_px) {
  ImGuiStorage* storage = ImGui::GetStateStorage();
  const ImGuiID key = ImGui::GetID(id);
  const ImVec2 corner = ImGui::GetCursorScreenPos();
  const ImVec2 centre(corner.x + radius_px, corner.y + radius_px);
  ImGui::InvisibleButton(id, ImVec2(2.f * radius_px, 2.f * radius_px));
  const ImGuiIO& io = ImGui::GetIO();
  auto disc = [&](ImVec2 p) { return arcball_point((p.x - centre.x) / radius_px, -(p.y - centre.y) / radius_px); };
  bool changed = false;
  glm::dvec3 d(direction[0], direction[1], direction[2]);
  if (ImGui::IsItemActivated()) {
    // Remember where the drag started and the direction then.
    const glm::dvec3 p0 = disc(io.MousePos);
    storage->SetFloat(key + 1, float(p0.x)), storage->SetFloat(key + 2, float(p0.y)), storage->SetFloat(key + 3, float(p0.z));
    storage->SetFloat(key + 4, float(d.x)), storage->SetFloat(key + 5, float(d.y)), storage->SetFloat(key + 6, float(d.z));
  }
  if (ImGui::IsItemActive() && (io.MouseDelta.x != 0.f || io.MouseDelta.y != 0.f)) {
    const glm::dvec3 p0(storage->GetFloat(key + 1), storage->GetFloat(key + 2), storage->GetFloat(key + 3));
    const glm::dvec3 d0(storage->GetFloat(key + 4), storage->GetFloat(key + 5), storage->GetFloat(key + 6));
    d = arcball_rotate(d0, p0, disc(io.MousePos));
    direction = {d.x, d.y, d.z};
    changed = true;
  }
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddCircleFilled(centre, radius_px, IM_COL32(40, 44, 52, 255), 32);
  draw->AddCircle(centre, radius_px, IM_COL32(150, 150, 150, 255), 32);
  draw->AddLine(ImVec2(centre.x - radius_px, centre.y), ImVec2(centre.x + radius_px, centre.y), IM_COL32(90, 90, 90, 255));
  draw->AddLine(ImVec2(centre.x, centre.y - radius_px), ImVec2(centre.x, centre.y + radius_px), IM_COL32(90, 90, 90, 255));
  const ImVec2 tip(centre.x + static_cast<float>(d.x) * radius_px, centre.y - static_cast<float>(d.y) * radius_px);
  draw->AddLine(centre, tip, IM_COL32(255, 220, 120, 255), 1.5f);
  if (d.z >= 0.0) draw->AddCircleFilled(tip, 5.f, IM_COL32(255, 220, 120, 255));
  else draw->AddCircle(tip, 5.f, IM_COL32(255, 220, 120, 255), 12, 1.5f);
  return changed;
}

}  // namespace tfwb::app::gui
