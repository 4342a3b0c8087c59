#include "robodyn/dynamics/loop_constraints.h"

#include <Eigen/QR>

#include "robodyn/common/error.h"
#include "robodyn/dynamics/forward_dynamics.h"
#include "robodyn/dynamics/inverse_dynamics.h"
#include "robodyn/dynamics/jacobian.h"
#include "robodyn/dynamics/tree_cholesky.h"

namespace robodyn {
namespace {

// Constraint-force subspace of a loop joint in its own frame, 6 × (6 − n_J).
Eigen::Matrix<double, 6, Eigen::Dynamic> constraint_subspace(const LoopJoint& l) {
  const Vec3<double> a = l.axis.normalized();
  // Two unit vectors completing a to an orthonormal basis.
  const Vec3<double> helper = std::abs(a.x()) < 0.9 ? Vec3<double>::UnitX() : Vec3<double>::UnitY();
  const Vec3<double> b1 = a.cross(helper).normalized(), b2 = a.cross(b1);
  Eigen::Matrix<double, 6, Eigen::Dynamic> Tj;
  switch (l.type) {
    case JointType::revolute:
      Tj.setZero(6, 5);
      Tj.block<3, 1>(0, 0) = b1;
      Tj.block<3, 1>(0, 1) = b2;
      Tj.block<3, 3>(3, 2).setIdentity();
      return Tj;
    case JointType::prismatic:
      Tj.setZero(6, 5);
      Tj.block<3, 3>(0, 0).setIdentity();
      Tj.block<3, 1>(3, 3) = b1;
      Tj.block<3, 1>(3, 4) = b2;
      return Tj;
    case JointType::fixed: return Eigen::Matrix<double, 6, 6>::Identity();
    default: throw Error("loop joint '" + l.name + "': only revolute, prismatic and fixed loop joints are supported");
  }
}

}  // namespace

int num_loop_constraints(const Mechanism& m) {
  int nc = 0;
  for (const LoopJoint& l : m.loop_joints()) nc += static_cast<int>(constraint_subspace(l).cols());
  return nc;
}

template <typename T>
void loop_constraints(MechanismState<T>& state, MatX<T>& K, VecX<T>& k, VecX<T>& e) {
  const Mechanism& m = state.mechanism();
  const int nc = num_loop_constraints(m);
  K.setZero(nc, m.nv());
  k.setZero(nc);
  e.setZero(nc);
  Mat6X<T> J;
  int row = 0;
  for (const LoopJoint& l : m.loop_joints()) {
    const Eigen::Matrix<double, 6, Eigen::Dynamic> Tj = constraint_subspace(l);
    const Transform<T> X_WJ1 = state.X_WB(l.body1) * l.X_1J.template cast<T>();
    const Transform<T> X_WJ2 = state.X_WB(l.body2) * l.X_2J.template cast<T>();
    const Motion<T>& V1 = state.V_WB(l.body1);
    const Motion<T> dV = state.V_WB(l.body2) - V1;
    const Motion<T> dA = state.bias_acceleration_W(l.body2) - state.bias_acceleration_W(l.body1) - V1.cross(dV);
    geometric_jacobian(state, l.body2, l.body1, J);  // J₂ − J₁ (shared path cancels)
    // Position error of J2 in J1: rotation vector and translation, in J1's coordinates.
    const Transform<T> X_J1J2 = X_WJ1.inverse() * X_WJ2;
    Vec6<T> err;
    err.template head<3>() = so3_log(X_J1J2.R);
    err.template tail<3>() = X_J1J2.p;
    for (int c = 0; c < Tj.cols(); ++c, ++row) {
      const Force<T> t(Vec6<T>(Tj.col(c).template cast<T>()));
      const Force<T> tW = transform(t, X_WJ1);  // force subspace column in world
      for (int i = 0; i < m.nv(); ++i)
        K(row, i) = tW.ang.dot(J.col(i).template head<3>()) + tW.lin.dot(J.col(i).template tail<3>());
      k[row] = tW.dot(dA);
      e[row] = Tj.col(c).template cast<T>().dot(err);
    }
  }
}

template <typename T>
void constrained_forward_dynamics(MechanismState<T>& state, DynamicsResult<T>& result, const VecX<T>& tau,
                                  VecX<T>& lambda, const LoopConstraintOptions& options) {
  const Mechanism& m = state.mechanism();
  mass_matrix_and_bias(state, result);
  result.factor = result.mass_matrix;
  const int* anc = m.dof_ancestors().data();
  const int* off = m.dof_ancestor_offsets().data();
  tree_ltdl_factor(result.factor, anc, off);
  VecX<T> free_vdot = tau - result.bias;
  tree_ltdl_solve(result.factor, anc, off, free_vdot.data());
  MatX<T> K;
  VecX<T> k, e;
  loop_constraints(state, K, k, e);
  if (options.stabilize) k += T(options.kd) * (K * state.v()) + T(options.kp) * e;
  // Y = M⁻¹ Kᵀ, A = K Y (PSD), λ = A⁺ (K v̇_free + k_s).
  MatX<T> Y = K.transpose();
  for (int c = 0; c < Y.cols(); ++c) tree_ltdl_solve(result.factor, anc, off, Y.col(c).data());
  const MatX<T> A = K * Y;
  const VecX<T> b = K * free_vdot + k;
  Eigen::CompleteOrthogonalDecomposition<MatX<T>> cod(A.rows(), A.cols());
  cod.setThreshold(1e-10);
  cod.compute(A);
  lambda = cod.solve(b);
  result.vdot = free_vdot - Y * lambda;
}

double close_loops(MechanismState<double>& state, double tolerance, int max_iterations) {
  const Mechanism& m = state.mechanism();
  MatX<double> K;
  VecX<double> k, e;
  double damping = 1e-6;
  state.set_v(VecX<double>::Zero(m.nv()));
  loop_constraints(state, K, k, e);
  double err = e.norm();
  for (int it = 0; it < max_iterations && err > tolerance; ++it) {
    // Only one-coordinate joints move (q̇ = v there), so K is ∂e/∂q on those columns.
    for (const Joint& j : m.joints())
      if (j.nq != 1 || j.nv != 1)
        for (int c = 0; c < j.nv; ++c) K.col(j.v_index + c).setZero();
    const MatX<double> H = K.transpose() * K + damping * MatX<double>::Identity(m.nv(), m.nv());
    const VecX<double> step = H.ldlt().solve(K.transpose() * e);
    VecX<double> q = state.q();
    for (const Joint& j : m.joints())
      if (j.nq == 1 && j.nv == 1) q[j.q_index] -= step[j.v_index];
    const VecX<double> q_old = state.q();
    state.set_q(q);
    loop_constraints(state, K, k, e);
    if (e.norm() < err) {
      err = e.norm();
      damping = std::max(damping * 0.3, 1e-12);
    } else {  // reject, damp more (Levenberg–Marquardt)
      state.set_q(q_old);
      loop_constraints(state, K, k, e);
      damping *= 10;
    }
  }
  return err;
}

template void loop_constraints(MechanismState<double>&, MatX<double>&, VecX<double>&, VecX<double>&);
template void constrained_forward_dynamics(MechanismState<double>&, DynamicsResult<double>&, const VecX<double>&,
                                           VecX<double>&, const LoopConstraintOptions&);

}  // namespace robodyn
