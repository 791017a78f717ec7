#pragma once
// File > Open volume...'s state (app/gui/open_volume.cpp): the path field of its dialog, the
// recent volumes, and the load running on its worker thread (the volume read, its analysis and
// histograms made there while the window keeps drawing the old volume) with its progress.
#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "classify/analysis/volume_analysis.h"
#include "scene/latest_job_worker.h"

namespace tfwb::app::gui {

// What a finished load hands the GUI thread: the new volume's analysis, its histograms and g_max
// already computed.
struct OpenVolumeResult {
  std::string spec;
  std::unique_ptr<VolumeAnalysis> analysis;
};

struct OpenVolumeState {
  bool dialog_open = false, just_opened = false;
  char path[1024] = {};

  std::vector<std::string> recent;  // most recent first, at most 8

  std::unique_ptr<LatestJobWorker<OpenVolumeResult>> worker;  // made on the first open
  std::shared_ptr<std::atomic<double>> progress;              // 0..1 of the running load
  bool running = false;
  std::string running_spec;
  std::string error;  // why the last open failed ("" after a success)
};

}  // namespace tfwb::app::gui
