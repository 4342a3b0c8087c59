// Definitions of the RNEA derivatives (inverse_dynamics_derivatives.h); included by
// inverse_dynamics_derivatives.cc, forward_dynamics_derivatives.cc and other scalar types.
//
// Derivation (world coordinates about the world origin, ×: motion cross, ×*: force cross).
// S_j is the world motion subspace column of coordinate j, b = b(j) the body it moves,
// λ = λ(b) its parent. RNEA: V_c, a_c (a_0 = −g), f_c = I_c a_c + V_c ×* I_c V_c − w_c,
// F_b = Σ_{c ∈ sub(b)} f_c, τ_i = S_iᵀ F_b(i).
// Perturbing q_j (tangent convention) moves sub(b) rigidly by the world twist S_j: every
// world quantity attached to sub(b) (S_k, I_c) rotates, X ↦ S_j × X, while V_λ and a_λ do not:
//   ∂V_c/∂q_j = S_j × V_c + ψ_j,             ψ_j = V_λ × S_j,
//   ∂a_c/∂q_j = S_j × a_c + α_j + ψ_j × V_c,  α_j = a_λ × S_j + V_λ × ψ_j,
//   ∂V_c/∂v_j = S_j,  ∂a_c/∂v_j = S_j × V_c + β_j,  β_j = (V_b + V_λ) × S_j.
// With İ_c = V_c ×* I_c − I_c V_c × (the rate of I_c: symmetric, a spatial inertia with zero
// mass) and h_c = I_c V_c the Jacobi identity collapses the rigid parts, so for a subtree
// sub(d) ⊆ sub(b) with composite Ic, İc, Hc = Σ h_c and internal force F_d (w excluded):
//   ∂F_d/∂q_j = S_j ×* F_d + Ic α_j + İc ψ_j + ψ_j ×* Hc,
//   ∂F_d/∂v_j = Ic β_j + İc S_j + S_j ×* Hc.
// Row i an ancestor of j (not the same joint): S_i is fixed, ∂τ_i = S_iᵀ ∂F_b(j) (G_j, K_j).
// Row i in sub(b) (same joint included): S_i rotates too, (S_j × S_i)ᵀ F adds, and with
// s·(m ×* f) = −(s ×* f)·m and İc symmetric:
//   ∂τ_i/∂q_j = P_i·α_j + Q_i·ψ_j + E_i·S_j,  ∂τ_i/∂v_j = P_i·β_j + Q_i·S_j,
//   P_i = Ic S_i, Q_i = İc S_i − S_i ×* Hc, E_i = −S_i ×* W_i (W_i: subtree external wrench),
// composites of b(i). Coordinates on different branches do not couple. ∂τ/∂v does not
// depend on v̇, so the forward-dynamics derivatives run the v̇-free part once.
#pragma once

#include "robodyn/dynamics/inverse_dynamics_derivatives.h"

namespace robodyn {
namespace detail {

// 6-vector spatial algebra on [angular; linear], written out on scalars and forced inline:
// at -O2 GCC keeps Eigen's 3-vector cross products as calls (kernels.h has the same reason).
template <typename T>
[[gnu::always_inline]] inline void cross3_add(const T* a, const T* b, T* out) {  // out += a × b
  out[0] += a[1] * b[2] - a[2] * b[1];
  out[1] += a[2] * b[0] - a[0] * b[2];
  out[2] += a[0] * b[1] - a[1] * b[0];
}

template <typename T>
[[gnu::always_inline]] inline Vec6<T> cross_motion(const Vec6<T>& m, const Vec6<T>& s) {  // m × s
  Vec6<T> out = Vec6<T>::Zero();
  cross3_add(m.data(), s.data(), out.data());
  cross3_add(m.data(), s.data() + 3, out.data() + 3);
  cross3_add(m.data() + 3, s.data(), out.data() + 3);
  return out;
}

template <typename T>
[[gnu::always_inline]] inline Vec6<T> cross_force(const Vec6<T>& m, const Vec6<T>& f) {  // m ×* f
  Vec6<T> out = Vec6<T>::Zero();
  cross3_add(m.data(), f.data(), out.data());
  cross3_add(m.data() + 3, f.data() + 3, out.data());
  cross3_add(m.data(), f.data() + 3, out.data() + 3);
  return out;
}

template <typename T>
[[gnu::always_inline]] inline Vec6<T> inertia_mul(const SpatialInertia<T>& I, const Vec6<T>& x) {  // I x
  const T* i = I.I.data();
  const T* h = I.h.data();
  const T* w = x.data();
  const T* v = x.data() + 3;
  Vec6<T> out;
  T* o = out.data();
  o[0] = i[0] * w[0] + i[3] * w[1] + i[6] * w[2] + h[1] * v[2] - h[2] * v[1];
  o[1] = i[1] * w[0] + i[4] * w[1] + i[7] * w[2] + h[2] * v[0] - h[0] * v[2];
  o[2] = i[2] * w[0] + i[5] * w[1] + i[8] * w[2] + h[0] * v[1] - h[1] * v[0];
  o[3] = I.mass * v[0] - (h[1] * w[2] - h[2] * w[1]);
  o[4] = I.mass * v[1] - (h[2] * w[0] - h[0] * w[2]);
  o[5] = I.mass * v[2] - (h[0] * w[1] - h[1] * w[0]);
  return out;
}

// İ = V ×* I − I V× on the parameters: ṁ = 0, ḣ = m v + ω × h,
// İ₃ = ω̂ I₃ − I₃ ω̂ − h vᵀ − v hᵀ + 2 (v·h) 1 (symmetric).
template <typename T>
[[gnu::always_inline]] inline void inertia_rate(const SpatialInertia<T>& I, const Vec6<T>& V, SpatialInertia<T>& out) {
  const T* w = V.data();
  const T* v = V.data() + 3;
  const T* h = I.h.data();
  T A[9] = {};  // ω̂ I₃, column-major
  for (int c = 0; c < 3; ++c) cross3_add(w, I.I.data() + 3 * c, A + 3 * c);
  const T vh2 = T(2) * (v[0] * h[0] + v[1] * h[1] + v[2] * h[2]);
  T* o = out.I.data();
  for (int r = 0; r < 3; ++r)
    for (int c = r; c < 3; ++c) {
      T x = A[3 * c + r] + A[3 * r + c] - h[r] * v[c] - v[r] * h[c];
      if (r == c) x += vh2;
      o[3 * c + r] = x;
      o[3 * r + c] = x;
    }
  out.h = I.mass * Vec3<T>(v[0], v[1], v[2]);
  cross3_add(w, h, out.h.data());
  out.mass = T(0);
}

// Part 1, independent of v̇: composites Ic, İc, Hc, the columns ψ, β, P, Q, K, and from them
// M (into `M`) and ∂τ/∂v (into d.dtau_dv, or with `B` as B(r, c) = −∂τ_r/∂v_c: the
// forward-dynamics derivatives' right-hand side).
template <typename T, typename RowMat>
void rnea_derivatives_velocity_terms(MechanismState<T>& state, InverseDynamicsDerivatives<T>& d, MatX<T>& M,
                                     RowMat* B) {
  const Mechanism& m = state.mechanism();
  const int nb = m.num_bodies();
  const int* parent = m.parent_bodies().data();
  const int* v_index = m.body_v_index().data();
  const int* nv_of = m.body_nv().data();
  const int* ancestors = m.dof_ancestors().data();
  const int* offsets = m.dof_ancestor_offsets().data();
  const BodyId* dof_body = m.dof_body().data();
  const SpatialInertia<T>* I = state.world_inertias().data();
  const Motion<T>* V = state.world_twists().data();
  const Mat6X<T>& S = state.S_W();
  for (int b = 1; b < nb; ++b) {
    const Vec6<T> Vb = V[b].vector(), Vp = V[parent[b]].vector(), Vsum = Vb + Vp;
    d.Ic[b] = I[b];
    inertia_rate(I[b], Vb, d.Ic_dot[b]);
    d.h[b] = inertia_mul(I[b], Vb);
    d.Hc[b] = d.h[b];
    for (int k = v_index[b]; k < v_index[b] + nv_of[b]; ++k) {
      const Vec6<T> Sk = S.col(k);
      d.psi.col(k) = cross_motion(Vp, Sk);
      d.beta.col(k) = cross_motion(Vsum, Sk);
    }
  }
  for (int b = nb - 1; b > 0; --b) {
    const SpatialInertia<T>& Ic = d.Ic[b];
    const SpatialInertia<T>& Icd = d.Ic_dot[b];
    const Vec6<T>& Hc = d.Hc[b];
    const int k0 = v_index[b], k1 = v_index[b] + nv_of[b];
    for (int k = k0; k < k1; ++k) {
      const Vec6<T> Sk = S.col(k);
      const Vec6<T> D = inertia_mul(Icd, Sk), X = cross_force(Sk, Hc);
      d.P.col(k) = inertia_mul(Ic, Sk);
      d.Q.col(k) = D - X;
      d.K.col(k) = inertia_mul(Ic, Vec6<T>(d.beta.col(k))) + D + X;
    }
    for (int k = k0; k < k1; ++k) {
      const Vec6<T> Pk = d.P.col(k), Qk = d.Q.col(k), Kk = d.K.col(k);
      for (const int* p = ancestors + offsets[k]; p < ancestors + offsets[k + 1]; ++p) {
        const int a = *p;
        const Vec6<T> Sa = S.col(a);
        const T Mak = Sa.dot(Pk);
        M(a, k) = Mak;
        M(k, a) = Mak;
        const T x = Pk.dot(d.beta.col(a)) + Qk.dot(Sa);
        if (B != nullptr) (*B)(k, a) = -x; else d.dtau_dv(k, a) = x;
        if (a == k) continue;
        const T y = dof_body[a] == b ? T(d.P.col(a).dot(d.beta.col(k)) + d.Q.col(a).dot(S.col(k))) : T(Sa.dot(Kk));
        if (B != nullptr) (*B)(a, k) = -y; else d.dtau_dv(a, k) = y;
      }
    }
    const int pb = parent[b];
    if (pb != 0) {
      d.Ic[pb] += Ic;
      d.Ic_dot[pb] += Icd;
      d.Hc[pb] += Hc;
    }
  }
}

// Part 2, at v̇ (null: v̇ = 0): accelerations, subtree forces, τ, and with `derivatives`
// the columns α, G, E and ∂τ/∂q (into d.dtau_dq, or with `B` as B(r, c) = −∂τ_r/∂q_c).
// Needs part 1's composites.
template <typename T, typename RowMat = MatX<T>>
void rnea_derivatives_acceleration_terms(MechanismState<T>& state, const T* vdot,
                                         InverseDynamicsDerivatives<T>& d,
                                         ExternalWrenches<T> external, bool derivatives,
                                         RowMat* B = nullptr) {
  const Mechanism& m = state.mechanism();
  const int nb = m.num_bodies();
  const int* parent = m.parent_bodies().data();
  const int* v_index = m.body_v_index().data();
  const int* nv_of = m.body_nv().data();
  const int* ancestors = m.dof_ancestors().data();
  const int* offsets = m.dof_ancestor_offsets().data();
  const BodyId* dof_body = m.dof_body().data();
  const SpatialInertia<T>* I = state.world_inertias().data();
  const Motion<T>* V = state.world_twists().data();
  const Motion<T>* joint_bias = state.joint_biases().data();
  const Mat6X<T>& S = state.S_W();
  const bool has_external = !external.empty();
  d.a[0].template head<3>().setZero();
  d.a[0].template tail<3>() = -state.gravity();
  for (int b = 1; b < nb; ++b) {
    const Vec6<T>& ap = d.a[parent[b]];
    Vec6<T> ab = ap + joint_bias[b].vector();
    const Vec6<T> Vb = V[b].vector();
    const int k0 = v_index[b], k1 = v_index[b] + nv_of[b];
    if (vdot != nullptr)
      for (int k = k0; k < k1; ++k) ab += S.col(k) * vdot[k];
    if (derivatives) {
      const Vec6<T> Vp = V[parent[b]].vector();
      for (int k = k0; k < k1; ++k)
        d.alpha.col(k) = cross_motion(ap, Vec6<T>(S.col(k))) + cross_motion(Vp, Vec6<T>(d.psi.col(k)));
    }
    d.a[b] = ab;
    d.F[b] = inertia_mul(I[b], ab) + cross_force(Vb, d.h[b]);
    if (has_external) d.Fext[b] = external[b].vector();
  }
  for (int b = nb - 1; b > 0; --b) {
    const Vec6<T>& Fb = d.F[b];
    const int k0 = v_index[b], k1 = v_index[b] + nv_of[b];
    for (int k = k0; k < k1; ++k) {
      const Vec6<T> Sk = S.col(k);
      d.tau[k] = has_external ? T(Sk.dot(Fb - d.Fext[b])) : T(Sk.dot(Fb));
      if (!derivatives) continue;
      const Vec6<T> psi = d.psi.col(k);
      d.G.col(k) = cross_force(Sk, Fb) + inertia_mul(d.Ic[b], Vec6<T>(d.alpha.col(k))) +
                   inertia_mul(d.Ic_dot[b], psi) + cross_force(psi, d.Hc[b]);
      if (has_external) d.E.col(k) = -cross_force(Sk, d.Fext[b]);
    }
    if (derivatives) {
      for (int k = k0; k < k1; ++k) {
        const Vec6<T> Pk = d.P.col(k), Qk = d.Q.col(k), Gk = d.G.col(k);
        const Vec6<T> Ek = has_external ? Vec6<T>(d.E.col(k)) : Vec6<T>::Zero();
        for (const int* p = ancestors + offsets[k]; p < ancestors + offsets[k + 1]; ++p) {
          const int a = *p;
          T x = Pk.dot(d.alpha.col(a)) + Qk.dot(d.psi.col(a));
          if (has_external) x += Ek.dot(S.col(a));
          if (B != nullptr) (*B)(k, a) = -x; else d.dtau_dq(k, a) = x;
          if (a == k) continue;
          if (dof_body[a] == b) {
            T y = d.P.col(a).dot(d.alpha.col(k)) + d.Q.col(a).dot(d.psi.col(k));
            if (has_external) y += d.E.col(a).dot(S.col(k));
            if (B != nullptr) (*B)(a, k) = -y; else d.dtau_dq(a, k) = y;
          } else {
            const T y = S.col(a).dot(Gk);
            if (B != nullptr) (*B)(a, k) = -y; else d.dtau_dq(a, k) = y;
          }
        }
      }
    }
    const int pb = parent[b];
    if (pb != 0) {
      d.F[pb] += Fb;
      if (has_external) d.Fext[pb] += d.Fext[b];
    }
  }
}

}  // namespace detail

template <typename T>
InverseDynamicsDerivatives<T>::InverseDynamicsDerivatives(const Mechanism& mechanism) {
  const int nv = mechanism.nv(), nb = mechanism.num_bodies();
  dtau_dq.setZero(nv, nv);
  dtau_dv.setZero(nv, nv);
  mass_matrix.setZero(nv, nv);
  tau.setZero(nv);
  Ic.resize(nb);
  Ic_dot.resize(nb);
  for (auto* x : {&h, &Hc, &F, &Fext, &a}) x->assign(nb, Vec6<T>::Zero());
  for (auto* x : {&psi, &beta, &alpha, &P, &Q, &G, &K, &E}) x->setZero(6, nv);
}

template <typename T>
void inverse_dynamics_derivatives(MechanismState<T>& state, const VecX<T>& vdot,
                                  InverseDynamicsDerivatives<T>& out,
                                  std::type_identity_t<ExternalWrenches<T>> external) {
  assert(vdot.size() == state.nv());
  detail::rnea_derivatives_velocity_terms(state, out, out.mass_matrix, static_cast<MatX<T>*>(nullptr));
  detail::rnea_derivatives_acceleration_terms(state, vdot.data(), out, external, true);
}

}  // namespace robodyn
