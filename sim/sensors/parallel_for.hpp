// A tiny fixed thread pool for data-parallel loops: ParallelFor(n, fn) splits [0, n) into one
// contiguous chunk per thread (the caller runs the first), so results never depend on timing.
#pragma once

#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace bipednav::sim {

class ParallelFor {
 public:
  /// num_threads <= 0 means std::thread::hardware_concurrency().
  explicit ParallelFor(int num_threads);
  ~ParallelFor();
  ParallelFor(const ParallelFor&) = delete;
  ParallelFor& operator=(const ParallelFor&) = delete;

  int num_threads() const { return static_cast<int>(workers_.size()) + 1; }
  /// Calls fn(begin, end) on disjoint chunks covering [0, n); returns when all are done.
  void Run(int n, const std::function<void(int, int)>& fn);

 private:
  void WorkerLoop(int worker_index);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_cv_;
  std::condition_variable done_cv_;
  const std::function<void(int, int)>* job_ = nullptr;
  int job_size_ = 0;
  long generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
};

}  // namespace bipednav::sim
