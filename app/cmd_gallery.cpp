// tfwb gallery VOLUME -o gallery.png: a design gallery of transfer functions (Marks et al.
// 1997): N TFs sampled around a starting preset, a thumbnail of each, the K most different laid
// out by similarity into one picture; --json writes the K shown as presets (scene/gallery.h).
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/gallery_args.h"
#include "app/volume_args.h"
#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/output_batch.h"
#include "render/gl/gl_context.h"
#include "render/gl/gl_error.h"
#include "render/image/image_io.h"
#include "scene/gallery.h"
#include "scene/progress.h"
#include "widgets/preset_json.h"

namespace tfwb::app {
namespace {

struct GalleryArgs {
  VolumeArgs volume;
  std::string output, json, from;
  GallerySamplingArgs sampling;
};

// tfs.json -> tfs_3.json: each shown TF alone, beside the array.
std::filesystem::path single_preset_path(const std::filesystem::path& json, std::size_t index) {
  return json.parent_path() / (json.stem().string() + "_" + std::to_string(index) + json.extension().string());
}

std::vector<Preset> shown_presets(const Gallery& gallery, const std::string& volume_name, const GalleryArgs& a) {
  std::vector<Preset> presets;
  for (std::size_t k = 0; k < gallery.shown.size(); ++k)
    presets.push_back({"gallery " + std::to_string(k) + " of " + volume_name,
                       "design gallery TF " + std::to_string(k) + ": sample " + std::to_string(gallery.shown[k]) + " of " +
                           std::to_string(a.sampling.count) + (a.sampling.placements ? " placements" : " around the start") + ", seed " +
                           std::to_string(a.sampling.seed),
                       gallery.samples[gallery.shown[k]]});
  return presets;
}

void run_gallery(const GalleryArgs& a) {
  std::vector<OutputPath> outputs{{"-o", a.output}};
  if (!a.json.empty()) outputs.push_back({"--json", a.json});
  check_output_paths(outputs);  // before any work: a failing command writes nothing
  const GalleryOptions options = a.sampling.options();
  if (!a.json.empty())
    for (int k = 0; k < a.sampling.clusters; ++k) outputs.push_back({"--json", single_preset_path(a.json, static_cast<std::size_t>(k))});
  check_output_paths(outputs);
  const std::optional<Preset> from = a.from.empty() ? std::nullopt : std::optional<Preset>(load_preset(a.from));
  VolumeAnalysis analysis(a.volume.load());
  const TfDocument start = gallery_starting_point(analysis, from ? &from->document : nullptr);

  std::unique_ptr<GlContext> context;
  try {
    context = create_headless_context(HeadlessBackend::Auto);
  } catch (const GlError& e) {
    throw Error("", "", std::string("no headless OpenGL context for the thumbnails: ") + e.what());
  }
  Gallery gallery;
  {
    ProgressLine progress("rendering " + std::to_string(a.sampling.count) + " thumbnails");
    gallery = make_gallery(analysis, *context, start, options, [&](std::size_t done, std::size_t total) {
      progress.set_fraction(static_cast<double>(done) / static_cast<double>(total));
      return true;
    });
  }
  const Volume& volume = analysis.volume();
  const std::string name = std::filesystem::path(volume.source().empty() ? a.volume.spec : volume.source()).filename().string();
  const RgbaImage picture = compose_gallery(gallery.shown_thumbnails(), gallery.layout);
  OutputBatch batch;  // the picture and every preset together, or nothing
  batch.stage_with(a.output, [&](const std::filesystem::path& p) { write_png(p, picture); });
  if (!a.json.empty()) {
    const std::vector<Preset> presets = shown_presets(gallery, name, a);
    std::string array = "[\n";
    for (std::size_t k = 0; k < presets.size(); ++k) {
      const std::string text = preset_to_json(presets[k], a.json);
      array += text.substr(0, text.find_last_not_of('\n') + 1) + (k + 1 < presets.size() ? ",\n" : "\n");
      batch.stage(single_preset_path(a.json, k), text);
    }
    batch.stage(a.json, array + "]\n");
  }
  batch.commit();
  std::cout << "gallery of " << name << ": " << a.sampling.count << " TFs " << (a.sampling.placements ? "placed" : "around the start")
            << " (seed " << a.sampling.seed << "), " << gallery.shown.size() << " shown\n  thumbnails " << a.sampling.size << "x" << a.sampling.size
            << " at " << a.sampling.slices_per_voxel << " samples/voxel: " << gallery.render_ms / 1000.0 << " s (first "
            << gallery.setup_ms / 1000.0 << " s with gradients and shaders), clusters and layout "
            << gallery.cluster_ms / 1000.0 << " s\n  shown samples:";
  for (const std::size_t i : gallery.shown) std::cout << " " << i;
  std::cout << "\nwrote " << a.output << " (" << picture.width << "x" << picture.height << ")\n";
  if (!a.json.empty())
    std::cout << "wrote " << a.json << " (an array of " << gallery.shown.size() << " presets) and "
              << single_preset_path(a.json, 0).string() << " .. " << single_preset_path(a.json, gallery.shown.size() - 1).string()
              << " (one preset each, for tfwb render --preset)\n";
}

}  // namespace

void add_gallery_command(CLI::App& app) {
  auto* cmd = app.add_subcommand("gallery", "A design gallery (Marks et al. 1997): TFs sampled around a preset, the "
                                            "most different shown as thumbnails laid out by similarity");
  auto args = std::make_shared<GalleryArgs>();
  args->volume.add_to(*cmd);
  cmd->add_option("-o,--output", args->output, "Gallery picture to write (PNG)")->required();
  cmd->add_option("--json", args->json,
                  "Also write the shown TFs: this file as a JSON array of presets, and each alone as NAME_<index>.json "
                  "beside it (the index is the picture's label)");
  cmd->add_option("--from", args->from, "The tfwb preset to start from (default: the TF tfwb suggest proposes for the volume, else the default TF)");
  args->sampling.add_to(*cmd);
  cmd->callback([args] { run_gallery(*args); });
}

}  // namespace tfwb::app
