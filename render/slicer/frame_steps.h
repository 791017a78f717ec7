#pragma once
// A frame drawn in steps: each compositor (render/slicer/compositor_*.h) is a coroutine that,
// when its frame is drawn in steps (SliceFrame::in_steps), suspends after each slice it has
// drawn (`co_yield SliceDrawn{}`), so that a view can draw a slow frame a few slices per UI
// frame and stay responsive. Drawn at once, it never suspends and issues the same GL calls as a
// plain function would. Between steps other GL code may run: a compositor sets its GL state
// again after each suspension.
#include <coroutine>
#include <exception>
#include <utility>

namespace tfwb {

struct SliceDrawn {};

class FrameSteps {
 public:
  struct promise_type {
    std::exception_ptr error;
    FrameSteps get_return_object() { return FrameSteps(std::coroutine_handle<promise_type>::from_promise(*this)); }
    std::suspend_always initial_suspend() noexcept { return {}; }  // nothing is drawn before the first resume()
    std::suspend_always final_suspend() noexcept { return {}; }
    std::suspend_always yield_value(SliceDrawn) noexcept { return {}; }
    void return_void() noexcept {}
    void unhandled_exception() noexcept { error = std::current_exception(); }
  };

  FrameSteps() = default;
  FrameSteps(FrameSteps&& other) noexcept : handle_(std::exchange(other.handle_, {})) {}
  FrameSteps& operator=(FrameSteps&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, {});
    }
    return *this;
  }
  FrameSteps(const FrameSteps&) = delete;
  FrameSteps& operator=(const FrameSteps&) = delete;
  ~FrameSteps() { reset(); }

  bool done() const { return !handle_ || handle_.done(); }
  // Draws on to the next slice's end (or the frame's); rethrows what the compositor threw, after
  // which the frame is done. Returns done().
  bool resume() {
    if (done()) return true;
    handle_.resume();
    if (std::exception_ptr error = std::exchange(handle_.promise().error, nullptr)) {
      reset();
      std::rethrow_exception(error);
    }
    return done();
  }
  // Drops the frame where it is (the coroutine's state goes with it).
  void reset() {
    if (handle_) handle_.destroy();
    handle_ = {};
  }

 private:
  explicit FrameSteps(std::coroutine_handle<promise_type> handle) : handle_(handle) {}
  std::coroutine_handle<promise_type> handle_;
};

}  // namespace tfwb
