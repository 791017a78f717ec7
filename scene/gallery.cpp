// The design gallery's pipeline: sampling, thumbnails, clusters and layout (scene/gallery.h).
#include "scene/gallery.h"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "render/anatomical_view.h"
#include "render/gl/gl_context.h"
#include "render/slicer/slice_renderer.h"
#include "scene/document_scene.h"
#include "scene/gallery_analysis.h"
#include "widgets/material_suggest_tf.h"

namespace tfwb {
namespace {

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

}  // namespace

std::string gallery_options_problem(const GalleryOptions& o) {
  if (std::string problem = gallery_sampling_problem(o.sampling); !problem.empty()) return problem;
  if (o.clusters < 1 || o.clusters > o.sampling.count)
    return "the gallery shows 1 to count (" + std::to_string(o.sampling.count) + ") TFs, asked for " +
           std::to_string(o.clusters);
  if (o.thumbnail_size < 16 || o.thumbnail_size > 1024)
    return "the thumbnail size must be 16 to 1024 pixels, got " + std::to_string(o.thumbnail_size);
  if (!(o.slices_per_voxel > 0.0 && o.slices_per_voxel <= 64.0))
    return "the thumbnails' samples per voxel must be in (0, 64]";
  return {};
}

TfDocument gallery_starting_point(VolumeAnalysis& analysis, const TfDocument* current) {
  TfDocument start = default_document();
  if (current) {
    start = *current;
  } else if (const SuggestedTf suggested = suggest_transfer_function(analysis); !suggested.widgets.empty()) {
    start = suggested_document(suggested);
  }
  start.selection.clear();
  start.revision = 0;
  return start;
}

FrameSettings thumbnail_settings(const TfDocument& doc, const GalleryOptions& options) {
  FrameSettings settings = frame_settings_for(doc.render);
  if (settings.mode == RenderMode::Preint || settings.mode == RenderMode::Preclass) settings.mode = RenderMode::Post;
  settings.global_light.model = LightingModel::None;
  settings.slices_per_voxel = options.slices_per_voxel;
  settings.width = settings.height = options.thumbnail_size;
  settings.camera = options.camera;
  return settings;
}

std::vector<TfDocument> Gallery::shown_documents() const {
  std::vector<TfDocument> docs;
  for (const std::size_t i : shown) docs.push_back(samples[i]);
  return docs;
}

std::vector<RgbaImage> Gallery::shown_thumbnails() const {
  std::vector<RgbaImage> images;
  for (const std::size_t i : shown) images.push_back(thumbnails[i]);
  return images;
}

std::vector<RgbaImage> render_thumbnails(VolumeAnalysis& analysis, GlContext& context, const std::vector<TfDocument>& docs,
                                         const GalleryOptions& options, const GalleryProgress& progress, double* setup_ms) {
  context.make_current();
  DocumentScene scene(analysis);
  scene.set_gradients_on_cpu(false);  // OpenGL alone reads them here
  SliceRenderer renderer(context);
  const glm::dmat3 box_axes = box_orientation(analysis.volume().metadata()).axes;
  std::vector<RgbaImage> images;
  images.reserve(docs.size());
  for (std::size_t i = 0; i < docs.size(); ++i) {
    const auto start = std::chrono::steady_clock::now();
    FrameSettings settings = thumbnail_settings(docs[i], options);
    settings.camera.box_axes = box_axes;  // drawn in the volume's world space, as the workbench draws it
    scene.set_document(docs[i]);
    scene.prepare(settings);
    scene.upload(renderer, settings);
    images.push_back(renderer.render(settings));
    if (i == 0 && setup_ms) *setup_ms = ms_since(start);
    if (progress && !progress(i + 1, docs.size())) break;
  }
  return images;
}

void choose_and_lay_out(Gallery& gallery, int clusters) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n = gallery.thumbnails.size();
  std::vector<std::vector<float>> descriptors;
  descriptors.reserve(n);
  for (const RgbaImage& image : gallery.thumbnails) descriptors.push_back(image_descriptor(image));
  const std::vector<double> distances = distance_matrix(descriptors);
  gallery.shown = k_medoids(distances, n, static_cast<std::size_t>(clusters));
  gallery.positions = classical_mds(sub_matrix(distances, n, gallery.shown), gallery.shown.size());
  gallery.layout = grid_layout(gallery.positions);
  gallery.cluster_ms = ms_since(start);
}

Gallery make_gallery(VolumeAnalysis& analysis, GlContext& context, const TfDocument& start, const GalleryOptions& options,
                     const GalleryProgress& progress) {
  if (const std::string problem = gallery_options_problem(options); !problem.empty()) throw std::invalid_argument(problem);
  Gallery gallery;
  gallery.samples = sample_gallery_tfs(start, options.sampling);
  const auto begin = std::chrono::steady_clock::now();
  gallery.thumbnails = render_thumbnails(analysis, context, gallery.samples, options, progress, &gallery.setup_ms);
  gallery.render_ms = ms_since(begin) - gallery.setup_ms;
  if (gallery.thumbnails.size() < gallery.samples.size()) return gallery;  // stopped
  choose_and_lay_out(gallery, options.clusters);
  return gallery;
}

}  // namespace tfwb
