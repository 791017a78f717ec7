#pragma once
// A progress line on stderr for work that takes longer than about a second. Quiet work stays
// quiet: nothing is printed when the stage finishes within the first second.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace tfwb {

class ProgressLine {
 public:
  explicit ProgressLine(std::string stage);
  ~ProgressLine();
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

  // Fraction done in [0, 1]; without calls the line shows elapsed time only.
  void set_fraction(double fraction) { fraction_ = fraction; }
  std::function<void(double)> callback() {
    return [this](double f) { set_fraction(f); };
  }
  // While recording is on, every stage that ends is kept, shown or not (its name and seconds, in
  // the order they end; a stage begun inside another is listed too, and its time is in both):
  // `tfwb render --timings` lists them.
  static void record_stages(bool on);
  static std::vector<std::pair<std::string, double>> recorded_stages();
  static double recorded_seconds();  // the recorded stages' seconds in all
  static std::string recorded_stages_text();  // " NAME SECONDS s;" for each

  // Words after the bar, such as "frame 7 of 36".
  void set_detail(std::string detail) {
    std::lock_guard lock(mutex_);
    detail_ = std::move(detail);
  }

 private:
  void run();
  void draw(bool final_line);

  std::string stage_;
  std::string detail_;  // guarded by mutex_
  std::chrono::steady_clock::time_point start_;
  std::atomic<double> fraction_{-1.0};
  bool done_ = false;
  bool shown_ = false;
  bool tty_ = false;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::thread thread_;
};

}  // namespace tfwb
