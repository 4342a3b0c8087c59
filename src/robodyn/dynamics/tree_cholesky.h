// Sparse LᵀDL factorization of a joint-space mass matrix and the matching solves, using
// the branch-induced sparsity of a kinematic tree: only ancestors couple, so the work is
// proportional to Σ depth² instead of n³.
// Reference: Featherstone, "Efficient factorization of the joint-space inertia matrix for
// branched kinematic trees", IJRR 24(6), 2005 (the LTDL algorithm and its back-substitution);
// also "Rigid Body Dynamics Algorithms" (2008), §6.5, Tables 6.3 and 6.4.
#pragma once

#include <vector>

#include "robodyn/spatial/types.h"

namespace robodyn {

/// In place: H (a copy of M, lower and upper parts as given) becomes the factor: H(k,k) = D_k
/// and H(k,i) = L_ki for each strict ancestor i of k (M = Lᵀ D L, L unit lower).
/// `parent[k]` is the previous coordinate on k's path to the root, −1 at the root.
template <typename T>
void tree_ltdl_factor(MatX<T>& H, const std::vector<int>& parent) {
  const int n = static_cast<int>(H.rows());
  for (int k = n - 1; k >= 0; --k) {
    const T inv_dk = T(1) / H(k, k);
    for (int i = parent[k]; i >= 0; i = parent[i]) {
      const T a = H(k, i) * inv_dk;
      for (int j = i; j >= 0; j = parent[j]) H(i, j) -= a * H(k, j);
      H(k, i) = a;
    }
  }
}

/// In place: x ← M⁻¹ x with the factor from tree_ltdl_factor.
template <typename T>
void tree_ltdl_solve(const MatX<T>& H, const std::vector<int>& parent, T* x) {
  const int n = static_cast<int>(H.rows());
  for (int i = n - 1; i >= 0; --i)  // Lᵀ y = b
    for (int j = parent[i]; j >= 0; j = parent[j]) x[j] -= H(i, j) * x[i];
  for (int i = 0; i < n; ++i) x[i] /= H(i, i);  // D z = y
  for (int i = 0; i < n; ++i)  // L x = z
    for (int j = parent[i]; j >= 0; j = parent[j]) x[i] -= H(i, j) * x[j];
}

}  // namespace robodyn
