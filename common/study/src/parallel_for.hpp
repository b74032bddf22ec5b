// Runs independent jobs 0..count-1 on a few threads. Each job writes only its own result slot, so
// the outcome does not depend on the number of threads or on which thread ran which job.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace upwash::study::detail {

/// Number of workers for `threads` (<= 0: all hardware threads), never more than `jobs`.
inline int worker_count(int threads, std::size_t jobs) {
  int n = threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return static_cast<int>(std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(n), jobs)));
}

/// Calls job(i) for every i in [0, count) on worker_count(threads, count) threads (the caller is
/// one of them). `done(finished)` (optional, for progress) is called after each job by the thread
/// that ran it, serialised by a lock. Rethrows the exception of the lowest failing index after
/// every job has run.
inline void parallel_for(std::size_t count, int threads, const std::function<void(std::size_t)>& job,
                         const std::function<void(std::size_t finished)>& done = {}) {
  std::atomic<std::size_t> next{0};
  std::size_t finished = 0;  // guarded by done_mutex
  std::mutex done_mutex;
  std::vector<std::exception_ptr> errors(count);
  const auto work = [&] {
    for (std::size_t i = next++; i < count; i = next++) {
      try {
        job(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
      std::lock_guard lock(done_mutex);
      ++finished;
      if (done) done(finished);
    }
  };
  std::vector<std::thread> pool;
  const int workers = worker_count(threads, count);
  for (int w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace upwash::study::detail
