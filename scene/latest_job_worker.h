#pragma once
// One worker thread for derived data that takes seconds to build (DocumentScene's background
// tables), so that the thread that asked for it stays responsive. It runs the latest job only:
// a job submitted while another runs asks the running one to stop (its stop_token) and replaces
// any job still waiting, so the newest inputs are built next and stale ones never queue up. Only
// the latest job's result can be taken; the result of a job that was superseded or stopped is
// dropped. Destruction asks the running job to stop and joins the thread.
//
// Jobs must not touch what the submitting thread may change or destroy: they get copies of their
// inputs. submit, take and wait_idle are called from one thread (the owner's).
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <stop_token>
#include <thread>
#include <utility>

namespace tfwb {

template <class Result>
class LatestJobWorker {
 public:
  // Returns its result, or nullopt when it stopped early; may throw (take() rethrows).
  using Job = std::function<std::optional<Result>(std::stop_token)>;

  LatestJobWorker() : thread_([this](std::stop_token stop) { run(stop); }) {}
  LatestJobWorker(const LatestJobWorker&) = delete;
  LatestJobWorker& operator=(const LatestJobWorker&) = delete;
  // thread_ is the last member: it is stopped and joined before the rest goes.
  ~LatestJobWorker() = default;

  // Runs `job` as soon as the worker is free; an older job still waiting is dropped, a running
  // one is asked to stop, and no older result can be taken any more.
  void submit(Job job) {
    std::lock_guard lock(mutex_);
    supersede();
    waiting_ = std::move(job);
    wake_.notify_all();
  }

  // Drops a waiting job and asks a running one to stop: no result is left to take.
  void cancel() {
    std::lock_guard lock(mutex_);
    supersede();
  }

  // The latest job's result once it finished, handed over once (what it threw is rethrown).
  std::optional<Result> take() {
    std::lock_guard lock(mutex_);
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    return std::exchange(finished_, std::nullopt);
  }

  // Blocks until no job runs or waits: the latest job's result (if any) can be taken then.
  void wait_idle() {
    std::unique_lock lock(mutex_);
    idle_.wait(lock, [&] { return !waiting_ && !running_; });
  }

  // Jobs started so far (for tests: superseded waiting jobs never start).
  std::uint64_t started() const {
    std::lock_guard lock(mutex_);
    return started_;
  }

 private:
  // Under the lock: what was submitted before is stale from now on.
  void supersede() {
    ++submitted_;
    waiting_ = nullptr;
    finished_.reset();
    error_ = nullptr;
    if (running_) running_stop_.request_stop();
  }

  struct Outcome {
    std::optional<Result> result;
    std::exception_ptr error;
  };
  // The job's result or what it threw, returned together: GCC 12 (-O1, -O2) kept a loop's
  // optional engaged from the iteration before when it was assigned inside a try that threw.
  static Outcome run_job(Job& job, std::stop_token stop) {
    try {
      return {job(std::move(stop)), nullptr};
    } catch (...) {
      return {std::nullopt, std::current_exception()};
    }
  }

  void run(std::stop_token thread_stop) {
    std::unique_lock lock(mutex_);
    for (;;) {
      wake_.wait(lock, thread_stop, [&] { return static_cast<bool>(waiting_); });
      if (thread_stop.stop_requested()) return;
      Job job = std::move(waiting_);
      waiting_ = nullptr;
      const std::uint64_t ticket = submitted_;
      running_stop_ = std::stop_source();
      std::stop_source stop = running_stop_;  // shares the stop state
      running_ = true;
      ++started_;
      lock.unlock();

      Outcome outcome;
      {
        // The worker's own stop (destruction) stops the job too.
        std::stop_callback forward(thread_stop, [stop]() mutable { stop.request_stop(); });
        outcome = run_job(job, stop.get_token());
        job = nullptr;  // its copies of the inputs go here, not under the lock
      }

      lock.lock();
      running_ = false;
      if (ticket == submitted_ && !stop.stop_requested()) {
        finished_ = std::move(outcome.result);
        error_ = outcome.error;
      }
      idle_.notify_all();
    }
  }

  mutable std::mutex mutex_;
  std::condition_variable_any wake_;  // a job waits (or the worker is stopped)
  std::condition_variable idle_;      // a job ended
  Job waiting_;
  bool running_ = false;
  std::stop_source running_stop_;
  std::uint64_t submitted_ = 0, started_ = 0;
  std::optional<Result> finished_;
  std::exception_ptr error_;
  std::jthread thread_;
};

}  // namespace tfwb
