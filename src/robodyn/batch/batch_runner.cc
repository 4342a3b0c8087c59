// run_batch (batch_runner.h): a std::jthread pool over a shared scenario counter; the calling
// thread only waits and reports progress.
#include "robodyn/batch/batch_runner.h"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "robodyn/batch/scenario_runner.h"
#include "robodyn/common/error.h"

namespace robodyn::batch {

int batch_threads(int workers, int scenarios) {
  if (workers < 0) throw Error("workers must be >= 0 (0: one per hardware thread)");
  const int hardware = std::max(1u, std::thread::hardware_concurrency());
  return std::max(1, std::min(workers == 0 ? hardware : workers, scenarios));
}

namespace {

// What the pool's threads share with the calling thread.
struct Shared {
  std::atomic<int> next{0};
  std::atomic<bool> cancelled{false};
  std::mutex mutex;
  std::condition_variable changed;
  int finished = 0;  // guarded by mutex
  int exited = 0;    // threads that left their loop, guarded by mutex
};

void work(const std::vector<Scenario>& scenarios, std::vector<ScenarioResult>& results,
          Shared& shared) {
  ScenarioRunner runner;
  const int n = static_cast<int>(scenarios.size());
  while (!shared.cancelled.load()) {
    const int i = shared.next.fetch_add(1);
    if (i >= n) break;
    results[i] = runner.run(scenarios[i]);  // each index is written by one thread only
    if (results[i].status == "error")
      results[i].message = "scenario " + std::to_string(i) + ": " + results[i].message;
    std::lock_guard lock(shared.mutex);
    ++shared.finished;
    shared.changed.notify_all();
  }
  std::lock_guard lock(shared.mutex);
  ++shared.exited;
  shared.changed.notify_all();
}

}  // namespace

std::vector<ScenarioResult> run_batch(const std::vector<Scenario>& scenarios,
                                      const BatchOptions& options) {
  const int n = static_cast<int>(scenarios.size());
  const int threads = batch_threads(options.workers, n);
  std::vector<ScenarioResult> results(n);
  if (n == 0) return results;
  Shared shared;
  std::exception_ptr progress_error;
  {
    std::vector<std::jthread> pool;
    pool.reserve(threads);
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&] { work(scenarios, results, shared); });
    std::unique_lock lock(shared.mutex);
    int reported = 0;
    while (shared.exited < threads) {
      shared.changed.wait(lock, [&] { return shared.finished != reported || shared.exited == threads; });
      if (shared.finished == reported || !options.on_progress || progress_error) {
        reported = shared.finished;
        continue;
      }
      reported = shared.finished;
      // The callback may be slow (it may take Python's GIL): the workers go on meanwhile.
      lock.unlock();
      try {
        if (!options.on_progress(reported, n)) shared.cancelled = true;
      } catch (...) {
        progress_error = std::current_exception();
        shared.cancelled = true;
      }
      lock.lock();
    }
  }  // the jthreads join here
  if (progress_error) std::rethrow_exception(progress_error);
  return results;
}

}  // namespace robodyn::batch
