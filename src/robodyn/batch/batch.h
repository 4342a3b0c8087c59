// The batch module's map: many independent simulations at once.
//
// Data:     Scenario (model, initial state, ControllerSettings, Push, ContactSettings,
//           duration, integrator), ScenarioResult (status, standing, max_foot_slip,
//           com_excursion, trajectory) — scenario.h.
// Running:  run_batch(scenarios, BatchOptions) on a thread pool — batch_runner.h;
//           ScenarioRunner, one worker's reusable scene and controller — scenario_runner.h.
#pragma once

#include "robodyn/batch/batch_runner.h"
#include "robodyn/batch/scenario.h"
#include "robodyn/batch/scenario_runner.h"
