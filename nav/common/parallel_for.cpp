#include "nav/common/parallel_for.hpp"

#include <algorithm>
#include <chrono>

namespace bipednav {

template <typename Ready>
bool ParallelFor::SpinUntil(const Ready& ready) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::microseconds(kSpinMicroseconds);
  for (;;) {
    for (int i = 0; i < 64; ++i) {
      if (ready()) return true;
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    }
    if (std::chrono::steady_clock::now() >= deadline) return ready();
    std::this_thread::yield();  // a loaded machine's other threads go first
  }
}

int ParallelFor::ThreadCount(int requested) {
  return requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

ParallelFor::ParallelFor(int num_threads) {
  num_threads = ThreadCount(num_threads);
  for (int i = 1; i < num_threads; ++i) workers_.emplace_back([this] { WorkerLoop(); });
}

ParallelFor::~ParallelFor() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_cv_.notify_all();
  for (auto& w : workers_) w.join();
}

void ParallelFor::Work(Job& job) {
  for (;;) {
    const int b = job.next.fetch_add(1);
    if (b >= job.blocks) return;
    (*job.fn)(b * job.block, std::min(job.n, (b + 1) * job.block));
    if (job.done.fetch_add(1) + 1 == job.blocks) {
      std::lock_guard<std::mutex> lock(mutex_);
      done_cv_.notify_all();
    }
  }
}

void ParallelFor::Run(int n, const std::function<void(int, int)>& fn, int min_size) {
  if (num_threads() == 1 || n < std::max(2, min_size)) {
    fn(0, n);
    return;
  }
  Start(n, std::max(1, n / (4 * num_threads())), fn);
}

void ParallelFor::RunTasks(const std::vector<std::function<void()>>& tasks) {
  const int n = static_cast<int>(tasks.size());
  const std::function<void(int, int)> run = [&tasks](int begin, int end) {
    for (int i = begin; i < end; ++i) tasks[static_cast<std::size_t>(i)]();
  };
  if (num_threads() == 1 || n < 2) {
    run(0, n);
    return;
  }
  Start(n, 1, run);
}

void ParallelFor::Start(int n, int block, const std::function<void(int, int)>& fn) {
  auto job = std::make_shared<Job>();
  job->fn = &fn;
  job->n = n;
  job->block = block;
  job->blocks = (n + job->block - 1) / job->block;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = job;
    ++generation_;
  }
  start_cv_.notify_all();
  Work(*job);
  const auto all_done = [&] { return job->done.load() == job->blocks; };
  SpinUntil(all_done);
  std::unique_lock<std::mutex> lock(mutex_);
  done_cv_.wait(lock, all_done);
  job_.reset();
}

void ParallelFor::WorkerLoop() {
  long seen = 0;
  for (;;) {
    std::shared_ptr<Job> job;
    SpinUntil([&] { return stop_.load() || generation_.load() != seen; });
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_cv_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
    }
    if (job) Work(*job);  // a job already finished has no block left to take
  }
}

}  // namespace bipednav
