// The error for a singular model (docs/models.md#physics-checks): when ABA meets a joint whose
// articulated inertia Sᵀ Iᴬ S is not positive definite, or the mass-matrix factorization a
// pivot D_k ≤ 0, the call throws robodyn::Error naming the joint instead of returning NaN.
// The test is on the scalar's value (value_of), so it costs one comparison per joint; scalars
// without a value (symbolic) are not tested.
#pragma once

#include <Eigen/Cholesky>
#include <cmath>

#include "robodyn/common/dual.h"
#include "robodyn/common/error.h"
#include "robodyn/model/mechanism.h"

namespace robodyn {

/// Pivots below this fraction of their scale are singular: rounding leaves 1e-17 where a
/// point mass on its own joint axis has exactly zero (model/mechanism_physics.cc uses the same).
inline constexpr double kSingularPivotTolerance = 1e-12;

/// false when the pivot `d` is ≤ kSingularPivotTolerance · `scale` (a singular or indefinite
/// mass matrix); `scale` is a non-negative size of what `d` came from (0: d > 0). A NaN pivot
/// passes: NaN comes from a NaN state, which the callers (the simulator) report as such.
template <typename T>
bool is_positive_pivot(const T& d, const T& scale) {
  if constexpr (requires { value_of(d); }) {
    return !(value_of(d) <= kSingularPivotTolerance * value_of(scale));
  } else {
    return true;
  }
}

/// Whether the symmetric matrix `D` has a pivot (LDLᵀ with pivoting) of magnitude at most
/// kSingularPivotTolerance · `scale`; false for scalars without a value (symbolic).
template <typename MatN, typename T>
bool has_vanishing_pivot(const MatN& D, const T& scale) {
  if constexpr (requires { value_of(scale); }) {
    using Values = Eigen::Matrix<double, MatN::RowsAtCompileTime, MatN::ColsAtCompileTime>;
    Values values(D.rows(), D.cols());
    for (Eigen::Index j = 0; j < D.cols(); ++j)
      for (Eigen::Index i = 0; i < D.rows(); ++i) values(i, j) = static_cast<double>(value_of(D(i, j)));
    const Eigen::LDLT<Values> ldlt(values);
    const double limit = kSingularPivotTolerance * static_cast<double>(value_of(scale));
    for (Eigen::Index i = 0; i < ldlt.vectorD().size(); ++i)
      if (std::abs(ldlt.vectorD()(i)) <= limit) return true;  // a NaN (diverged state) does not
    return false;
  } else {
    return false;
  }
}

/// What the throws below throw: a robodyn::Error, distinct so that the simulator can tell a
/// singular model (at the start) from a run whose state diverged into one (mid-run).
class SingularJointError : public Error {
 public:
  using Error::Error;
};

/// Throws SingularJointError "`algorithm`: joint 'NAME' (moving body 'BODY') sees a singular articulated inertia …".
[[noreturn]] void throw_singular_joint(const Mechanism& m, BodyId body, const char* algorithm);
/// The same for velocity coordinate `dof` (names the joint that owns it).
[[noreturn]] void throw_singular_coordinate(const Mechanism& m, int dof, const char* algorithm);

}  // namespace robodyn
