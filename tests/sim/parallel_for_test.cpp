// ParallelFor covers every index exactly once, for any size and thread count, including loops
// run back to back (a late worker must not take blocks of a finished loop).
#include <gtest/gtest.h>

#include <atomic>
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

}  // namespace
}  // namespace bipednav::sim
