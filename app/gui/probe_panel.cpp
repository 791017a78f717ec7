// The probe panel (seed Fig. 17.5): where the probed ray's first feature is in 3D and what its
// values are, the boundary and material the ray met, s and g along the ray, and "classify here".
#include <imgui.h>

#include <algorithm>
#include <vector>

#include "app/gui/fit_text.h"
#include "app/gui/panels.h"
#include "app/gui/workbench_actions.h"

namespace tfwb::app::gui {
namespace {

void sample_line(const char* label, const ProbeSample& s) {
  ImGui::TextWrapped("%s: (%.2f, %.2f, %.2f) mm, value %.5g, s %.3f, g %.3f, %.2f mm along the ray", label, s.position_mm[0],
              s.position_mm[1], s.position_mm[2], s.value, s.s, s.g, s.t_mm);
}

void feature_line(const ProbeResult& r, const ProbeFeature& f) {
  if (!f.found()) {
    ImGui::TextDisabled("none");
    return;
  }
  const auto& p = r.samples[std::min(f.index, r.samples.size() - 1)].position_mm;
  ImGui::TextWrapped("s %.3f, g %.3f at (%.1f, %.1f, %.1f) mm (samples %zu..%zu)", f.s, f.g, p[0], p[1], p[2], f.begin, f.end);
}

}  // namespace

void draw_probe_panel(Workbench& wb) {
  if (!wb.probe) {
    ImGui::TextWrapped("Click the render view (or hold P and move over it) to probe the ray through that pixel: its "
                       "samples appear in both histogram views, and \"classify here\" places a widget on the first "
                       "feature it meets.");
    return;
  }
  const ProbeState& probe = *wb.probe;
  const ProbeResult& r = probe.result;
  ImGui::TextWrapped("pixel (%.0f, %.0f) of the view: %zu samples", probe.view_x, probe.view_y, r.samples.size());
  if (r.samples.empty()) {
    text_wrapped_disabled("the ray misses the volume");
    return;
  }
  if (r.first_feature) sample_line("first feature", r.samples[*r.first_feature]);
  else text_wrapped_disabled("no feature along the ray");
  ImGui::TextUnformatted("boundary:");
  ImGui::SameLine();
  feature_line(r, r.boundary);
  ImGui::TextUnformatted("material:");
  ImGui::SameLine();
  feature_line(r, r.material);

  std::vector<float> s(r.samples.size()), g(r.samples.size());
  for (std::size_t i = 0; i < r.samples.size(); ++i) s[i] = r.samples[i].s, g[i] = r.samples[i].g;
  const float width = ImGui::GetContentRegionAvail().x * 0.5f - 4.f;
  ImGui::PlotLines("##s", s.data(), static_cast<int>(s.size()), 0, "s along the ray", 0.f, 1.f, ImVec2(width, 44.f));
  ImGui::SameLine();
  ImGui::PlotLines("##g", g.data(), static_cast<int>(g.size()), 0, "g along the ray", 0.f, 1.f, ImVec2(width, 44.f));

  const Widget* selected = selected_widget(wb);
  const bool moves = selected && !is_1d(selected->shape);
  text_wrapped_disabled(moves ? "classify here moves the selected widget" : "classify here adds a widget");
  if (ImGui::Button("Classify here (C)")) classify_here(wb, FeatureChoice::First);
  same_line_if_fits(button_width("boundary"));
  if (ImGui::Button("boundary")) classify_here(wb, FeatureChoice::Boundary);
  same_line_if_fits(button_width("material"));
  if (ImGui::Button("material")) classify_here(wb, FeatureChoice::Material);
}

}  // namespace tfwb::app::gui
