// The Gallery panel: a design gallery (Marks et al. 1997, scene/gallery.h) of TFs around the
// document. Generate samples and renders the thumbnails on the panel's worker thread with its
// own headless OpenGL context, so the window stays responsive (a progress bar counts the
// thumbnails); the K most different are then shown as image buttons laid out in rows, and a
// click loads that TF into the editor as one undoable edit.
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "app/gui/fit_text.h"
#include "app/gui/panels.h"
#include "app/gui/workbench_actions.h"
#include "classify/error.h"
#include "render/gl/gl_context.h"
#include "render/gl/gl_error.h"

namespace tfwb::app::gui {
namespace {

constexpr float kThumbnailPx = 72.f;

GalleryOptions panel_options(const GalleryPanelState& g) {
  GalleryOptions o;
  o.sampling.mode = g.placements ? GallerySamplingMode::Placements : GallerySamplingMode::Perturb;
  o.sampling.count = g.count;
  o.sampling.seed = static_cast<std::uint64_t>(std::max(g.seed, 0));
  o.clusters = std::min(g.clusters, g.count);
  o.thumbnail_size = g.thumbnail_size;
  return o;
}

// The premultiplied thumbnail over black as opaque 8-bit RGBA.
std::vector<std::uint8_t> rgba8(const RgbaImage& image) {
  std::vector<std::uint8_t> bytes(4 * image.pixel_count());
  for (std::size_t i = 0; i < image.pixel_count(); ++i) {
    for (int c = 0; c < 3; ++c)
      bytes[4 * i + c] = static_cast<std::uint8_t>(std::lround(255.f * std::clamp(image.pixels[4 * i + c], 0.f, 1.f)));
    bytes[4 * i + 3] = 255;
  }
  return bytes;
}

// The job, on the worker thread: it touches nothing of the workbench, only its copies.
LatestJobWorker<GalleryJobResult>::Job gallery_job(std::shared_ptr<const Volume> volume, TfDocument start,
                                                   GalleryOptions options, std::shared_ptr<std::atomic<std::size_t>> rendered) {
  return [volume, start, options, rendered](std::stop_token stop) -> std::optional<GalleryJobResult> {
    const auto begin = std::chrono::steady_clock::now();
    const std::unique_ptr<GlContext> context = create_headless_context(HeadlessBackend::Auto);
    VolumeAnalysis analysis(volume);
    const Gallery gallery = make_gallery(analysis, *context, start, options, [&](std::size_t done, std::size_t) {
      rendered->store(done);
      return !stop.stop_requested();
    });
    if (stop.stop_requested() || gallery.shown.empty()) return std::nullopt;
    return GalleryJobResult{gallery.shown_documents(), gallery.shown_thumbnails(),
                            std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count()};
  };
}

void show_result(Workbench& wb, GalleryJobResult result) {
  GalleryPanelState& g = wb.gallery;
  g.documents = std::move(result.documents);
  g.seconds = result.seconds;
  g.picked = -1;
  g.textures.clear();
  for (const RgbaImage& image : result.thumbnails) {
    auto texture = std::make_unique<ImageTexture>(*wb.window);
    texture->upload(image.width, image.height, rgba8(image));
    g.textures.push_back(std::move(texture));
  }
  char text[160];
  std::snprintf(text, sizeof text, "gallery: the %zu most different of %d TFs in %.1f s; click one to load it",
                g.documents.size(), g.running_count, g.seconds);
  set_status(wb, text);
}

}  // namespace

void start_gallery(Workbench& wb, bool wait) {
  GalleryPanelState& g = wb.gallery;
  const GalleryOptions options = panel_options(g);
  if (const std::string problem = gallery_options_problem(options); !problem.empty()) {
    g.error = problem;
    set_status(wb, "gallery: " + problem, true);
    return;
  }
  if (!g.worker) g.worker = std::make_unique<LatestJobWorker<GalleryJobResult>>();
  g.rendered = std::make_shared<std::atomic<std::size_t>>(0);
  const auto& volume = wb.analysis->shared_volume();
  g.worker->submit(gallery_job(volume, gallery_starting_point(*wb.analysis, &wb.doc()), options, g.rendered));
  g.running = true;
  g.running_count = options.sampling.count;
  g.error.clear();
  if (wait) {
    g.worker->wait_idle();
    update_gallery(wb);
  }
}

void update_gallery(Workbench& wb) {
  GalleryPanelState& g = wb.gallery;
  if (!g.running || !g.worker) return;
  try {
    std::optional<GalleryJobResult> result = g.worker->take();
    if (!result) return;  // still running
    g.running = false;
    show_result(wb, std::move(*result));
    return;
  } catch (const Error& e) {
    g.error = e.what();
  } catch (const GlError& e) {
    g.error = std::string("no headless OpenGL context for the thumbnails: ") + e.what();
  } catch (const std::exception&) {
    g.error = "the gallery could not be made (out of memory?)";
  }
  g.running = false;
  set_status(wb, "gallery: " + g.error, true);
}

bool gallery_pick(Workbench& wb, std::size_t index) {
  GalleryPanelState& g = wb.gallery;
  if (index >= g.documents.size()) {
    set_status(wb, "the gallery shows " + std::to_string(g.documents.size()) + " TFs, none numbered " + std::to_string(index),
               true);
    return false;
  }
  if (!apply_edit(wb, ReplaceDocument{g.documents[index]})) return false;
  g.picked = static_cast<int>(index);
  set_status(wb, "gallery TF " + std::to_string(index) + " loaded (ctrl+z undoes)");
  return true;
}

void draw_gallery_panel(Workbench& wb) {
  GalleryPanelState& g = wb.gallery;
  ImGui::TextWrapped("A design gallery (Marks et al. 1997): TFs sampled around the document, rendered small, the most "
                     "different shown. Click one to load it.");
  ImGui::PushItemWidth(frame_width_for("shown", 120.f));
  ImGui::SliderInt("TFs", &g.count, 4, 256);
  record_item(wb, "gallery_count", ImGui::CalcItemWidth());
  same_line_if_fits(labelled_width(ImGui::CalcItemWidth(), "shown"));
  ImGui::SliderInt("shown", &g.clusters, 1, 16);
  record_item(wb, "gallery_clusters", ImGui::CalcItemWidth());
  ImGui::InputInt("seed", &g.seed);
  ImGui::PopItemWidth();
  same_line_if_fits(check_width("placements"));
  ImGui::Checkbox("placements", &g.placements);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Random 1D Gaussians and 2D triangles instead of the document's widgets moved");
  if (ImGui::Button(g.running ? "Generate again" : "Generate")) start_gallery(wb);
  record_item(wb, "gallery_generate");
  if (g.running) {
    const std::size_t done = g.rendered ? g.rendered->load() : 0;
    const std::string label = std::to_string(done) + " / " + std::to_string(g.running_count) + " thumbnails";
    ImGui::SameLine();
    ImGui::ProgressBar(static_cast<float>(done) / static_cast<float>(std::max(g.running_count, 1)), ImVec2(-1.f, 0.f),
                       label.c_str());
  }
  if (!g.error.empty()) text_wrapped_coloured(ImVec4(1.f, 0.45f, 0.4f, 1.f), g.error);
  const float spacing = ImGui::GetStyle().ItemSpacing.x + 2.f * ImGui::GetStyle().FramePadding.x;
  const int per_row = std::max(1, static_cast<int>(ImGui::GetContentRegionAvail().x / (kThumbnailPx + spacing)));
  for (std::size_t i = 0; i < g.textures.size(); ++i) {
    const auto id = reinterpret_cast<ImTextureID>(static_cast<std::uintptr_t>(g.textures[i]->name()));
    const bool picked = g.picked == static_cast<int>(i);
    if (ImGui::ImageButton(id, ImVec2(kThumbnailPx, kThumbnailPx), ImVec2(0, 0), ImVec2(1, 1), -1,
                           picked ? ImVec4(0.9f, 0.7f, 0.2f, 1.f) : ImVec4(0, 0, 0, 0)))
      gallery_pick(wb, i);
    record_item(wb, ("gallery_" + std::to_string(i)).c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("TF %zu: click to load it", i);
    if ((i + 1) % static_cast<std::size_t>(per_row) != 0 && i + 1 < g.textures.size()) ImGui::SameLine();
  }
}

}  // namespace tfwb::app::gui
