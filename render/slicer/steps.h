#pragma once
// Work done in steps: a coroutine that suspends after each piece of work (`co_yield Step{}`), so
// that a view can spread slow GL work over UI frames and stay responsive. Resumed to its end at
// once, it issues the same calls as a plain function would. Between steps other GL code may run:
// a coroutine that relies on GL state sets it again after each suspension.
// render/slicer/frame_steps.h (frames, a slice per step) and render/slicer/upload_steps.h
// (textures, a slab per step) are its two kinds.
#include <coroutine>
#include <exception>
#include <utility>

namespace tfwb {

template <class Step>
class Steps {
 public:
  struct promise_type {
    std::exception_ptr error;
    Steps get_return_object() { return Steps(std::coroutine_handle<promise_type>::from_promise(*this)); }
    std::suspend_always initial_suspend() noexcept { return {}; }  // nothing is done before the first resume()
    std::suspend_always final_suspend() noexcept { return {}; }
    std::suspend_always yield_value(Step) noexcept { return {}; }
    void return_void() noexcept {}
    void unhandled_exception() noexcept { error = std::current_exception(); }
  };

  Steps() = default;
  Steps(Steps&& other) noexcept : handle_(std::exchange(other.handle_, {})) {}
  Steps& operator=(Steps&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, {});
    }
    return *this;
  }
  Steps(const Steps&) = delete;
  Steps& operator=(const Steps&) = delete;
  ~Steps() { reset(); }

  bool done() const { return !handle_ || handle_.done(); }
  // Goes on to the next step's end (or the work's); rethrows what the coroutine threw, after
  // which it is done. Returns done().
  bool resume() {
    if (done()) return true;
    handle_.resume();
    if (std::exception_ptr error = std::exchange(handle_.promise().error, nullptr)) {
      reset();
      std::rethrow_exception(error);
    }
    return done();
  }
  // Goes on to the end.
  void finish() {
    while (!resume()) {
    }
  }
  // Drops the work where it is (the coroutine's state goes with it).
  void reset() {
    if (handle_) handle_.destroy();
    handle_ = {};
  }

 private:
  explicit Steps(std::coroutine_handle<promise_type> handle) : handle_(handle) {}
  std::coroutine_handle<promise_type> handle_;
};

}  // namespace tfwb
