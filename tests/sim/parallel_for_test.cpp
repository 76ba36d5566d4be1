// ParallelFor covers every index exactly once, for any size and thread count, including loops
// run back to back (a late worker must not take blocks of a finished loop); RunTasks runs every
// task exactly once and returns only when all are done, also mixed with loops on the same pool;
// loops that come while the workers poll and loops that come after they went to sleep (longer
// pauses than the polling budget) are all covered, and a pool is destroyed in either state.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <thread>
#include <vector>

#include "nav/common/parallel_for.hpp"

namespace bipednav::sim {
namespace {

TEST(ParallelForTest, EveryIndexExactlyOnce) {
  for (int threads : {1, 2, 3, 5}) {
    ParallelFor pool(threads);
    for (int n : {0, 1, 63, 64, 65, 100, 1000, 4097}) {
      for (int repeat = 0; repeat < 20; ++repeat) {
        std::vector<std::atomic<int>> hits(static_cast<std::size_t>(n));
        pool.Run(n, [&](int begin, int end) {
          ASSERT_LE(0, begin);
          ASSERT_LE(begin, end);
          ASSERT_LE(end, n);
          for (int i = begin; i < end; ++i) hits[i].fetch_add(1);
        });
        for (int i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << "threads " << threads << " n " << n << " i " << i;
      }
    }
  }
}

TEST(ParallelForTest, RunTasksRunsEveryTaskOnceAndWaitsForAll) {
  for (int threads : {1, 2, 3}) {
    ParallelFor pool(threads);
    for (int n : {0, 1, 2, 3, 4, 7}) {
      for (int repeat = 0; repeat < 50; ++repeat) {
        std::vector<std::atomic<int>> hits(static_cast<std::size_t>(n));
        std::vector<std::function<void()>> tasks;
        for (int i = 0; i < n; ++i) {
          tasks.push_back([&hits, i] {
            // Uneven work, so the tasks finish out of order.
            volatile double x = 0.0;
            for (int k = 0; k < 2000 * (i % 3); ++k) x = x + 1.0;
            hits[static_cast<std::size_t>(i)].fetch_add(1);
          });
        }
        pool.RunTasks(tasks);
        for (int i = 0; i < n; ++i) ASSERT_EQ(hits[i].load(), 1) << "threads " << threads << " n " << n << " i " << i;
        std::atomic<int> covered{0};
        pool.Run(100, [&](int begin, int end) { covered.fetch_add(end - begin); });
        ASSERT_EQ(covered.load(), 100);
      }
    }
  }
}

TEST(ParallelForTest, LoopsWhileWorkersPollAndAfterTheySleep) {
  for (int threads : {2, 3}) {
    for (int pause_us : {0, 50, 400}) {  // within, near and beyond the polling budget (200 us)
      ParallelFor pool(threads);
      for (int repeat = 0; repeat < 30; ++repeat) {
        std::atomic<int> covered{0};
        pool.Run(1000, [&](int begin, int end) { covered.fetch_add(end - begin); });
        ASSERT_EQ(covered.load(), 1000) << "threads " << threads << " pause " << pause_us;
        if (pause_us > 0) std::this_thread::sleep_for(std::chrono::microseconds(pause_us));
      }
    }  // destroyed right after a loop: its workers are polling
    ParallelFor sleeping(threads);
    std::this_thread::sleep_for(std::chrono::milliseconds(2));  // destroyed with its workers asleep
  }
}

}  // namespace
}  // namespace bipednav::sim
