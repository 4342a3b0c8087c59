// Coordinate maps between MuJoCo's qpos/qvel/qacc/qfrc and robodyn's q/v/v̇/τ for a model
// read by mjcf_model (docs/mjcf.md). Hinge and slide: qpos = q + qpos0 (MuJoCo measures the
// angle from its reference), qvel = v. Ball: the same quaternion [w x y z] and body-frame ω.
// Free: qpos = [p; quat] vs q = [quat; p]; qvel = [ṗ (world); ω (body)] vs v = [ω; Rᵀṗ],
// i.e. qvel = T v with T orthogonal, so qfrc = T τ and the linear part of qacc is
// R (v̇_lin + ω × v_lin).
#pragma once

#include "robodyn/mjcf/mjcf_mechanism.h"

namespace robodyn {

VecX<double> q_from_mujoco(const MjcfModel& model, const double* qpos);
void q_to_mujoco(const MjcfModel& model, const VecX<double>& q, double* qpos);
/// v from qvel at configuration q (robodyn's).
VecX<double> v_from_mujoco(const MjcfModel& model, const VecX<double>& q, const double* qvel);
void v_to_mujoco(const MjcfModel& model, const VecX<double>& q, const VecX<double>& v, double* qvel);
/// v̇ from qacc at state (q, v).
VecX<double> vdot_from_mujoco(const MjcfModel& model, const VecX<double>& q, const VecX<double>& v,
                              const double* qacc);
/// τ from MuJoCo's generalized force (τ = Tᵀ qfrc), and back.
VecX<double> tau_from_mujoco(const MjcfModel& model, const VecX<double>& q, const double* qfrc);
void tau_to_mujoco(const MjcfModel& model, const VecX<double>& q, const VecX<double>& tau, double* qfrc);
/// T (nv × nv) with qvel = T v at q: M_robodyn = Tᵀ M_mujoco T.
MatX<double> velocity_map(const MjcfModel& model, const VecX<double>& q);

}  // namespace robodyn
