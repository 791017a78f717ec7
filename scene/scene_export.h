#pragma once
// `tfwb render --export-scene DIR`: what another renderer needs to draw the image tfwb's CPU
// reference draws (same field, TF, camera, size and shading), and `--reference-from DIR`, which
// measures a frame against that exported reference instead of integrating it again. The files
// (docs/formats.md, "Scene export"):
//   field.nrrd           the ScalarField s in [0, 1] as float32, its spacing, and as space origin
//                        the first voxel centre in tfwb's world space (the box centred at 0)
//   tf.json              the 1D TF table's nodes (s, r, g, b non-associated, alpha for l0), l0_mm
//   camera.json          projection, position, focal point, view up, parallel scale or view
//                        angle, size, box, shading, mode, and a fingerprint of the scene
//   reference.pfm        the reference's premultiplied RGB (rows bottom to top, as PFM)
//   reference_alpha.pfm  its alpha (grey PFM)
#include <filesystem>
#include <string>

#include "render/frame_settings.h"
#include "render/image/image.h"
#include "render/slicer/scene_data.h"

namespace tfwb {

// Throws tfwb::Error naming `option` unless the scene is one the peers can draw: a 1D TF,
// emission-absorption (post, preint or preclass, whose reference is the same integral), no
// volumetric lighting, the key light alone (no extra lights or reflection map), and box axes that are no mirror (the field goes out in its index frame,
// the camera carried into it). Call it before the reference is integrated.
void check_exportable(const SceneData& scene, const FrameSettings& settings, const std::string& option);

// Writes the five files into `dir`: all of them into a new folder beside it, which then takes
// the place of `dir` (an old export there is replaced whole; on failure it is left as it was).
// Throws tfwb::Error naming the folder.
void export_scene(const std::filesystem::path& dir, const SceneData& scene, const FrameSettings& settings,
                  const RgbaImage& reference, double reference_step_voxels);

// The reference an export in `dir` holds, as RGBA. Throws tfwb::Error when the files are
// missing or unreadable, or when they were made for another scene (field, TF, camera, size,
// shading or reference step differ from these).
RgbaImage load_exported_reference(const std::filesystem::path& dir, const SceneData& scene,
                                  const FrameSettings& settings, double reference_step_voxels);

}  // namespace tfwb
