#include "sim/sensors/parallel_for.hpp"

#include <algorithm>

namespace bipednav::sim {
namespace {
void Chunk(int n, int parts, int index, int& begin, int& end) {
  begin = static_cast<int>(static_cast<long>(n) * index / parts);
  end = static_cast<int>(static_cast<long>(n) * (index + 1) / parts);
}
}  // namespace

ParallelFor::ParallelFor(int num_threads) {
  if (num_threads <= 0) num_threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (int i = 1; i < num_threads; ++i) workers_.emplace_back([this, i] { WorkerLoop(i); });
}

ParallelFor::~ParallelFor() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_cv_.notify_all();
  for (auto& w : workers_) w.join();
}

void ParallelFor::Run(int n, const std::function<void(int, int)>& fn) {
  const int parts = num_threads();
  if (parts == 1 || n < 64) {
    fn(0, n);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &fn;
    job_size_ = n;
    pending_ = parts - 1;
    ++generation_;
  }
  start_cv_.notify_all();
  int begin = 0, end = 0;
  Chunk(n, parts, 0, begin, end);
  fn(begin, end);
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait(lock, [this] { return pending_ == 0; });
  job_ = nullptr;
}

void ParallelFor::WorkerLoop(int worker_index) {
  long seen = 0;
  for (;;) {
    const std::function<void(int, int)>* job = nullptr;
    int n = 0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_cv_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
      n = job_size_;
    }
    int begin = 0, end = 0;
    Chunk(n, num_threads(), worker_index, begin, end);
    (*job)(begin, end);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      --pending_;
    }
    done_cv_.notify_one();
  }
}

}  // namespace bipednav::sim
