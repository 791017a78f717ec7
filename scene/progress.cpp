#include "scene/progress.h"

#include <unistd.h>

#include <cstdio>
#include <sstream>

namespace tfwb {
namespace {

struct StageRecord {
  std::mutex mutex;
  bool on = false;
  std::vector<std::pair<std::string, double>> stages;
};

StageRecord& stage_record() {
  static StageRecord record;
  return record;
}

}  // namespace

void ProgressLine::record_stages(bool on) {
  StageRecord& r = stage_record();
  std::lock_guard lock(r.mutex);
  r.on = on;
  r.stages.clear();
}

std::vector<std::pair<std::string, double>> ProgressLine::recorded_stages() {
  StageRecord& r = stage_record();
  std::lock_guard lock(r.mutex);
  return r.stages;
}

double ProgressLine::recorded_seconds() {
  double sum = 0.0;
  for (const auto& stage : recorded_stages()) sum += stage.second;
  return sum;
}

std::string ProgressLine::recorded_stages_text() {
  std::ostringstream text;
  for (const auto& [stage, seconds] : recorded_stages()) text << " " << stage << " " << seconds << " s;";
  return text.str();
}

ProgressLine::ProgressLine(std::string stage)
    : stage_(std::move(stage)), start_(std::chrono::steady_clock::now()), tty_(isatty(STDERR_FILENO) != 0) {
  thread_ = std::thread([this] { run(); });
}

ProgressLine::~ProgressLine() {
  {
    std::lock_guard lock(mutex_);
    done_ = true;
  }
  wake_.notify_all();
  thread_.join();
  if (shown_) draw(true);
  StageRecord& r = stage_record();
  std::lock_guard lock(r.mutex);
  if (r.on) r.stages.emplace_back(stage_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count());
}

void ProgressLine::run() {
  std::unique_lock lock(mutex_);
  if (wake_.wait_for(lock, std::chrono::seconds(1), [this] { return done_; })) return;
  shown_ = true;
  if (!tty_) {
    std::fprintf(stderr, "%s ...\n", stage_.c_str());
    return;
  }
  while (!wake_.wait_for(lock, std::chrono::milliseconds(200), [this] { return done_; })) draw(false);
}

void ProgressLine::draw(bool final_line) {
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (final_line) {
    std::fprintf(stderr, "%s%s: %.1f s\n", tty_ ? "\r\033[K" : "", stage_.c_str(), seconds);
    return;
  }
  const double f = fraction_;
  if (f >= 0.0) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(f * kWidth + 0.5);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, ' ');
    std::fprintf(stderr, "\r\033[K%s [%s] %3.0f%% %.1f s%s%s", stage_.c_str(), bar.c_str(), f * 100.0, seconds,
                 detail_.empty() ? "" : ", ", detail_.c_str());
  } else {
    std::fprintf(stderr, "\r\033[K%s ... %.1f s", stage_.c_str(), seconds);
  }
  std::fflush(stderr);
}

}  // namespace tfwb
