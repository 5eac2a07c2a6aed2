#pragma once
/// The one way uuvtrack runs work on several threads: `run --jobs` and `paper --jobs`, a study's
/// runs, its summary's bootstrap and kept logs, and so a tune's evaluations. Every thread is
/// started before any work begins: when the system refuses one, nothing has run.

#include <cstddef>
#include <functional>

namespace uuvtrack {

/// Runs work(w) for w = 0 .. workers - 1 at once (w = 0 on the calling thread) and returns when
/// every one has returned; workers < 1 counts as 1. When the system refuses a thread, those
/// started end without working and an InputError names the count ("--jobs 300: cannot start
/// thread 213 of 300 (Resource temporarily unavailable): the system allows no more; use fewer
/// jobs"). The first exception a worker throws is rethrown here once all have ended.
void run_workers(int workers, const std::function<void(int worker)>& work);

/// Runs work(i) for every i in [0, count) on up to `jobs` threads (no more than there are
/// items), each taking the next i. Errors as run_workers; after an exception no new item is
/// taken.
void parallel_for(std::size_t count, int jobs, const std::function<void(std::size_t i)>& work);

/// The same, telling work which worker runs item i: 0 .. min(jobs, count) - 1 (0 on the calling
/// thread), for work that keeps state of its own per worker (a study's run trees).
void parallel_for_by_worker(std::size_t count, int jobs,
                            const std::function<void(int worker, std::size_t i)>& work);

}  // namespace uuvtrack
