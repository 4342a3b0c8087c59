// The MuJoCo work each row of robodyn-bench times, from a new state to the result, on a
// model loaded by MujocoPeer (options already set: no constraints, passive forces off).
// Kept apart from the benchmark loops so tests can check every row computes what its
// name says (tests/peers/mujoco_rows_test.cc).
#pragma once

#include <mujoco/mujoco.h>

namespace robodyn::bench::mujoco_rows {

/// M (nv x nv, row-major): mj_kinematics + mj_comPos + mj_crb + mj_fullM.
inline void mass_matrix(const mjModel* m, mjData* d, const double* qpos, double* M) {
  mju_copy(d->qpos, qpos, m->nq);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_crb(m, d);
  mj_fullM(m, M, d->qM);
}

/// C(q, v) v + g (nv): mj_kinematics + mj_comPos + mj_comVel + mj_rne(flg_acc = 0).
inline void dynamics_bias(const mjModel* m, mjData* d, const double* qpos, const double* qvel,
                          double* bias) {
  mju_copy(d->qpos, qpos, m->nq);
  mju_copy(d->qvel, qvel, m->nv);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_comVel(m, d);
  mj_rne(m, d, 0, bias);
}

/// M qacc + C v + g (nv): mj_kinematics + mj_comPos + mj_comVel + mj_rne(flg_acc = 1).
inline void inverse_dynamics(const mjModel* m, mjData* d, const double* qpos, const double* qvel,
                             const double* qacc, double* tau) {
  mju_copy(d->qpos, qpos, m->nq);
  mju_copy(d->qvel, qvel, m->nv);
  mju_copy(d->qacc, qacc, m->nv);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_comVel(m, d);
  mj_rne(m, d, 1, tau);
}

/// Both, sharing the kinematics: mj_kinematics + mj_comPos + mj_crb + mj_fullM, then
/// mj_comVel + mj_rne(flg_acc = 0).
inline void mass_matrix_and_bias(const mjModel* m, mjData* d, const double* qpos,
                                 const double* qvel, double* M, double* bias) {
  mju_copy(d->qpos, qpos, m->nq);
  mju_copy(d->qvel, qvel, m->nv);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_crb(m, d);
  mj_fullM(m, M, d->qM);
  mj_comVel(m, d);
  mj_rne(m, d, 0, bias);
}

/// qacc = M^-1 (qfrc - bias) (nv; `work` is nv scratch): mj_kinematics + mj_comPos +
/// mj_crb + mj_factorM (MuJoCo's sparse, tree-structured L^T D L) + mj_comVel +
/// mj_rne(flg_acc = 0) + mju_sub + mj_solveM. This is MuJoCo's smooth forward dynamics
/// (mj_forward minus sensors, energy, actuation and the empty constraint stage).
inline void forward_dynamics(const mjModel* m, mjData* d, const double* qpos, const double* qvel,
                             const double* qfrc, double* qacc, double* work) {
  mju_copy(d->qpos, qpos, m->nq);
  mju_copy(d->qvel, qvel, m->nv);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_crb(m, d);
  mj_factorM(m, d);
  mj_comVel(m, d);
  mj_rne(m, d, 0, d->qfrc_bias);
  mju_sub(work, qfrc, d->qfrc_bias, m->nv);
  mj_solveM(m, d, qacc, work, 1);
}

/// The foot-Jacobian row: J (6 x nv, row-major) of `body`'s frame at its origin with world
/// axes, rows [angular; linear] as robodyn's (rows 0-2 MuJoCo's jacr, rows 3-5 its jacp, the
/// point Jacobian of the body origin xpos), columns in MuJoCo's qvel: mj_kinematics +
/// mj_comPos (mj_jac needs cdof and the subtree CoM) + mj_jacBody.
inline void foot_jacobian(const mjModel* m, mjData* d, const double* qpos, int body, double* J) {
  mju_copy(d->qpos, qpos, m->nq);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_jacBody(m, d, J + 3 * m->nv, J, body);
}

}  // namespace robodyn::bench::mujoco_rows
