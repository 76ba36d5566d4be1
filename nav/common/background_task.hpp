// One task at a time on a dedicated thread, for work that overlaps the caller's next steps and is
// collected at a fixed point (the localiser's LOAM match beside the next sweep's simulation).
// Start(fn) hands fn over and returns at once; Wait() blocks until fn has run and rethrows what
// it threw. Without a thread (use_thread = false) Start runs fn on the caller before returning.
// The caller reads what fn wrote only after Wait, and fn must not touch what the caller uses
// meanwhile: then results never depend on the thread, its timing or the machine's load.
// The destructor waits for a task in flight. No MuJoCo, no logging.
#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace bipednav {

class BackgroundTask {
 public:
  explicit BackgroundTask(bool use_thread);
  ~BackgroundTask();
  BackgroundTask(const BackgroundTask&) = delete;
  BackgroundTask& operator=(const BackgroundTask&) = delete;

  bool threaded() const { return thread_.joinable(); }
  /// Runs fn (on the thread, or now without one); waits first for a task still in flight.
  void Start(std::function<void()> fn);
  /// Returns once the last started task has run; rethrows its exception (once).
  void Wait();

 private:
  void Loop();

  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::function<void()> task_;  // set: handed over, not yet finished
  bool busy_ = false;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace bipednav
