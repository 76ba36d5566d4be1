#include "nav/common/background_task.hpp"

#include <utility>

namespace bipednav {

BackgroundTask::BackgroundTask(bool use_thread) {
  if (use_thread) thread_ = std::thread([this] { Loop(); });
}

BackgroundTask::~BackgroundTask() {
  {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [this] { return !busy_; });
    stop_ = true;
  }
  cv_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void BackgroundTask::Start(std::function<void()> fn) {
  if (!threaded()) {
    try {
      fn();
    } catch (...) {
      error_ = std::current_exception();
    }
    return;
  }
  {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [this] { return !busy_; });
    task_ = std::move(fn);
    busy_ = true;
  }
  cv_.notify_all();
}

void BackgroundTask::Wait() {
  std::exception_ptr error;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [this] { return !busy_; });
    error = std::exchange(error_, nullptr);
  }
  if (error) std::rethrow_exception(error);
}

void BackgroundTask::Loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    cv_.wait(lock, [this] { return stop_ || busy_; });
    if (busy_) {
      std::function<void()> fn = std::move(task_);
      lock.unlock();
      std::exception_ptr error;
      try {
        fn();
      } catch (...) {
        error = std::current_exception();
      }
      lock.lock();
      if (error) error_ = error;  // (kept until Wait reports it)
      busy_ = false;
      task_ = nullptr;
      cv_.notify_all();
    } else if (stop_) {
      return;
    }
  }
}

}  // namespace bipednav
