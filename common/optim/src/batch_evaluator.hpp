// A small fixed thread pool that evaluates one generation's population as a batch.
#pragma once

#include "upwash/optim/optimiser.hpp"

#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace upwash::optim::detail {

/// Evaluates fitness(points[i]) for all i on `threads` workers (the calling thread is
/// one of them). Each result lands in its own slot, so the outcome does not depend on
/// which worker ran which point or in which order.
class BatchEvaluator {
 public:
  /// threads <= 0 means std::thread::hardware_concurrency().
  BatchEvaluator(FitnessFunction fitness, int threads);
  ~BatchEvaluator();
  BatchEvaluator(const BatchEvaluator&) = delete;
  BatchEvaluator& operator=(const BatchEvaluator&) = delete;

  /// fitness of each point, in order. Rethrows the exception of the lowest failing index.
  std::vector<double> evaluate(const std::vector<Point>& points);

  /// Number of workers including the calling thread.
  [[nodiscard]] int threads() const { return static_cast<int>(workers_.size()) + 1; }

 private:
  void worker_loop();
  void run_share();  // evaluates points until the batch is exhausted

  FitnessFunction fitness_;
  std::vector<std::thread> workers_;

  std::mutex mutex_;
  std::condition_variable batch_ready_;
  std::condition_variable batch_done_;
  const std::vector<Point>* points_ = nullptr;
  std::vector<double>* results_ = nullptr;
  std::vector<std::exception_ptr> errors_;
  std::size_t next_index_ = 0;  // guarded by mutex_
  std::size_t finished_ = 0;    // guarded by mutex_
  std::size_t batch_id_ = 0;    // guarded by mutex_
  int busy_workers_ = 0;        // guarded by mutex_
  bool stopping_ = false;       // guarded by mutex_
};

}  // namespace upwash::optim::detail
