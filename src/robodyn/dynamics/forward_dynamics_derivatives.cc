// ABA derivatives through the RNEA derivatives and the tree-sparse factor of M
// (forward_dynamics_derivatives.h).
#include "robodyn/dynamics/forward_dynamics_derivatives.h"

#include "robodyn/dynamics/inverse_dynamics_derivatives_impl.h"
#include "robodyn/dynamics/tree_cholesky.h"

namespace robodyn {
namespace {

// Minv ← M⁻¹ = L⁻¹ D⁻¹ L⁻ᵀ from the LᵀDL factor, column by column. For e_j, the Lᵀ solve
// only reaches j's ancestors (in the order of its ancestor list), the L solve every row.
template <typename T>
void inverse_from_factor(const MatX<T>& H, const int* ancestors, const int* offsets, MatX<T>& Minv) {
  const int n = static_cast<int>(H.rows());
  const T* h = H.data();
  for (int j = 0; j < n; ++j) {
    T* x = Minv.col(j).data();
    for (int i = 0; i < n; ++i) x[i] = T(0);
    x[j] = T(1);
    const int* end = ancestors + offsets[j + 1];
    for (const int* p = ancestors + offsets[j]; p < end; ++p) {  // Lᵀ y = e_j
      const T* col = h + static_cast<std::ptrdiff_t>(*p) * n;
      const T xp = x[*p];
      for (const int* q = p + 1; q < end; ++q) x[*q] -= col[*q] * xp;
    }
    for (const int* p = ancestors + offsets[j]; p < end; ++p) x[*p] /= h[static_cast<std::ptrdiff_t>(*p) * n + *p];
    for (int i = 0; i < n; ++i) {  // L x = z
      const T* col = h + static_cast<std::ptrdiff_t>(i) * n;
      T xi = x[i];
      for (const int* p = ancestors + offsets[i] + 1; p < ancestors + offsets[i + 1]; ++p) xi -= col[*p] * x[*p];
      x[i] = xi;
    }
  }
}

// Y ← −Minv X for X with the tree pattern (X(i, j) ≠ 0 only if one of i, j is an ancestor of
// the other): one column axpy per structural non-zero, for both X's at once.
template <typename T>
void minus_minv_times_tree(const MatX<T>& Minv, const MatX<T>& Xq, const MatX<T>& Xv, const int* ancestors,
                           const int* offsets, MatX<T>& Yq, MatX<T>& Yv) {
  const int n = static_cast<int>(Minv.rows());
  Yq.setZero();
  Yv.setZero();
  for (int k = 0; k < n; ++k) {
    for (const int* p = ancestors + offsets[k]; p < ancestors + offsets[k + 1]; ++p) {
      const int a = *p;
      Yq.col(a).noalias() -= Xq(k, a) * Minv.col(k);
      Yv.col(a).noalias() -= Xv(k, a) * Minv.col(k);
      if (a == k) continue;
      Yq.col(k).noalias() -= Xq(a, k) * Minv.col(a);
      Yv.col(k).noalias() -= Xv(a, k) * Minv.col(a);
    }
  }
}

}  // namespace

template <typename T>
ForwardDynamicsDerivatives<T>::ForwardDynamicsDerivatives(const Mechanism& mechanism) : id(mechanism) {
  const int nv = mechanism.nv();
  dvdot_dq.setZero(nv, nv);
  dvdot_dv.setZero(nv, nv);
  dvdot_dtau.setZero(nv, nv);
  vdot.setZero(nv);
  factor.setZero(nv, nv);
}

template <typename T>
void forward_dynamics_derivatives(MechanismState<T>& state, const VecX<T>& tau, ForwardDynamicsDerivatives<T>& out,
                                  std::type_identity_t<ExternalWrenches<T>> external) {
  const Mechanism& m = state.mechanism();
  assert(tau.size() == m.nv());
  const int* ancestors = m.dof_ancestors().data();
  const int* offsets = m.dof_ancestor_offsets().data();
  InverseDynamicsDerivatives<T>& id = out.id;
  detail::rnea_derivatives_velocity_terms(state, id);                           // M, ∂τ/∂v
  detail::rnea_derivatives_acceleration_terms<T>(state, nullptr, id, external, false);  // c
  out.factor = id.mass_matrix;
  tree_ltdl_factor(out.factor, ancestors, offsets);
  out.vdot = tau - id.tau;
  tree_ltdl_solve(out.factor, ancestors, offsets, out.vdot.data());
  detail::rnea_derivatives_acceleration_terms(state, out.vdot.data(), id, external, true);  // ∂τ/∂q
  inverse_from_factor(out.factor, ancestors, offsets, out.dvdot_dtau);
  minus_minv_times_tree(out.dvdot_dtau, id.dtau_dq, id.dtau_dv, ancestors, offsets, out.dvdot_dq, out.dvdot_dv);
}

template struct ForwardDynamicsDerivatives<double>;
template void forward_dynamics_derivatives(MechanismState<double>&, const VecX<double>&,
                                           ForwardDynamicsDerivatives<double>&,
                                           std::type_identity_t<ExternalWrenches<double>>);

}  // namespace robodyn
