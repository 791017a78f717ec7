// Turntables (turntable.h): the cameras, the output's pattern or video, and the files written
// together at the end.
#include "scene/turntable.h"

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <random>
#include <sstream>
#include <string_view>
#include <system_error>

#include "classify/error.h"
#include "classify/io/byte_io.h"
#include "classify/io/output_batch.h"

namespace tfwb {
namespace {

namespace fs = std::filesystem;

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Checks the pattern's conversions: exactly one %d or %i with flags and a width of at most two digits.
void check_pattern(const std::string& path, const std::string& option) {
  int conversions = 0;
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i] != '%') continue;
    if (i + 1 < path.size() && path[i + 1] == '%') {
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    while (j < path.size() && std::string_view("-+ #0").find(path[j]) != std::string_view::npos) ++j;
    const std::size_t width_at = j;
    while (j < path.size() && std::isdigit(static_cast<unsigned char>(path[j]))) ++j;
    if (j == path.size() || (path[j] != 'd' && path[j] != 'i') || j - width_at > 2)
      throw Error(path, option,
                  "the pattern's conversion '" + path.substr(i, std::min(j + 1, path.size()) - i) +
                      "' is not an integer one: use %d or %i with optional flags and a width of at most two digits "
                      "(frames_%03d.png), and %% for a literal %");
    ++conversions;
    i = j;
  }
  if (conversions != 1)
    throw Error(path, option,
                conversions == 0
                    ? "names no frame number: use one %d conversion (frames_%03d.png) for PNG frames, or a file ending in "
                      ".avi, .mp4 or .mkv for a video"
                    : "has " + std::to_string(conversions) + " conversions; a frame pattern has exactly one (%d, %03d, ...)");
  if (lower_extension(path) != ".png")
    throw Error(path, option, "frames are written as PNG: the pattern must end in .png (or name a .avi, .mp4 or .mkv video)");
}

// ".NAME.tmpN.EXT" beside `path`: the extension kept, since the writer picks its container by it.
fs::path video_temporary(const fs::path& path) {
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  std::random_device rd;
  std::string name(".");
  name.append(path.stem().string()).append(".tmp").append(std::to_string(rd())).append(path.extension().string());
  return folder / name;
}

cv::Mat bgr8(const RgbaImage& image) {
  cv::Mat m(image.height, image.width, CV_8UC3);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const float* p = image.pixel(x, y);
      auto* q = m.ptr<unsigned char>(y) + 3 * x;
      for (int c = 0; c < 3; ++c) q[2 - c] = static_cast<unsigned char>(std::lround(255.f * std::clamp(p[c], 0.f, 1.f)));
    }
  return m;
}

}  // namespace

CameraSpec turntable_camera(const CameraSpec& start, int index, int count) {
  CameraSpec c = start;
  if (c.axis) {
    // Looking along +-axis: the eye lies along -+axis (render/camera.h's orbit formula).
    const int axis = c.axis->axis, sign = c.axis->sign;
    c.azimuth_deg = axis == 0 ? (sign > 0 ? 180.0 : 0.0) : axis == 1 ? (sign > 0 ? 270.0 : 90.0) : 0.0;
    c.elevation_deg = axis == 2 ? -90.0 * sign : 0.0;
    c.axis.reset();
  }
  c.azimuth_deg += 360.0 * index / count;
  return c;
}

std::string default_video_codec(const std::string& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".avi") return "MJPG";
  if (ext == ".mp4" || ext == ".mkv") return "avc1";
  return {};
}

TurntableOutput parse_turntable_output(const std::string& path, const std::string& codec, const std::string& option) {
  TurntableOutput out;
  out.path = path;
  const std::string video_codec = default_video_codec(path);
  if (video_codec.empty()) {
    if (!codec.empty()) throw Error(path, "--codec", "--codec is for videos (.avi, .mp4, .mkv); frames are PNG");
    check_pattern(path, option);
    return out;
  }
  if (path.find('%') != std::string::npos)
    throw Error(path, option, "a video is one file: its name takes no % conversion");
  out.video = true;
  out.codec = codec.empty() ? video_codec : codec;
  if (out.codec.size() != 4) throw Error(path, "--codec", "--codec expects a FourCC of four characters (MJPG, avc1, mp4v), got '" + out.codec + "'");
  return out;
}

std::string turntable_frame_path(const TurntableOutput& output, int index) {
  if (output.video) return output.path;
  const int n = std::snprintf(nullptr, 0, output.path.c_str(), index);
  std::string s(static_cast<std::size_t>(std::max(n, 0)) + 1, '\0');
  std::snprintf(s.data(), s.size(), output.path.c_str(), index);
  s.resize(static_cast<std::size_t>(std::max(n, 0)));
  return s;
}

struct Turntable::Files {
  OutputBatch frames;             // PNG frames, staged as they come
  std::optional<fs::path> video;  // the video's temporary while it is written
  cv::VideoWriter writer;
  ~Files() {
    writer.release();
    if (video) std::remove(video->c_str());
  }
};

Turntable::Turntable(const FrameSettings& settings, TurntableOutput output, TurntableOptions options)
    : start_(settings), output_(std::move(output)), options_(std::move(options)), files_(std::make_unique<Files>()) {
  const std::string& option = options_.option;
  if (options_.frames < 1)
    throw Error(output_.path, "--turntable", "--turntable needs at least 1 frame, got " + std::to_string(options_.frames));
  if (!(options_.fps > 0.0 && options_.fps <= 1000.0))
    throw Error(output_.path, "--fps", "--fps expects frames per second in (0, 1000], got " + (std::ostringstream() << options_.fps).str());
  if (output_.video && options_.bit_depth != PngDepth::Bits8)
    throw Error(output_.path, "--bit-depth", "videos are 8-bit; --bit-depth 16 is for PNG frames");
  if (output_.video) {
    check_output_paths({{option, output_.path}});
    files_->video = video_temporary(output_.path);
    const std::string& c = output_.codec;
    if (!files_->writer.open(files_->video->string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc(c[0], c[1], c[2], c[3]),
                             options_.fps, cv::Size(settings.width, settings.height)))
      throw Error(output_.path, option,
                  "OpenCV's FFmpeg writer cannot write a " + fs::path(output_.path).extension().string() +
                      " video with codec " + c + " (.avi: MJPG; .mp4, .mkv: avc1 or mp4v); nothing was written");
    return;
  }
  // Each frame's name on its own: frames of one pattern are different files by construction.
  for (int i = 0; i < options_.frames; ++i) check_output_paths({{option, turntable_frame_path(output_, i)}});
}

Turntable::~Turntable() = default;

FrameSettings Turntable::next_settings() const {
  FrameSettings s = start_;
  s.camera = turntable_camera(start_.camera, done_, options_.frames);
  return s;
}

void Turntable::add_frame(const RgbaImage& image) {
  if (done()) throw Error(output_.path, "", "the turntable has all its frames already");
  if (image.width != start_.width || image.height != start_.height)
    throw Error(output_.path, "", "a frame of " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                                      " for a turntable of " + std::to_string(start_.width) + "x" + std::to_string(start_.height));
  const RgbaImage shown = composite_over(image, options_.background);
  if (output_.video) {
    files_->writer.write(bgr8(shown));
  } else {
    files_->frames.stage_with(turntable_frame_path(output_, done_),
                              [&](const fs::path& p) { write_png(p, shown, options_.bit_depth); });
  }
  if (++done_ < options_.frames) return;
  if (!output_.video) {
    files_->frames.commit();
    return;
  }
  files_->writer.release();
  std::error_code ec;
  fs::rename(*files_->video, output_.path, ec);
  if (ec) throw Error(output_.path, "", "cannot replace the file: " + ec.message() + "; the video was not written");
  files_->video.reset();
}

std::string Turntable::summary() const {
  std::ostringstream s;
  if (output_.video) {
    s << output_.path << " (" << options_.frames << " frames, " << output_.codec << ", " << options_.fps << " fps)";
  } else {
    s << turntable_frame_path(output_, 0);
    if (options_.frames > 1) s << " .. " << turntable_frame_path(output_, options_.frames - 1);
    s << " (" << options_.frames << " frame" << (options_.frames > 1 ? "s" : "") << ")";
  }
  return s.str();
}

void render_turntable(Turntable& turntable, const std::function<RgbaImage(const FrameSettings&)>& draw,
                      const std::function<void(int, int)>& progress) {
  while (!turntable.done()) {
    turntable.add_frame(draw(turntable.next_settings()));
    if (progress) progress(turntable.frames_done(), turntable.frame_count());
  }
}

}  // namespace tfwb
