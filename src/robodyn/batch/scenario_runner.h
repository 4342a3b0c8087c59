// ScenarioRunner: what one batch worker owns. It keeps the scene (mechanism, contact, states)
// and the controller of the last scenario and reuses them while the next scenario has the same
// model, contact law and controller settings (a push sweep builds them once per worker); only
// a change of those rebuilds them. Between runs the controller is reset, so a run's result
// does not depend on what the worker ran before (the batch's determinism rests on this).
// Inside a run nothing allocates per step unless the trajectory is recorded.
#pragma once

#include <memory>

#include "robodyn/batch/scenario.h"

namespace robodyn::batch {

class ScenarioRunner {
 public:
  ScenarioRunner();
  ~ScenarioRunner();
  ScenarioRunner(const ScenarioRunner&) = delete;
  ScenarioRunner& operator=(const ScenarioRunner&) = delete;

  /// Runs one scenario. Never throws: a scenario that cannot be set up comes back with status
  /// "error" and the reason in its message.
  ScenarioResult run(const Scenario& scenario);

  /// How many times the scene and controller were built (tests check the reuse).
  int rigs_built() const { return rigs_built_; }

 private:
  struct Rig;
  Rig& rig_for(const Scenario& scenario);
  ScenarioResult simulate_on(Rig& rig, const Scenario& scenario);

  std::unique_ptr<Rig> rig_;
  int rigs_built_ = 0;
};

}  // namespace robodyn::batch
