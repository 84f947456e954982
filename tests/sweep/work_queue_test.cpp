// The queue of run indices: order, closing, waiting workers, and every index taken exactly once
// by several threads.

#include "sweep/work_queue.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

namespace boidloop::sweep {
namespace {

TEST(WorkQueue, FirstInFirstOut) {
  WorkQueue q;
  q.push(3);
  q.push(1);
  EXPECT_EQ(q.size(), 2u);
  EXPECT_EQ(q.try_take(), 3);
  EXPECT_EQ(q.take(), 1);
  EXPECT_EQ(q.try_take(), std::nullopt);
}

TEST(WorkQueue, ClosedAndEmptyGivesNothing) {
  WorkQueue q;
  q.push(7);
  q.close();
  EXPECT_EQ(q.take(), 7);  // what is in it is still handed out
  EXPECT_EQ(q.take(), std::nullopt);
}

TEST(WorkQueue, CancelDropsWhatIsQueued) {
  WorkQueue q;
  q.push(1);
  q.push(2);
  q.cancel();
  EXPECT_EQ(q.size(), 0u);
  EXPECT_EQ(q.take(), std::nullopt);
}

TEST(WorkQueue, WaitingWorkerGetsALaterPushOrTheClose) {
  WorkQueue q;
  std::optional<int> got = -1, after = -1;
  std::thread worker([&] {
    got = q.take();
    after = q.take();
  });
  while (q.waiting() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(q.waiting(), 1);
  q.push(5);
  while (q.waiting() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  q.close();
  worker.join();
  EXPECT_EQ(got, 5);
  EXPECT_EQ(after, std::nullopt);
  EXPECT_EQ(q.waiting(), 0);
}

TEST(WorkQueue, EveryIndexTakenOnceByManyThreads) {
  WorkQueue q;
  std::mutex m;
  std::vector<int> seen(1000, 0);
  std::vector<std::thread> workers;
  for (int t = 0; t < 4; ++t)
    workers.emplace_back([&] {
      while (const auto i = q.take()) {
        const std::lock_guard lock(m);
        ++seen[*i];
      }
    });
  for (int i = 0; i < 1000; ++i) q.push(i);
  q.close();
  for (auto& w : workers) w.join();
  for (int i = 0; i < 1000; ++i) EXPECT_EQ(seen[i], 1) << i;
}

}  // namespace
}  // namespace boidloop::sweep
