// A small fixed thread pool for data-parallel loops: Run(n, fn) covers [0, n) with fn(begin, end)
// calls on blocks of about n / (4 * threads) indices that the caller and the workers take in
// turn, so a worker that is slow to wake (a busy machine) only delays the blocks it took and the
// caller does the rest. Which thread runs a block depends on timing, so fn must compute every
// index independently of the others and of the block boundaries (write index i's result, draw
// index i's randomness from index i's own stream): then results never depend on timing or on
// the thread count. Small loops (n < min_size, default 64) run on the caller alone.
// RunTasks(tasks) is the same for task parallelism: each task runs once, whole, on the caller or
// a worker (the caller takes the first one, so list the longest first); tasks must not write what
// another reads, and the caller combines their results afterwards in a fixed order. Used by the
// sensor simulation (sim/sensors), LOAM (nav/odometry) and TEB's homotopy alternatives
// (nav/planning/teb); no MuJoCo, no logging. Not re-entrant: a task must not call its own pool.
// Waking: an idle worker, and a caller waiting for the last blocks, first poll for up to
// kSpinMicroseconds (yielding between polls, so a loaded machine's other threads go first)
// before sleeping on a condition variable. The loops come every few hundred microseconds (a 5 ms
// sim step has three or four) and are small (a LiDAR step is ~0.1 ms of rays), while a sleeping
// thread takes tens of microseconds to wake: without polling, sharing them gained nothing.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace bipednav {

class ParallelFor {
 public:
  /// num_threads <= 0 means std::thread::hardware_concurrency() (ThreadCount).
  explicit ParallelFor(int num_threads);
  /// The threads a pool of `requested` threads runs: requested, or every core when <= 0.
  static int ThreadCount(int requested);
  ~ParallelFor();
  ParallelFor(const ParallelFor&) = delete;
  ParallelFor& operator=(const ParallelFor&) = delete;

  int num_threads() const { return static_cast<int>(workers_.size()) + 1; }
  /// Calls fn(begin, end) on disjoint blocks covering [0, n); returns when all are done. Loops
  /// shorter than min_size run on the caller alone (per-index work too small to share).
  void Run(int n, const std::function<void(int, int)>& fn, int min_size = 64);
  /// Runs every task once (in parallel when there are two or more and threads to run them);
  /// returns when all are done.
  void RunTasks(const std::vector<std::function<void()>>& tasks);

 private:
  struct Job {
    const std::function<void(int, int)>* fn = nullptr;
    int n = 0, block = 1, blocks = 0;
    std::atomic<int> next{0};  // next block to take
    std::atomic<int> done{0};  // blocks finished
  };
  void Start(int n, int block, const std::function<void(int, int)>& fn);  // and wait
  void Work(Job& job);
  void WorkerLoop();
  /// Polls `ready` for up to kSpinMicroseconds; true as soon as it holds.
  template <typename Ready>
  static bool SpinUntil(const Ready& ready);
  static constexpr int kSpinMicroseconds = 200;

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_cv_;
  std::condition_variable done_cv_;
  std::shared_ptr<Job> job_;  // the current job; workers keep theirs alive while they look at it
  std::atomic<long> generation_{0};  // written under mutex_, polled without it
  std::atomic<bool> stop_{false};
};

}  // namespace bipednav
