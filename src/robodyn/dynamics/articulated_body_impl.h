#pragma once

#include <Eigen/Cholesky>

#include "robodyn/dynamics/forward_dynamics.h"
#include "robodyn/dynamics/singular_joint.h"

namespace robodyn {
namespace detail {

// Pass-2 step of the articulated-body algorithm for a joint with N velocity coordinates,
// N fixed at compile time (1, 3 or 6) so that every block has a fixed size and nothing
// allocates: U = IA S, D = Sᵀ U, u = τ − Sᵀ p, and for a non-root body the articulated
// inertia and bias force handed to the parent. Returns false (and writes nothing) when D is
// not positive definite: the caller throws naming the joint.
template <typename T, int N>
[[nodiscard]] bool aba_backward_joint(const Mat6X<T>& S, int v0, const VecX<T>& tau, const Mat6<T>& IA,
                        const Vec6<T>& p, const Vec6<T>& c, bool has_parent, DynamicsResult<T>& r,
                        int block, Mat6<T>& Ia, Vec6<T>& pa) {
  using MatN = Eigen::Matrix<T, N, N>;
  using Mat6N = Eigen::Matrix<T, 6, N>;
  const Mat6N Sj = S.template middleCols<N>(v0);
  const Mat6N U = IA * Sj;
  r.U.template middleCols<N>(v0) = U;
  const MatN D = Sj.transpose() * U;
  MatN Dinv;
  if constexpr (N == 1) {
    if (!is_positive_pivot(D(0, 0), T(IA.trace()))) return false;  // scale: kg + kg m²
    Dinv(0, 0) = T(1) / D(0, 0);
  } else {
    const Eigen::LLT<MatN> llt(D);
    // Singular: a pivot of D that is zero within rounding (a subtree without mass along one of
    // the joint's directions). Not merely "not positive definite": in a simulation's trial
    // states far from the model's (a rejected adaptive step) D can come out indefinite with
    // large pivots, and that state is the integrator's to reject, not a singular model.
    if (llt.info() != Eigen::Success && has_vanishing_pivot(D, T(IA.trace()))) return false;
    Dinv = llt.solve(MatN::Identity());
  }
  r.D_inv.template block<N, N>(0, 6 * block) = Dinv;
  const Eigen::Matrix<T, N, 1> u = tau.template segment<N>(v0) - Sj.transpose() * p;
  r.u.template segment<N>(v0) = u;
  Ia = IA;
  pa = p;
  if (has_parent) {
    const Mat6N UD = U * Dinv;
    Ia.noalias() -= UD * U.transpose();
    pa.noalias() += Ia * c;
    pa.noalias() += UD * u;
  }
  return true;
}

// Pass-3 step: v̇_j = D⁻¹ (u − Uᵀ a'), a = a' + S v̇_j.
template <typename T, int N>
void aba_forward_joint(const Mat6X<T>& S, int v0, int block, DynamicsResult<T>& r, Vec6<T>& a) {
  const Eigen::Matrix<T, N, 1> rhs = r.u.template segment<N>(v0) - r.U.template middleCols<N>(v0).transpose() * a;
  const Eigen::Matrix<T, N, 1> qdd = r.D_inv.template block<N, N>(0, 6 * block) * rhs;
  r.vdot.template segment<N>(v0) = qdd;
  a.noalias() += S.template middleCols<N>(v0) * qdd;
}

}  // namespace detail

template <typename T>
void forward_dynamics_aba(MechanismState<T>& state, DynamicsResult<T>& result, const VecX<T>& tau,
                          std::type_identity_t<ExternalWrenches<T>> external) {
  const Mechanism& m = state.mechanism();
  const int nb = m.num_bodies();
  const SpatialInertia<T>* inertia = state.world_inertias().data();
  const Motion<T>* twist = state.world_twists().data();
  const Motion<T>* joint_bias = state.joint_biases().data();
  const int* parent_of = m.parent_bodies().data();
  const int* v_index = m.body_v_index().data();
  const int* nv_of = m.body_nv().data();
  const Mat6X<T>& S = state.S_W();
  auto& IA = result.articulated_inertia;
  auto& pA = result.body_forces;
  auto& a = result.accelerations;
  // Pass 1: rigid-body inertias and velocity-product forces, world coordinates.
  for (int b = 1; b < nb; ++b) {
    const SpatialInertia<T>& I = inertia[b];
    const Motion<T>& V = twist[b];
    IA[b] = I.matrix();
    pA[b] = cross(V, I * V);
    if (!external.empty()) pA[b] -= external[b];
  }
  // Pass 2: articulated inertias, leaves to root.
  for (int b = nb - 1; b > 0; --b) {
    const int parent = parent_of[b];
    const bool has_parent = parent != 0;
    const Vec6<T> p = pA[b].vector();
    const Vec6<T> c = joint_bias[b].vector();
    Mat6<T> Ia;
    Vec6<T> pa;
    bool ok = true;
    switch (nv_of[b]) {
      case 0:  // a fixed joint: the body moves with its parent
        Ia = IA[b];
        pa = p + Ia * c;
        break;
      case 1: ok = detail::aba_backward_joint<T, 1>(S, v_index[b], tau, IA[b], p, c, has_parent, result, b - 1, Ia, pa); break;
      case 3: ok = detail::aba_backward_joint<T, 3>(S, v_index[b], tau, IA[b], p, c, has_parent, result, b - 1, Ia, pa); break;
      case 6: ok = detail::aba_backward_joint<T, 6>(S, v_index[b], tau, IA[b], p, c, has_parent, result, b - 1, Ia, pa); break;
      default: assert(false && "joint with an unsupported number of velocity coordinates");
    }
    if (!ok) throw_singular_joint(m, b, "forward_dynamics_aba");
    if (has_parent) {
      IA[parent] += Ia;
      pA[parent] += Force<T>(pa);
    }
  }
  // Pass 3: accelerations, root to leaves.
  a[0] = Motion<T>(Vec3<T>::Zero(), Vec3<T>(-state.gravity()));
  for (int b = 1; b < nb; ++b) {
    Vec6<T> ab = a[parent_of[b]].vector() + joint_bias[b].vector();
    switch (nv_of[b]) {
      case 0: break;
      case 1: detail::aba_forward_joint<T, 1>(S, v_index[b], b - 1, result, ab); break;
      case 3: detail::aba_forward_joint<T, 3>(S, v_index[b], b - 1, result, ab); break;
      case 6: detail::aba_forward_joint<T, 6>(S, v_index[b], b - 1, result, ab); break;
    }
    a[b] = Motion<T>(ab);
  }
}

}  // namespace robodyn
