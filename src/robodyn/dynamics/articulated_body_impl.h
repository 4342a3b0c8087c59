#pragma once

#include <Eigen/Cholesky>

#include "robodyn/dynamics/forward_dynamics.h"

namespace robodyn {

template <typename T>
void forward_dynamics_aba(MechanismState<T>& state, DynamicsResult<T>& result,
                          const VecX<T>& tau, std::type_identity_t<ExternalWrenches<T>> external) {
  const Mechanism& m = state.mechanism();
  const int nb = m.num_bodies();
  state.update_velocities();
  const Mat6X<T>& S = state.S_W();
  auto& IA = result.articulated_inertia;
  auto& pA = result.body_forces;
  auto& U = result.U;
  auto& u = result.u;
  auto& a = result.accelerations;
  // Pass 1: rigid-body inertias and velocity-product forces.
  for (int b = 1; b < nb; ++b) {
    const SpatialInertia<T>& I = state.inertia_W(b);
    const Motion<T>& V = state.V_WB(b);
    IA[b] = I.matrix();
    pA[b] = cross(V, I * V);
    if (!external.empty()) pA[b] -= external[b];
  }
  // Pass 2: articulated inertias, leaves to root.
  for (int b = nb - 1; b > 0; --b) {
    const Joint& j = m.joint(b - 1);
    const int v0 = j.v_index, nv = j.nv;
    const int parent = m.parent_body(b);
    const Vec6<T> p = pA[b].vector();
    Mat6<T> Ia = IA[b];
    Vec6<T> pa = p;
    if (nv == 1) {
      const Vec6<T> Ub = IA[b] * S.col(v0);
      U.col(v0) = Ub;
      const T Dinv = T(1) / S.col(v0).dot(Ub);
      result.D_inv(0, 6 * (b - 1)) = Dinv;
      u[v0] = tau[v0] - S.col(v0).dot(p);
      if (parent != 0) {
        Ia.noalias() -= (Ub * Dinv) * Ub.transpose();
        pa += Ia * state.joint_bias_W(b).vector() + Ub * (Dinv * u[v0]);
      }
    } else if (nv > 1) {
      U.middleCols(v0, nv).noalias() = IA[b] * S.middleCols(v0, nv);
      Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> D =
          S.middleCols(v0, nv).transpose() * U.middleCols(v0, nv);
      Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6> Dinv =
          D.llt().solve(Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, 0, 6, 6>::Identity(nv, nv));
      result.D_inv.block(0, 6 * (b - 1), nv, nv) = Dinv;
      // Fixed-capacity temporaries: a product with a Dynamic-size intermediate would allocate.
      const Eigen::Matrix<T, Eigen::Dynamic, 1, 0, 6, 1> Stp = S.middleCols(v0, nv).transpose() * p;
      u.segment(v0, nv) = tau.segment(v0, nv) - Stp;
      if (parent != 0) {
        const Eigen::Matrix<T, 6, Eigen::Dynamic, 0, 6, 6> UD = U.middleCols(v0, nv) * Dinv;
        Ia.noalias() -= UD * U.middleCols(v0, nv).transpose();
        const Eigen::Matrix<T, Eigen::Dynamic, 1, 0, 6, 1> uj = u.segment(v0, nv);
        pa += Ia * state.joint_bias_W(b).vector() + UD * uj;
      }
    } else if (parent != 0) {
      pa += Ia * state.joint_bias_W(b).vector();  // fixed joint: the body moves with its parent
    }
    if (parent != 0) {
      IA[parent] += Ia;
      pA[parent] += Force<T>(pa);
    }
  }
  // Pass 3: accelerations, root to leaves.
  a[0] = Motion<T>(Vec3<T>::Zero(), Vec3<T>(-state.gravity()));
  for (int b = 1; b < nb; ++b) {
    const Joint& j = m.joint(b - 1);
    const int v0 = j.v_index, nv = j.nv;
    Vec6<T> ab = a[m.parent_body(b)].vector() + state.joint_bias_W(b).vector();
    if (nv == 1) {
      const T qdd = result.D_inv(0, 6 * (b - 1)) * (u[v0] - U.col(v0).dot(ab));
      result.vdot[v0] = qdd;
      ab += S.col(v0) * qdd;
    } else if (nv > 1) {
      Eigen::Matrix<T, Eigen::Dynamic, 1, 0, 6, 1> rhs = u.segment(v0, nv) - U.middleCols(v0, nv).transpose() * ab;
      Eigen::Matrix<T, Eigen::Dynamic, 1, 0, 6, 1> qdd = result.D_inv.block(0, 6 * (b - 1), nv, nv) * rhs;
      result.vdot.segment(v0, nv) = qdd;
      ab += S.middleCols(v0, nv) * qdd;
    }
    a[b] = Motion<T>(ab);
  }
}

}  // namespace robodyn
