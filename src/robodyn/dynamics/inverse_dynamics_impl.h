#pragma once

#include "robodyn/dynamics/inverse_dynamics.h"
#include "robodyn/dynamics/kernels.h"
#include "robodyn/dynamics/mass_matrix.h"

namespace robodyn {
namespace detail {

// e_k × x and x × e_k for a coordinate axis k, without multiplications.
template <typename T>
inline Vec3<T> cross_axis(const Vec3<T>& x, int k, const T& s) {  // x × (s e_k)
  switch (k) {
    case 0: return Vec3<T>(T(0), x[2] * s, -x[1] * s);
    case 1: return Vec3<T>(-x[2] * s, T(0), x[0] * s);
    default: return Vec3<T>(x[1] * s, -x[0] * s, T(0));
  }
}

// Body-frame inertia times motion (spatial_inertia.h's product, written out).
template <typename T>
inline void inertia_times(const SpatialInertia<T>& I, const Vec3<T>& w, const Vec3<T>& v,
                          Vec3<T>& n, Vec3<T>& f) {
  n = kernels::mul3(I.I, w) + I.h.cross(v);
  f = I.mass * v - I.h.cross(w);
}

// The Newton–Euler passes in body coordinates (Featherstone, RBDA Table 5.1): only the
// parent-to-child transforms are needed, never the world poses. Revolute joints about a
// coordinate axis (most of a humanoid's) take a path where S = ±e_k makes every product
// with S an element selection. `vdot` may be null for v̇ = 0. result.velocities,
// result.accelerations and result.body_forces hold body-frame values afterwards.
template <typename T>
void newton_euler(MechanismState<T>& state, DynamicsResult<T>& result, const T* vdot, T* tau,
                  ExternalWrenches<T> external) {
  const Mechanism& m = state.mechanism();
  const Transform<T>* X_PB = state.parent_child_transforms().data();
  const int nb = m.num_bodies();
  const int* parent = m.parent_bodies().data();
  const int* v_index = m.body_v_index().data();
  const int* nv = m.body_nv().data();
  const T* v = state.v().data();
  auto& a = result.accelerations;
  auto& f = result.body_forces;
  auto& V = result.velocities;
  V[0] = Motion<T>();
  a[0] = Motion<T>(Vec3<T>::Zero(), Vec3<T>(-state.gravity()));
  for (int b = 1; b < nb; ++b) {
    const Transform<T>& X = X_PB[b];
    const Motion<T>& Vp = V[parent[b]];
    const Motion<T>& ap = a[parent[b]];
    // Parent quantities in this body's coordinates: ω' = Rᵀ ω, v' = Rᵀ (v − p × ω).
    Vec3<T> w = kernels::mul3t(X.R, Vp.ang);
    Vec3<T> vl = kernels::mul3t(X.R, Vec3<T>(Vp.lin - X.p.cross(Vp.ang)));
    Vec3<T> aw = kernels::mul3t(X.R, ap.ang);
    Vec3<T> al = kernels::mul3t(X.R, Vec3<T>(ap.lin - X.p.cross(ap.ang)));
    const int k = state.revolute_axis(b);
    if (k >= 0) {
      const T sign(state.revolute_axis_sign(b));
      const T qd = v[v_index[b]] * sign;
      w[k] += qd;
      aw += cross_axis(w, k, qd);  // V × (S q̇): ω × e_k q̇ and v × e_k q̇
      al += cross_axis(vl, k, qd);
      if (vdot != nullptr) aw[k] += vdot[v_index[b]] * sign;
    } else {
      const Mat6<T>& S = state.S_child(b);
      Vec6<T> vj = Vec6<T>::Zero(), aj = Vec6<T>::Zero();
      for (int c = 0; c < nv[b]; ++c) {
        vj += S.col(c) * v[v_index[b] + c];
        if (vdot != nullptr) aj += S.col(c) * vdot[v_index[b] + c];
      }
      const Vec3<T> wj = vj.template head<3>(), lj = vj.template tail<3>();
      w += wj;
      vl += lj;
      aw += aj.template head<3>() + w.cross(wj);
      al += aj.template tail<3>() + w.cross(lj) + vl.cross(wj);
    }
    V[b].ang = w;
    V[b].lin = vl;
    a[b].ang = aw;
    a[b].lin = al;
    const SpatialInertia<T>& I = state.body_inertia(b);
    Vec3<T> hn, hf, fn, ff;
    inertia_times(I, w, vl, hn, hf);   // momentum I V
    inertia_times(I, aw, al, fn, ff);  // I a
    f[b].ang = fn + w.cross(hn) + vl.cross(hf);  // + V ×* (I V)
    f[b].lin = ff + w.cross(hf);
    if (!external.empty()) {
      const Transform<T>& X_WB = state.X_WB(b);
      f[b] -= transform(external[b], X_WB.inverse());
    }
  }
  for (int b = nb - 1; b > 0; --b) {
    const int k = state.revolute_axis(b);
    if (k >= 0) {
      tau[v_index[b]] = f[b].ang[k] * T(state.revolute_axis_sign(b));
    } else {
      const Mat6<T>& S = state.S_child(b);
      for (int c = 0; c < nv[b]; ++c)
        tau[v_index[b] + c] = S.col(c).template head<3>().dot(f[b].ang) + S.col(c).template tail<3>().dot(f[b].lin);
    }
    if (parent[b] != 0) {
      // Child force in parent coordinates: n = R n' + p × (R f'), f = R f'.
      const Transform<T>& X = X_PB[b];
      const Vec3<T> lin = kernels::mul3(X.R, f[b].lin);
      f[parent[b]].ang += kernels::mul3(X.R, f[b].ang) + X.p.cross(lin);
      f[parent[b]].lin += lin;
    }
  }
}

}  // namespace detail

template <typename T>
void inverse_dynamics(MechanismState<T>& state, DynamicsResult<T>& result, const VecX<T>& vdot,
                      VecX<T>& tau, std::type_identity_t<ExternalWrenches<T>> external) {
  detail::newton_euler(state, result, vdot.data(), tau.data(), external);
}

template <typename T>
void dynamics_bias(MechanismState<T>& state, DynamicsResult<T>& result, VecX<T>& c,
                   std::type_identity_t<ExternalWrenches<T>> external) {
  detail::newton_euler<T>(state, result, nullptr, c.data(), external);
}

template <typename T>
void mass_matrix_and_bias(MechanismState<T>& state, DynamicsResult<T>& result,
                          std::type_identity_t<ExternalWrenches<T>> external) {
  detail::newton_euler<T>(state, result, nullptr, result.bias.data(), external);
  mass_matrix(state, result.mass_matrix);
}

}  // namespace robodyn
