#pragma once
// The Gallery panel's state (app/gui/gallery_panel.cpp): the options of the next gallery, the
// worker thread that samples and renders it with its own headless OpenGL context (the window's
// context stays on the GUI thread), its progress, and the gallery shown: the K TFs and their
// thumbnails as textures of the window's context.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "render/gl/window_display.h"
#include "render/image/image.h"
#include "scene/gallery.h"
#include "scene/latest_job_worker.h"
#include "widgets/tf_document.h"

namespace tfwb::app::gui {

// What a finished job hands the GUI thread: the shown TFs and their thumbnails.
struct GalleryJobResult {
  std::vector<TfDocument> documents;
  std::vector<RgbaImage> thumbnails;
  double seconds = 0.0;
};

struct GalleryPanelState {
  int count = 64;
  int clusters = 9;
  int seed = 1;
  bool placements = false;
  int thumbnail_size = 128;

  std::unique_ptr<LatestJobWorker<GalleryJobResult>> worker;  // made on the first Generate
  std::shared_ptr<std::atomic<std::size_t>> rendered;         // thumbnails done by the running job
  bool running = false;
  int running_count = 0;

  std::vector<TfDocument> documents;  // the shown gallery
  std::vector<std::unique_ptr<ImageTexture>> textures;
  double seconds = 0.0;
  std::string error;
  int picked = -1;  // the TF last loaded from the gallery
};

}  // namespace tfwb::app::gui
