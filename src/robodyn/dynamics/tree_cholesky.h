// Sparse LᵀDL factorization of a joint-space mass matrix and the matching solves, using
// the branch-induced sparsity of a kinematic tree: only ancestors couple, so the work is
// proportional to Σ depth² instead of n³.
// Reference: Featherstone, "Efficient factorization of the joint-space inertia matrix for
// branched kinematic trees", IJRR 24(6), 2005 (the LTDL algorithm and its back-substitution);
// also "Rigid Body Dynamics Algorithms" (2008), §6.5, Tables 6.3 and 6.4.
//
// Storage: H is n × n column-major; the factor lives in its upper triangle and diagonal:
// H(k, k) = D_k and H(i, k) = L_ki for each strict ancestor i of k (M = Lᵀ D L, L unit
// lower), so the entries of one coordinate's path sit in one column. The ancestor lists
// (Mechanism::dof_ancestors, k first) replace pointer chasing through parent indices.
#pragma once

#include <algorithm>

#include "robodyn/dynamics/singular_joint.h"
#include "robodyn/spatial/types.h"

namespace robodyn {

/// In place: H (a copy of the symmetric M) becomes the factor described above. Returns −1, or
/// the coordinate k whose pivot D_k is not positive (M singular or indefinite; H is then
/// partly factored and must not be solved with — callers throw throw_singular_coordinate).
template <typename T>
[[nodiscard]] int tree_ltdl_factor(MatX<T>& H, const int* ancestors, const int* offsets) {
  const int n = static_cast<int>(H.rows());
  T* h = H.data();
  // Pivots are compared with the largest diagonal entry of M (a zero one is exactly singular).
  T scale = T(0);
  for (int k = 0; k < n; ++k) scale = std::max(scale, h[static_cast<std::ptrdiff_t>(k) * n + k]);
  for (int k = n - 1; k >= 0; --k) {
    T* col_k = h + static_cast<std::ptrdiff_t>(k) * n;
    if (!is_positive_pivot(col_k[k], scale)) return k;
    const T inv_dk = T(1) / col_k[k];
    const int* end = ancestors + offsets[k + 1];
    for (const int* p = ancestors + offsets[k] + 1; p < end; ++p) {
      const int i = *p;
      const T a = col_k[i] * inv_dk;
      T* col_i = h + static_cast<std::ptrdiff_t>(i) * n;
      for (const int* q = p; q < end; ++q) col_i[*q] -= a * col_k[*q];  // ancestors of i = the rest of k's list
      col_k[i] = a;
    }
  }
  return -1;
}

/// In place: x ← M⁻¹ x with the factor from tree_ltdl_factor.
template <typename T>
void tree_ltdl_solve(const MatX<T>& H, const int* ancestors, const int* offsets, T* x) {
  const int n = static_cast<int>(H.rows());
  const T* h = H.data();
  for (int i = n - 1; i >= 0; --i) {  // Lᵀ y = b
    const T* col_i = h + static_cast<std::ptrdiff_t>(i) * n;
    const T xi = x[i];
    for (const int* p = ancestors + offsets[i] + 1; p < ancestors + offsets[i + 1]; ++p) x[*p] -= col_i[*p] * xi;
  }
  for (int i = 0; i < n; ++i) x[i] /= h[static_cast<std::ptrdiff_t>(i) * n + i];  // D z = y
  for (int i = 0; i < n; ++i) {  // L x = z
    const T* col_i = h + static_cast<std::ptrdiff_t>(i) * n;
    T xi = x[i];
    for (const int* p = ancestors + offsets[i] + 1; p < ancestors + offsets[i + 1]; ++p) xi -= col_i[*p] * x[*p];
    x[i] = xi;
  }
}

}  // namespace robodyn
