// run_batch: independent scenarios on a pool of threads, each thread with its own
// ScenarioRunner (scene, controller and workspaces built once and reused). Threads take the
// next scenario from a shared counter, so a slow scenario does not hold up the others; the
// results come back in scenario order and, every field but wall_time, bit for bit the same for
// any number of threads (each run depends only on its scenario, scenario_runner.h).
#pragma once

#include <functional>
#include <vector>

#include "robodyn/batch/scenario.h"

namespace robodyn::batch {

struct BatchOptions {
  int workers = 0;  ///< threads; 0: one per hardware thread (never more than the scenarios)
  /// Called on the calling thread whenever scenarios have finished, with (finished, total);
  /// returning false cancels the scenarios not started yet (their status: "cancelled").
  std::function<bool(int finished, int total)> on_progress;
};

/// The number of threads run_batch uses for `scenarios` scenarios with `workers` requested.
int batch_threads(int workers, int scenarios);

/// Runs every scenario; a failing scenario is reported in its own result. Throws only what
/// on_progress throws (after the running scenarios have finished) and robodyn::Error for
/// workers < 0.
std::vector<ScenarioResult> run_batch(const std::vector<Scenario>& scenarios,
                                      const BatchOptions& options = {});

}  // namespace robodyn::batch
