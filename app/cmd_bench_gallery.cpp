// tfwb bench gallery [VOLUME]: the design gallery's time (64 thumbnails of 128 x 128 of the
// engine CT sampled, rendered, clustered and laid out; median of --repeats runs) and the
// thumbnails' error against the same TFs at the document's own rate. A measurement, not a test
// (bench/RESULTS.md "Design gallery", docs/guidance.md "A design gallery").
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "app/commands.h"
#include "app/gallery_args.h"
#include "app/volume_args.h"
#include "classify/error.h"
#include "render/gl/gl_context.h"
#include "render/slicer/slice_renderer.h"
#include "scene/document_scene.h"
#include "scene/gallery.h"
#include "scene/timed_frame.h"
#include "widgets/preset_json.h"

namespace tfwb::app {
namespace {

struct BenchGalleryArgs {
  VolumeArgs volume;
  GallerySamplingArgs sampling;
  int repeats = 3;
  std::string from;
};

std::string default_engine() {
  const char* env = std::getenv("TFWB_DATA_DIR");
  return (std::filesystem::path(env && *env ? env : TFWB_SHARED_DATA_DIR) / "engine" / "engine.nii.gz").string();
}

std::string load_average() {
  double load[3] = {0.0, 0.0, 0.0};
  if (getloadavg(load, 3) != 3) return "unknown";
  char text[64];
  std::snprintf(text, sizeof text, "%.2f %.2f %.2f", load[0], load[1], load[2]);
  return text;
}

// RMSE of each shown thumbnail against the same TF drawn at the document's rate: in the
// thumbnail's mode (the rate alone), and with the document's mode too (preint where it asks).
void print_thumbnail_error(VolumeAnalysis& analysis, GlContext& context, const Gallery& gallery, const GalleryOptions& o) {
  DocumentScene scene(analysis);
  scene.set_gradients_on_cpu(false);
  SliceRenderer renderer(context);
  std::vector<double> rate_only, with_mode;
  for (const std::size_t i : gallery.shown) {
    const TfDocument& doc = gallery.samples[i];
    FrameSettings same_mode = thumbnail_settings(doc, o);
    same_mode.slices_per_voxel = doc.render.slices_per_voxel;
    FrameSettings own = frame_settings_for(doc.render);
    own.global_light.model = LightingModel::None;
    own.width = own.height = o.thumbnail_size;
    own.camera = o.camera;
    scene.set_document(doc);
    for (const FrameSettings* s : {&same_mode, &own}) {
      scene.prepare(*s);
      scene.upload(renderer, *s);
      const double rmse = compare_images(gallery.thumbnails[i], renderer.render(*s)).rmse;
      (s == &same_mode ? rate_only : with_mode).push_back(rmse);
    }
  }
  const auto mean = [](const std::vector<double>& v) {
    double sum = 0.0;
    for (double x : v) sum += x;
    return v.empty() ? 0.0 : sum / static_cast<double>(v.size());
  };
  std::cout << "thumbnail RMSE (premultiplied RGBA) of the " << gallery.shown.size() << " shown, at " << o.slices_per_voxel
            << " samples/voxel against the document's " << gallery.samples[0].render.slices_per_voxel
            << ":\n  same mode (" << mode_name(thumbnail_settings(gallery.samples[0], o).mode) << "): mean " << mean(rate_only)
            << ", max " << *std::max_element(rate_only.begin(), rate_only.end()) << "\n  the document's mode ("
            << mode_name(gallery.samples[0].render.mode) << ", unlit): mean " << mean(with_mode) << ", max "
            << *std::max_element(with_mode.begin(), with_mode.end()) << "\n";
}

void run_bench_gallery(BenchGalleryArgs a) {
  if (a.repeats < 1) throw Error("", "--repeats", "--repeats must be at least 1");
  if (a.volume.spec.empty()) a.volume.spec = default_engine();
  const GalleryOptions o = a.sampling.options();
  const std::shared_ptr<const Volume> volume = std::make_shared<const Volume>(a.volume.load());
  std::unique_ptr<GlContext> context = create_headless_context(HeadlessBackend::Auto);
  const std::optional<Preset> preset = a.from.empty() ? std::nullopt : std::optional<Preset>(load_preset(a.from));
  VolumeAnalysis start_analysis(volume);
  // The default TF unless --from says otherwise: the timed work is the gallery's, not a suggestion's.
  const TfDocument fallback = default_document();
  const TfDocument start = gallery_starting_point(start_analysis, preset ? &preset->document : &fallback);
  std::vector<double> total_s;
  Gallery gallery;
  for (int r = 0; r < a.repeats; ++r) {
    VolumeAnalysis analysis(volume);  // each run computes its gradients again, as a new gallery does
    const auto begin = std::chrono::steady_clock::now();
    gallery = make_gallery(analysis, *context, start, o);
    total_s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count());
    std::cout << "run " << r + 1 << ": " << total_s.back() << " s (first thumbnail " << gallery.setup_ms / 1000.0
              << " s, the other " << a.sampling.count - 1 << " " << gallery.render_ms / 1000.0 << " s, clusters and layout "
              << gallery.cluster_ms / 1000.0 << " s)\n";
  }
  std::cout << "gallery of " << volume->dims()[0] << " x " << volume->dims()[1] << " x " << volume->dims()[2] << ": "
            << a.sampling.count << " thumbnails of " << a.sampling.size << " x " << a.sampling.size << " at " << o.slices_per_voxel
            << " samples/voxel, " << a.sampling.clusters << " shown: median " << median(total_s) << " s of " << a.repeats
            << " runs\n";
  VolumeAnalysis analysis(volume);
  print_thumbnail_error(analysis, *context, gallery, o);
  std::cout << "machine: " << std::thread::hardware_concurrency() << " cores, GL " << context->backend_name() << ", "
            << context->info().renderer << "; load average " << load_average() << "\n";
}

}  // namespace

void add_bench_gallery_command(CLI::App& bench) {
  auto a = std::make_shared<BenchGalleryArgs>();
  a->volume.spec.clear();
  auto* cmd = bench.add_subcommand("gallery", "The design gallery: time of sampling, rendering and clustering its "
                                              "thumbnails, and their error against the document's rate");
  a->volume.add_to(*cmd, false);
  a->volume.spec.clear();
  a->sampling.add_to(*cmd);
  cmd->add_option("--repeats", a->repeats, "Runs timed (the median is reported)")->capture_default_str();
  cmd->add_option("--from", a->from, "The tfwb preset to start from (default: the default TF)");
  cmd->callback([a] { run_bench_gallery(*a); });
}

}  // namespace tfwb::app
