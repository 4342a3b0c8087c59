// The scenarios module's map: the layer above control, lcm and viz.
//
// Scenes:       AtlasScene (Atlas on flat ground in its nominal stance), atlas_contact_model,
//               set_atlas_nominal_configuration, default_atlas_urdf.
// Controllers:  make_balance_controller(name, …) — "qp", "pd-hold".
// Runs:         run_balance(BalanceRunOptions) → JSON summary (in-process, or over LCM in real
//               time or lock step); run_balance_controller (the controller process);
//               LcmRemoteController (the LCM link as a digital controller); LivePlayback.
// Processes:    set_realtime_priority, pin_to_cpu, resident_memory_kb, ChildProcess.
#pragma once

#include "robodyn/scenarios/atlas_scene.h"
#include "robodyn/scenarios/balance_controller_process.h"
#include "robodyn/scenarios/balance_controllers.h"
#include "robodyn/scenarios/balance_run.h"
#include "robodyn/scenarios/lcm_remote_controller.h"
#include "robodyn/scenarios/live_playback.h"
#include "robodyn/scenarios/process.h"
