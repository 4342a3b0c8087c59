// Module control: whole-body QP control of floating-base robots in contact.
//   ContactSupport, friction_cone_basis      contact_support.h  (friction pyramids)
//   PdGains, pd, orientation_pd, pose_pd      pd.h               (PD laws on R³, SO(3), SE(3))
//   MotionTask and its families               motion_tasks.h     (affine task errors in v̇)
//   MomentumBasedController                   momentum_based_controller.h (the QP, τ, fallback)
//   StandingController                        standing_controller.h (humanoid balancing)
#pragma once

#include "robodyn/control/contact_support.h"
#include "robodyn/control/momentum_based_controller.h"
#include "robodyn/control/motion_tasks.h"
#include "robodyn/control/pd.h"
#include "robodyn/control/standing_controller.h"
