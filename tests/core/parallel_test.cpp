// The one thread pool (core/parallel.h): every item once, workers at once, errors passed on.

#include "uuvtrack/core/parallel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace uuvtrack {
namespace {

TEST(Parallel, ParallelForVisitsEveryItemOnceWhateverTheJobs) {
  for (int jobs : {0, 1, 2, 3, 8}) {
    for (std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{2}, std::size_t{97}}) {
      std::vector<std::atomic<int>> visits(count);
      parallel_for(count, jobs, [&](std::size_t i) { ++visits[i]; });
      for (std::size_t i = 0; i < count; ++i)
        EXPECT_EQ(visits[i].load(), 1) << "jobs " << jobs << " count " << count << " item " << i;
    }
  }
}

TEST(Parallel, ParallelForByWorkerTellsEachItemItsWorkerOneThreadEach) {
  for (int jobs : {1, 2, 3, 8}) {
    const std::size_t count = 200;
    const int workers = std::min(jobs, static_cast<int>(count));
    std::vector<int> worker_of(count, -1);
    std::vector<std::thread::id> thread_of(count);
    parallel_for_by_worker(count, jobs, [&](int w, std::size_t i) {
      worker_of[i] = w;
      thread_of[i] = std::this_thread::get_id();
      std::this_thread::yield();  // so that every worker takes some items
    });
    for (std::size_t i = 0; i < count; ++i) {
      ASSERT_GE(worker_of[i], 0) << "item " << i << " not run, jobs " << jobs;
      ASSERT_LT(worker_of[i], workers) << "jobs " << jobs;
      // One worker index, one thread: the items of a worker all ran on the same thread.
      for (std::size_t k = 0; k < i; ++k)
        if (worker_of[k] == worker_of[i])
          ASSERT_EQ(thread_of[k], thread_of[i]) << "items " << k << ", " << i;
        else
          ASSERT_NE(thread_of[k], thread_of[i]) << "items " << k << ", " << i;
    }
  }
}

TEST(Parallel, RunWorkersRunsEveryWorkerAtOnceTheFirstOnTheCallingThread) {
  const int workers = 4;
  std::atomic<int> arrived{0};
  std::vector<int> seen(workers, 0), met_all(workers, 0);
  std::thread::id first;
  // Each worker waits until all have arrived: this ends only if they run at the same time.
  run_workers(workers, [&](int w) {
    seen[static_cast<std::size_t>(w)] = 1;
    if (w == 0) first = std::this_thread::get_id();
    ++arrived;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (arrived.load() < workers && std::chrono::steady_clock::now() < deadline)
      std::this_thread::yield();
    met_all[static_cast<std::size_t>(w)] = arrived.load() == workers;  // 0 if run one by one
  });
  EXPECT_EQ(seen, std::vector<int>(workers, 1));
  EXPECT_EQ(met_all, std::vector<int>(workers, 1));
  EXPECT_EQ(first, std::this_thread::get_id());
}

TEST(Parallel, AWorkersExceptionReachesTheCallerAfterAllHaveEnded) {
  std::atomic<int> running{0}, ended{0};
  EXPECT_THROW(run_workers(3,
                           [&](int w) {
                             ++running;
                             if (w == 1) throw std::runtime_error("worker 1 failed");
                             ++ended;
                           }),
               std::runtime_error);
  EXPECT_EQ(running.load(), 3);
  EXPECT_EQ(ended.load(), 2);
}

TEST(Parallel, ParallelForTakesNoNewItemAfterAnException) {
  std::atomic<int> taken{0};
  EXPECT_THROW(parallel_for(100000, 2,
                            [&](std::size_t i) {
                              ++taken;
                              if (i == 10) throw std::runtime_error("item 10 failed");
                            }),
               std::runtime_error);
  EXPECT_LT(taken.load(), 100000);
}

}  // namespace
}  // namespace uuvtrack
