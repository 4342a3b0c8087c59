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
namespace {

// Solves M Y = B for the rows of B stored as the columns of W (W = Bᵀ, one contiguous column
// per coordinate, W.rows() a multiple of 4), with the LᵀDL factor of tree_cholesky.h: each
// step of the tree-sparse solve becomes one long axpy over all right-hand sides at once.
template <typename T>
void tree_ltdl_solve_rows(const MatX<T>& H, const int* ancestors, const int* offsets, const int*, MatX<T>& W) {
  const int n = static_cast<int>(H.rows());
  for (int i = n - 1; i >= 0; --i) {  // Lᵀ Z = B
    const auto wi = W.col(i);
    for (const int* p = ancestors + offsets[i] + 1; p < ancestors + offsets[i + 1]; ++p)
      W.col(*p).noalias() -= H(*p, i) * wi;
  }
  for (int i = 0; i < n; ++i) W.col(i) *= T(1) / H(i, i);  // D
  for (int i = 0; i < n; ++i) {  // L Y = Z
    auto wi = W.col(i);
    for (const int* p = ancestors + offsets[i] + 1; p < ancestors + offsets[i + 1]; ++p)
      wi.noalias() -= H(*p, i) * W.col(*p);
  }
}

#if defined(__GNUC__) && defined(__x86_64__)
// The same solve with AVX2/FMA, chosen at run time when the CPU has them: this solve is most
// of the work of the ABA derivatives (2 Σ depth axpys of length 3 nv), and the default -O2
// build targets SSE2 only. Blocks of 16 rows of W stay in registers: the Lᵀ step scatters
// one block of W_i into its ancestors, the L step gathers the ancestors into W_i.
__attribute__((target("avx2,fma"))) void tree_ltdl_solve_rows_avx2(const MatX<double>& H, const int* ancestors,
                                                                   const int* offsets, const int* subtree_end,
                                                                   MatX<double>& W) {
  const int n = static_cast<int>(H.rows()), ld = static_cast<int>(W.rows()), nb = ld / 3;
  const double* h = H.data();
  double* w = W.data();
  const auto col = [&](int i) { return w + static_cast<std::ptrdiff_t>(i) * ld; };
  for (int i = n - 1; i >= 0; --i) {  // Lᵀ Z = B
    const double* hi = h + static_cast<std::ptrdiff_t>(i) * n;
    const double* wi = col(i);
    const int* p0 = ancestors + offsets[i] + 1;
    const int* p1 = ancestors + offsets[i + 1];
    // Before this step W_i is zero past coordinate subtree_end[i] − 1 in each block (it only
    // holds i's ancestors and subtree), so each block is scattered only that far.
    const int len = (subtree_end[i] + 3) / 4 * 4;
    for (int block = 0; block < ld; block += nb) {
      int r = block;
      for (; r + 16 <= block + len; r += 16) {
        const __m256d x0 = _mm256_loadu_pd(wi + r), x1 = _mm256_loadu_pd(wi + r + 4);
        const __m256d x2 = _mm256_loadu_pd(wi + r + 8), x3 = _mm256_loadu_pd(wi + r + 12);
        for (const int* p = p0; p < p1; ++p) {
          const __m256d l = _mm256_set1_pd(hi[*p]);
          double* wp = col(*p) + r;
          _mm256_storeu_pd(wp, _mm256_fnmadd_pd(l, x0, _mm256_loadu_pd(wp)));
          _mm256_storeu_pd(wp + 4, _mm256_fnmadd_pd(l, x1, _mm256_loadu_pd(wp + 4)));
          _mm256_storeu_pd(wp + 8, _mm256_fnmadd_pd(l, x2, _mm256_loadu_pd(wp + 8)));
          _mm256_storeu_pd(wp + 12, _mm256_fnmadd_pd(l, x3, _mm256_loadu_pd(wp + 12)));
        }
      }
      for (; r < block + len; r += 4) {
        const __m256d x = _mm256_loadu_pd(wi + r);
        for (const int* p = p0; p < p1; ++p) {
          double* wp = col(*p) + r;
          _mm256_storeu_pd(wp, _mm256_fnmadd_pd(_mm256_set1_pd(hi[*p]), x, _mm256_loadu_pd(wp)));
        }
      }
    }
  }
  for (int i = 0; i < n; ++i) {  // D
    const __m256d s = _mm256_set1_pd(1.0 / h[static_cast<std::ptrdiff_t>(i) * n + i]);
    double* wi = col(i);
    for (int r = 0; r < ld; r += 4) _mm256_storeu_pd(wi + r, _mm256_mul_pd(s, _mm256_loadu_pd(wi + r)));
  }
  for (int i = 0; i < n; ++i) {  // L Y = Z
    const double* hi = h + static_cast<std::ptrdiff_t>(i) * n;
    double* wi = col(i);
    const int* p0 = ancestors + offsets[i] + 1;
    const int* p1 = ancestors + offsets[i + 1];
    int r = 0;
    for (; r + 16 <= ld; r += 16) {
      __m256d a0 = _mm256_loadu_pd(wi + r), a1 = _mm256_loadu_pd(wi + r + 4);
      __m256d a2 = _mm256_loadu_pd(wi + r + 8), a3 = _mm256_loadu_pd(wi + r + 12);
      for (const int* p = p0; p < p1; ++p) {
        const __m256d l = _mm256_set1_pd(hi[*p]);
        const double* wp = col(*p) + r;
        a0 = _mm256_fnmadd_pd(l, _mm256_loadu_pd(wp), a0);
        a1 = _mm256_fnmadd_pd(l, _mm256_loadu_pd(wp + 4), a1);
        a2 = _mm256_fnmadd_pd(l, _mm256_loadu_pd(wp + 8), a2);
        a3 = _mm256_fnmadd_pd(l, _mm256_loadu_pd(wp + 12), a3);
      }
      _mm256_storeu_pd(wi + r, a0);
      _mm256_storeu_pd(wi + r + 4, a1);
      _mm256_storeu_pd(wi + r + 8, a2);
      _mm256_storeu_pd(wi + r + 12, a3);
    }
    for (; r < ld; r += 4) {
      __m256d a = _mm256_loadu_pd(wi + r);
      for (const int* p = p0; p < p1; ++p) a = _mm256_fnmadd_pd(_mm256_set1_pd(hi[*p]), _mm256_loadu_pd(col(*p) + r), a);
      _mm256_storeu_pd(wi + r, a);
    }
  }
}

void tree_ltdl_solve_rows(const MatX<double>& H, const int* ancestors, const int* offsets, const int* subtree_end,
                          MatX<double>& W) {
  static const bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  if (avx2) {
    tree_ltdl_solve_rows_avx2(H, ancestors, offsets, subtree_end, W);
  } else {
    tree_ltdl_solve_rows<double>(H, ancestors, offsets, subtree_end, W);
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
  rhs_rows.setZero(3 * ((nv + 3) / 4 * 4), nv);  // each block padded to whole 4-vectors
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
  const int nv = m.nv();
  // The right-hand sides [−∂τ/∂q −∂τ/∂v 1] as rows: the passes write the first two blocks
  // transposed as they go (entries off the tree pattern stay zero).
  MatX<T>& W = out.rhs_rows;
  W.setZero();
  const int nb = static_cast<int>(W.rows()) / 3;  // block stride
  for (int i = 0; i < nv; ++i) W(2 * nb + i, i) = T(1);
  detail::rnea_derivatives_velocity_terms(state, id, &W);                             // M, ∂τ/∂v
  detail::rnea_derivatives_acceleration_terms<T>(state, nullptr, id, external, false);  // c
  out.factor = id.mass_matrix;
  tree_ltdl_factor(out.factor, ancestors, offsets);
  out.vdot = tau - id.tau;
  tree_ltdl_solve(out.factor, ancestors, offsets, out.vdot.data());
  detail::rnea_derivatives_acceleration_terms(state, out.vdot.data(), id, external, true, &W);  // ∂τ/∂q
  tree_ltdl_solve_rows(out.factor, ancestors, offsets, out.subtree_end.data(), W);
  // Back to columns: dvdot_dq(i, j) = W(j, i); M⁻¹ is symmetric, so its block copies as is.
  const std::ptrdiff_t ld = W.rows();
  const T* w = W.data();
  T* yq = out.dvdot_dq.data();
  T* yv = out.dvdot_dv.data();
  for (int i = 0; i < nv; ++i)
    for (int j = 0; j < nv; ++j) {
      yq[static_cast<std::ptrdiff_t>(j) * nv + i] = w[i * ld + j];
      yv[static_cast<std::ptrdiff_t>(j) * nv + i] = w[i * ld + nb + j];
    }
  out.dvdot_dtau = W.middleRows(2 * nb, nv);
}

template struct ForwardDynamicsDerivatives<double>;
template void forward_dynamics_derivatives(MechanismState<double>&, const VecX<double>&,
                                           ForwardDynamicsDerivatives<double>&,
                                           std::type_identity_t<ExternalWrenches<double>>);

}  // namespace robodyn
