#pragma once
// A design gallery of transfer functions (Marks et al. 1997), the engine `tfwb gallery`, the
// workbench's Gallery panel and `tfwb bench gallery` share: sample N TFs around a starting point
// (widgets/gallery_sampling.h), render a thumbnail of each with the slice renderer at a low
// sampling rate, keep the K most different (k-medoids on Lab descriptors) and lay them out by
// similarity (classical MDS; scene/gallery_analysis.h, scene/gallery_layout.h).
//
// Thumbnails: the document's own render settings at thumbnail_size^2 pixels and
// slices_per_voxel samples per voxel, unlit (no shadows or translucency: half-angle slicing
// costs a light buffer per slice), and preint and preclass drawn as post (no table and no
// pre-classified voxels per TF). docs/guidance.md "A design gallery" has the error this costs.
#include <array>
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "classify/analysis/volume_analysis.h"
#include "render/camera.h"
#include "render/frame_settings.h"
#include "render/image/image.h"
#include "scene/gallery_layout.h"
#include "widgets/gallery_sampling.h"
#include "widgets/tf_document.h"

namespace tfwb {

class GlContext;

// The default camera zoomed 1.3 times: the volume's box, not its bounding sphere, fills the frame.
inline CameraSpec thumbnail_camera() {
  CameraSpec camera;
  camera.zoom = 1.3;
  return camera;
}

struct GalleryOptions {
  GallerySampling sampling;
  int clusters = 8;          // K, at most sampling.count
  int thumbnail_size = 128;  // pixels per side
  double slices_per_voxel = 0.5;
  CameraSpec camera = thumbnail_camera();  // the default view, zoomed in to fill the thumbnail
};

// "" when the options can be used, else a sentence naming the first one that cannot (the
// sampling's, clusters in 1..count, thumbnail size in 16..1024, rate in (0, 64]).
std::string gallery_options_problem(const GalleryOptions& options);

// Where the gallery starts: the document being edited (or given) when there is one, else the TF
// proposed from the volume's 2D histogram (widgets/material_suggest_tf.h, as `tfwb suggest`),
// else (nothing found) the default TF (widgets/tf_document.h default_document()). Selection and
// revision are cleared.
TfDocument gallery_starting_point(VolumeAnalysis& analysis, const TfDocument* current = nullptr);

// The frame a thumbnail of `doc` is drawn with (above).
FrameSettings thumbnail_settings(const TfDocument& doc, const GalleryOptions& options);

// Called after each thumbnail with (done, total); returning false stops the gallery.
using GalleryProgress = std::function<bool(std::size_t done, std::size_t total)>;

struct Gallery {
  std::vector<TfDocument> samples;     // the N sampled TFs
  std::vector<RgbaImage> thumbnails;   // one per sample, premultiplied RGBA
  std::vector<std::size_t> shown;      // the K kept (indices into samples), in the labels' order
  std::vector<std::array<double, 2>> positions;  // MDS of the shown
  GalleryLayout layout;                // cells of the shown
  double render_ms = 0.0;              // the thumbnails (after the first TF's tables and shaders)
  double setup_ms = 0.0;               // the first thumbnail's extra: gradients, textures, shaders
  double cluster_ms = 0.0;             // descriptors, k-medoids, MDS and layout

  std::vector<TfDocument> shown_documents() const;
  std::vector<RgbaImage> shown_thumbnails() const;
};

// Renders `docs` into thumbnails on `context` (current on the calling thread). Returns fewer
// than docs.size() images when `progress` stopped it.
std::vector<RgbaImage> render_thumbnails(VolumeAnalysis& analysis, GlContext& context, const std::vector<TfDocument>& docs,
                                         const GalleryOptions& options, const GalleryProgress& progress = {},
                                         double* setup_ms = nullptr);

// Descriptors, clusters, MDS and layout of the thumbnails: fills shown, positions, layout and
// cluster_ms of `gallery` (its thumbnails set, at least `clusters` of them).
void choose_and_lay_out(Gallery& gallery, int clusters);

// All of it. Throws std::invalid_argument for options with a problem and Error for what the
// scene throws; returns a gallery with no thumbnails shown when `progress` stopped it.
Gallery make_gallery(VolumeAnalysis& analysis, GlContext& context, const TfDocument& start, const GalleryOptions& options,
                     const GalleryProgress& progress = {});

}  // namespace tfwb
