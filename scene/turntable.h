#pragma once
// Turntables: frames of one scene with the camera's azimuth advanced by 360/N degrees a frame
// around the world's up axis (+z, render/camera.h), everything else as the frame settings say,
// written as one PNG per frame (a printf pattern such as frames_%03d.png) or as one video (.avi,
// .mp4, .mkv through OpenCV's VideoWriter). All of a turntable's files or none: frames are staged
// beside their names and renamed at the end (classify/io/output_batch.h), a video is written to a
// temporary beside it and renamed at the end. `tfwb render --turntable` and the workbench share it.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "render/camera.h"
#include "render/frame_settings.h"
#include "render/image/image.h"
#include "render/image/image_io.h"

namespace tfwb {

// The camera of frame `index` of `count`: `start` with its azimuth advanced by 360 index / count
// degrees. An axis view first becomes the orbit camera looking the same way (+x: azimuth 180,
// elevation 0; -x: 0, 0; +y: 270, 0; -y: 90, 0; +z: 0, -90; -z: 0, 90), which frames the bounding
// sphere as every orbit does; a view along the up axis then turns the image in place.
CameraSpec turntable_camera(const CameraSpec& start, int index, int count);

struct TurntableOutput {
  std::string path;   // the frames' pattern, or the video's file
  bool video = false;
  std::string codec;  // a video's FourCC
};

// The FourCC a video of `path`'s extension is written with: MJPG for .avi (Motion JPEG), avc1 for
// .mp4 and .mkv (H.264); empty for any other extension.
std::string default_video_codec(const std::string& path);

// What `path` names: a video when it ends in .avi, .mp4 or .mkv (codec: `codec`, or the
// extension's), else a pattern of PNG frames with exactly one integer conversion (%d or %i with
// optional flags - + space # 0 and a width of at most two digits; %% is a literal %). Throws
// Error(path, option, ...) for a pattern without a conversion, with two, with another conversion,
// or not ending in .png; and for a codec that is not four characters.
TurntableOutput parse_turntable_output(const std::string& path, const std::string& codec, const std::string& option);
// The file of frame `index`: the pattern printed with it.
std::string turntable_frame_path(const TurntableOutput& output, int index);

struct TurntableOptions {
  int frames = 36;
  double fps = 25.0;  // videos
  PngDepth bit_depth = PngDepth::Bits8;  // frames; videos are 8-bit
  Rgbf background{};  // the frames are composited over it
  std::string option = "-o";  // what named the output, for errors
};

class Turntable {
 public:
  // Checks the options and every file the turntable will write (classify/io/byte_io.h
  // check_output_paths), and opens a video's writer on its temporary. Throws Error naming the
  // file: a count below 1, an fps outside (0, 1000], 16-bit video, an output that cannot be
  // written, a video writer that OpenCV cannot open with the codec.
  Turntable(const FrameSettings& settings, TurntableOutput output, TurntableOptions options);
  ~Turntable();  // unfinished: every temporary is removed, no destination is touched
  Turntable(const Turntable&) = delete;
  Turntable& operator=(const Turntable&) = delete;

  int frame_count() const { return options_.frames; }
  int frames_done() const { return done_; }
  bool done() const { return done_ == options_.frames; }
  const TurntableOutput& output() const { return output_; }
  // The settings of the next frame: the start's with turntable_camera's camera.
  FrameSettings next_settings() const;
  // Writes the next frame (premultiplied RGBA of the settings' size) composited over the
  // background; after the last one, renames every file into place. Throws Error naming the file.
  void add_frame(const RgbaImage& image);
  // One line for reports: "frames_000.png .. frames_035.png (36 frames)", "movie.avi (36 frames,
  // MJPG, 25 fps)".
  std::string summary() const;

 private:
  struct Files;
  FrameSettings start_;
  TurntableOutput output_;
  TurntableOptions options_;
  int done_ = 0;
  std::unique_ptr<Files> files_;
};

// Draws every frame left with `draw` (frame settings to premultiplied RGBA) and writes it;
// `progress(done, count)` after each frame.
void render_turntable(Turntable& turntable, const std::function<RgbaImage(const FrameSettings&)>& draw,
                      const std::function<void(int, int)>& progress = {});

}  // namespace tfwb
