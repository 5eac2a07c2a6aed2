#include "uuvtrack/core/parallel.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "uuvtrack/core/input_error.h"

namespace uuvtrack {

void run_workers(int workers, const std::function<void(int worker)>& work) {
  workers = std::max(workers, 1);
  if (workers == 1) {
    work(0);
    return;
  }
  // The started threads wait here until every thread exists (go) or one could not be made.
  std::mutex mutex;
  std::condition_variable start;
  enum class Start { kWaiting, kGo, kAbandon } state = Start::kWaiting;
  std::exception_ptr first_error;
  const auto run = [&](int w) {
    {
      std::unique_lock<std::mutex> lock(mutex);
      start.wait(lock, [&] { return state != Start::kWaiting; });
      if (state == Start::kAbandon) return;
    }
    try {
      work(w);
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex);
      if (!first_error) first_error = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(static_cast<std::size_t>(workers - 1));
  std::string refused;
  for (int w = 1; w < workers && refused.empty(); ++w) {
    try {
      threads.emplace_back(run, w);
    } catch (const std::system_error& e) {
      refused = e.what();
    }
  }
  {
    const std::lock_guard<std::mutex> lock(mutex);
    state = refused.empty() ? Start::kGo : Start::kAbandon;
  }
  start.notify_all();
  if (refused.empty()) run(0);
  for (std::thread& t : threads) t.join();
  if (!refused.empty())
    throw InputError(fmt::format(
        "--jobs {}: cannot start thread {} of {} ({}): the system allows no more; use fewer jobs",
        workers, threads.size() + 2, workers, refused));
  if (first_error) std::rethrow_exception(first_error);
}

void parallel_for_by_worker(std::size_t count, int jobs,
                            const std::function<void(int worker, std::size_t i)>& work) {
  const int workers =
      static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(jobs, 1)), count));
  if (workers <= 1) {
    for (std::size_t i = 0; i < count; ++i) work(0, i);
    return;
  }
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  run_workers(workers, [&](int w) {
    try {
      for (std::size_t i; !failed.load() && (i = next.fetch_add(1)) < count;) work(w, i);
    } catch (...) {
      failed = true;
      throw;
    }
  });
}

void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t i)>& work) {
  parallel_for_by_worker(count, jobs, [&](int, std::size_t i) { work(i); });
}

}  // namespace uuvtrack
