// ABA derivatives through the RNEA derivatives and the tree-sparse factor of M
// (forward_dynamics_derivatives.h).
#include "robodyn/dynamics/forward_dynamics_derivatives.h"

#include <algorithm>

#include "robodyn/dynamics/inverse_dynamics_derivatives_impl.h"
#include "robodyn/dynamics/tree_cholesky.h"

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
#endif

namespace robodyn {

bool detail::forward_dynamics_derivatives_simd = true;

namespace {

// Solves M Y = B in place (Y = B on entry) for a row-major nv × nv B with the LᵀDL factor of
// tree_cholesky.h: each step of the tree-sparse solve is one axpy over a whole row. Before
// its Lᵀ step, row i is zero past subtree_end[i] − 1 (it only holds i's ancestors and
// subtree), so that step stops there.
template <typename T>
void tree_ltdl_solve_rows(const MatX<T>& H, const int* ancestors, const int* offsets, const int* subtree_end,
                          RowMatX<T>& Y) {
  const int n = static_cast<int>(H.rows());
  for (int i = n - 1; i >= 0; --i) {  // Lᵀ Z = B
    const int len = subtree_end[i];
    for (const int* p = ancestors + offsets[i] + 1; p < ancestors + offsets[i + 1]; ++p)
      Y.row(*p).head(len).noalias() -= H(*p, i) * Y.row(i).head(len);
  }
  for (int i = 0; i < n; ++i) Y.row(i) *= T(1) / H(i, i);  // D
  for (int i = 0; i < n; ++i) {  // L Y = Z
    for (const int* p = ancestors + offsets[i] + 1; p < ancestors + offsets[i + 1]; ++p)
      Y.row(i).noalias() -= H(*p, i) * Y.row(*p);
  }
}

#if defined(__GNUC__) && defined(__x86_64__)
// The same solve with AVX2/FMA, chosen at run time when the CPU has them: these solves are
// the largest part of the ABA derivatives (2 Σ depth row axpys per matrix), and the default
// -O2 build targets SSE2 only. Blocks of 16 entries stay in registers: the Lᵀ step scatters
// a block of row i into its ancestors' rows, the L step gathers them into row i.
__attribute__((target("avx2,fma"))) void tree_ltdl_solve_rows_avx2(const MatX<double>& H, const int* ancestors,
                                                                   const int* offsets, const int* subtree_end,
                                                                   RowMatX<double>& Y) {
  const int n = static_cast<int>(H.rows());
  const double* h = H.data();
  double* y = Y.data();
  const auto row = [y, n](int i) { return y + static_cast<std::ptrdiff_t>(i) * n; };
  for (int i = n - 1; i >= 0; --i) {  // Lᵀ Z = B
    const double* hi = h + static_cast<std::ptrdiff_t>(i) * n;  // hi[p] = L(i, p)
    const double* yi = row(i);
    const int* p0 = ancestors + offsets[i] + 1;
    const int* p1 = ancestors + offsets[i + 1];
    const int len = subtree_end[i];
    int r = 0;
    for (; r + 16 <= len; r += 16) {
      const __m256d x0 = _mm256_loadu_pd(yi + r), x1 = _mm256_loadu_pd(yi + r + 4);
      const __m256d x2 = _mm256_loadu_pd(yi + r + 8), x3 = _mm256_loadu_pd(yi + r + 12);
      for (const int* p = p0; p < p1; ++p) {
        const __m256d l = _mm256_set1_pd(hi[*p]);
        double* yp = row(*p) + r;
        _mm256_storeu_pd(yp, _mm256_fnmadd_pd(l, x0, _mm256_loadu_pd(yp)));
        _mm256_storeu_pd(yp + 4, _mm256_fnmadd_pd(l, x1, _mm256_loadu_pd(yp + 4)));
        _mm256_storeu_pd(yp + 8, _mm256_fnmadd_pd(l, x2, _mm256_loadu_pd(yp + 8)));
        _mm256_storeu_pd(yp + 12, _mm256_fnmadd_pd(l, x3, _mm256_loadu_pd(yp + 12)));
      }
    }
    for (; r + 4 <= len; r += 4) {
      const __m256d x = _mm256_loadu_pd(yi + r);
      for (const int* p = p0; p < p1; ++p) {
        double* yp = row(*p) + r;
        _mm256_storeu_pd(yp, _mm256_fnmadd_pd(_mm256_set1_pd(hi[*p]), x, _mm256_loadu_pd(yp)));
      }
    }
    for (; r < len; ++r)
      for (const int* p = p0; p < p1; ++p) row(*p)[r] -= hi[*p] * yi[r];
  }
  for (int i = 0; i < n; ++i) {  // D
    const double s = 1.0 / h[static_cast<std::ptrdiff_t>(i) * n + i];
    const __m256d vs = _mm256_set1_pd(s);
    double* yi = row(i);
    int r = 0;
    for (; r + 4 <= n; r += 4) _mm256_storeu_pd(yi + r, _mm256_mul_pd(vs, _mm256_loadu_pd(yi + r)));
    for (; r < n; ++r) yi[r] *= s;
  }
  for (int i = 0; i < n; ++i) {  // L Y = Z
    const double* hi = h + static_cast<std::ptrdiff_t>(i) * n;
    double* yi = row(i);
    const int* p0 = ancestors + offsets[i] + 1;
    const int* p1 = ancestors + offsets[i + 1];
    int r = 0;
    for (; r + 16 <= n; r += 16) {
      __m256d a0 = _mm256_loadu_pd(yi + r), a1 = _mm256_loadu_pd(yi + r + 4);
      __m256d a2 = _mm256_loadu_pd(yi + r + 8), a3 = _mm256_loadu_pd(yi + r + 12);
      for (const int* p = p0; p < p1; ++p) {
        const __m256d l = _mm256_set1_pd(hi[*p]);
        const double* yp = row(*p) + r;
        a0 = _mm256_fnmadd_pd(l, _mm256_loadu_pd(yp), a0);
        a1 = _mm256_fnmadd_pd(l, _mm256_loadu_pd(yp + 4), a1);
        a2 = _mm256_fnmadd_pd(l, _mm256_loadu_pd(yp + 8), a2);
        a3 = _mm256_fnmadd_pd(l, _mm256_loadu_pd(yp + 12), a3);
      }
      _mm256_storeu_pd(yi + r, a0);
      _mm256_storeu_pd(yi + r + 4, a1);
      _mm256_storeu_pd(yi + r + 8, a2);
      _mm256_storeu_pd(yi + r + 12, a3);
    }
    for (; r + 4 <= n; r += 4) {
      __m256d a = _mm256_loadu_pd(yi + r);
      for (const int* p = p0; p < p1; ++p) a = _mm256_fnmadd_pd(_mm256_set1_pd(hi[*p]), _mm256_loadu_pd(row(*p) + r), a);
      _mm256_storeu_pd(yi + r, a);
    }
    for (; r < n; ++r) {
      double a = yi[r];
      for (const int* p = p0; p < p1; ++p) a -= hi[*p] * row(*p)[r];
      yi[r] = a;
    }
  }
}

void tree_ltdl_solve_rows(const MatX<double>& H, const int* ancestors, const int* offsets, const int* subtree_end,
                          RowMatX<double>& Y) {
  static const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (avx2 && detail::forward_dynamics_derivatives_simd) {
    tree_ltdl_solve_rows_avx2(H, ancestors, offsets, subtree_end, Y);
  } else {
    tree_ltdl_solve_rows<double>(H, ancestors, offsets, subtree_end, Y);
  }
}
#endif

}  // namespace

template <typename T>
ForwardDynamicsDerivatives<T>::ForwardDynamicsDerivatives(const Mechanism& mechanism) : id(mechanism) {
  const int nv = mechanism.nv();
  dvdot_dq.setZero(nv, nv);
  dvdot_dv.setZero(nv, nv);
  dvdot_dtau.setZero(nv, nv);
  vdot.setZero(nv);
  factor.setZero(nv, nv);
  subtree_end.resize(nv);
  for (int k = 0; k < nv; ++k) subtree_end[k] = k + 1;
  const int* anc = mechanism.dof_ancestors().data();
  const int* off = mechanism.dof_ancestor_offsets().data();
  for (int k = 0; k < nv; ++k)
    for (const int* p = anc + off[k]; p < anc + off[k + 1]; ++p) subtree_end[*p] = std::max(subtree_end[*p], k + 1);
}

template <typename T>
void forward_dynamics_derivatives(MechanismState<T>& state, const VecX<T>& tau, ForwardDynamicsDerivatives<T>& out,
                                  std::type_identity_t<ExternalWrenches<T>> external) {
  const Mechanism& m = state.mechanism();
  assert(tau.size() == m.nv());
  const int* ancestors = m.dof_ancestors().data();
  const int* offsets = m.dof_ancestor_offsets().data();
  InverseDynamicsDerivatives<T>& id = out.id;
  // The right-hand sides −∂τ/∂q, −∂τ/∂v and 1 go straight into the (row-major) outputs, which
  // the solves then overwrite: the passes write B(r, c) = −∂τ_r/∂(q, v)_c and M into the
  // factor's storage (entries off the tree pattern stay zero / unread).
  out.dvdot_dq.setZero();
  out.dvdot_dv.setZero();
  out.dvdot_dtau.setIdentity();
  detail::rnea_derivatives_velocity_terms(state, id, out.factor, &out.dvdot_dv);     // M, ∂τ/∂v
  detail::rnea_derivatives_acceleration_terms<T>(state, nullptr, id, external, false);  // c
  if (const int k = tree_ltdl_factor(out.factor, ancestors, offsets); k >= 0) throw_singular_coordinate(m, k, "forward_dynamics_derivatives");
  out.vdot = tau - id.tau;
  tree_ltdl_solve(out.factor, ancestors, offsets, out.vdot.data());
  detail::rnea_derivatives_acceleration_terms(state, out.vdot.data(), id, external, true, &out.dvdot_dq);
  for (RowMatX<T>* Y : {&out.dvdot_dq, &out.dvdot_dv, &out.dvdot_dtau})
    tree_ltdl_solve_rows(out.factor, ancestors, offsets, out.subtree_end.data(), *Y);
}

template struct ForwardDynamicsDerivatives<double>;
template void forward_dynamics_derivatives(MechanismState<double>&, const VecX<double>&,
                                           ForwardDynamicsDerivatives<double>&,
                                           std::type_identity_t<ExternalWrenches<double>>);

}  // namespace robodyn
