// BackgroundTask (nav/common/background_task.hpp): without a thread a task runs on the caller
// before Start returns; with one it runs on another thread, Start returns before it is done (the
// task waits for a signal the caller gives after Start), Wait returns only after it has run, an
// exception comes back once through Wait, tasks run one at a time in order, and the destructor
// waits for a task still in flight.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "nav/common/background_task.hpp"

namespace bipednav {
namespace {

TEST(BackgroundTaskTest, WithoutAThreadTheTaskRunsOnTheCallerAtOnce) {
  BackgroundTask task(false);
  EXPECT_FALSE(task.threaded());
  std::thread::id ran_on;
  task.Start([&] { ran_on = std::this_thread::get_id(); });
  EXPECT_EQ(ran_on, std::this_thread::get_id());  // before Start returned
  task.Wait();
}

TEST(BackgroundTaskTest, WithAThreadTheTaskRunsElsewhereAndWaitWaitsForIt) {
  BackgroundTask task(true);
  EXPECT_TRUE(task.threaded());
  std::atomic<bool> go{false}, done{false};
  std::thread::id ran_on;
  task.Start([&] {
    while (!go.load()) std::this_thread::yield();  // cannot finish before Start has returned
    ran_on = std::this_thread::get_id();
    done = true;
  });
  EXPECT_FALSE(done.load());
  go = true;
  task.Wait();
  EXPECT_TRUE(done.load());
  EXPECT_NE(ran_on, std::this_thread::get_id());
}

TEST(BackgroundTaskTest, AnExceptionComesBackOnceThroughWait) {
  for (bool threaded : {false, true}) {
    BackgroundTask task(threaded);
    task.Start([] { throw std::runtime_error("match failed"); });
    EXPECT_THROW(
        {
          try {
            task.Wait();
          } catch (const std::runtime_error& e) {
            EXPECT_STREQ(e.what(), "match failed");
            throw;
          }
        },
        std::runtime_error);
    EXPECT_NO_THROW(task.Wait());  // reported once
    int value = 0;
    task.Start([&] { value = 7; });  // the task still works afterwards
    task.Wait();
    EXPECT_EQ(value, 7);
  }
}

TEST(BackgroundTaskTest, TasksRunOneAtATimeInOrder) {
  BackgroundTask task(true);
  std::vector<int> order;
  std::atomic<int> running{0};
  for (int i = 0; i < 200; ++i) {
    task.Start([&, i] {
      EXPECT_EQ(running.fetch_add(1), 0);
      order.push_back(i);
      running.fetch_sub(1);
    });
    if (i % 3 == 0) task.Wait();  // Start also waits for the task before it
  }
  task.Wait();
  ASSERT_EQ(order.size(), 200u);
  for (int i = 0; i < 200; ++i) EXPECT_EQ(order[static_cast<std::size_t>(i)], i);
}

TEST(BackgroundTaskTest, TheDestructorWaitsForATaskInFlight) {
  std::atomic<bool> done{false};
  {
    BackgroundTask task(true);
    task.Start([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      done = true;
    });
  }
  EXPECT_TRUE(done.load());
}

}  // namespace
}  // namespace bipednav
