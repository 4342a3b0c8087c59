// Loop constraints, constrained forward dynamics and loop closure (loop_constraints.h).
// Reference: Featherstone, "Rigid Body Dynamics Algorithms" (2008), ch. 8 (§8.3 Baumgarte
// stabilization, §8.5 the sparse "K M⁻¹ Kᵀ" solve with the tree factorization of §6.5).
#include "robodyn/dynamics/loop_constraints.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "robodyn/common/error.h"
#include "robodyn/dynamics/inverse_dynamics.h"
#include "robodyn/dynamics/mimic_constraints.h"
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
    case JointType::planar:  // rotation about in-plane axes and motion along the normal
      Tj.setZero(6, 3);
      Tj.block<3, 1>(0, 0) = b1;
      Tj.block<3, 1>(0, 1) = b2;
      Tj.block<3, 1>(3, 2) = a;
      return Tj;
    case JointType::spherical:
      Tj.setZero(6, 3);
      Tj.block<3, 3>(3, 0).setIdentity();
      return Tj;
    case JointType::fixed: return Eigen::Matrix<double, 6, 6>::Identity();
    case JointType::floating: return Eigen::Matrix<double, 6, Eigen::Dynamic>(6, 0);
  }
  throw Error("loop joint '" + l.name + "': unknown joint type");
}

// Velocity coordinates on the path from `body` to the root, marked in `on`.
void mark_path(const Mechanism& m, BodyId body, std::vector<char>& on) {
  for (BodyId b = body; b > 0; b = m.parent_body(b))
    for (int k = 0; k < m.body_nv()[b]; ++k) on[m.body_v_index()[b] + k] = 1;
}

int pair_index(int a, int b) { return b * (b + 1) / 2 + a; }  // a ≤ b

}  // namespace

int num_loop_constraints(const Mechanism& m) {
  int nc = 0;
  for (const LoopJoint& l : m.loop_joints()) nc += static_cast<int>(constraint_subspace(l).cols());
  return nc + static_cast<int>(m.mimic_joints().size());
}

template <typename T>
ConstrainedDynamicsWorkspace<T>::ConstrainedDynamicsWorkspace(const Mechanism& m) {
  const int nv = m.nv();
  row_begin.push_back(0);
  for (const LoopJoint& l : m.loop_joints()) {
    T_J.push_back(constraint_subspace(l));
    row_begin.push_back(row_begin.back() + static_cast<int>(T_J.back().cols()));
    std::vector<char> on1(nv, 0), on2(nv, 0);
    mark_path(m, l.body1, on1);
    mark_path(m, l.body2, on2);
    std::vector<int> dofs;
    std::vector<std::pair<int, double>> cols;
    for (int i = 0; i < nv; ++i) {
      if (on1[i] || on2[i]) dofs.push_back(i);
      if (on1[i] != on2[i]) cols.emplace_back(i, on2[i] ? 1.0 : -1.0);  // shared ancestors cancel
    }
    path_dofs.push_back(std::move(dofs));
    k_cols.push_back(std::move(cols));
  }
  add_mimic_groups(m, *this);  // one-row groups after the loop joints'
  const int nl = static_cast<int>(row_begin.size()) - 1;
  shared.resize(static_cast<size_t>(nl) * (nl + 1) / 2);
  for (int b = 0; b < nl; ++b)
    for (int a = 0; a <= b; ++a)
      std::set_intersection(path_dofs[a].begin(), path_dofs[a].end(), path_dofs[b].begin(), path_dofs[b].end(),
                            std::back_inserter(shared[pair_index(a, b)]));
  nc = row_begin.back();
  K.setZero(nc, nv);
  k.setZero(nc);
  e.setZero(nc);
  k_s.setZero(nc);
  lambda.setZero(nc);
  free_vdot.setZero(nv);
  Zt.setZero(nv, nc);
  A.setZero(nc, nc);
  L.setZero(nc, nc);
  d.setZero(nc);
  y.setZero(nc);
  rhs.setZero(nv);
  scale.setZero(nv);
  pivot.assign(nc, -1);
  chosen.assign(nc, 0);
  candidates.assign(nc, -1);
  for (int j = 0; j < nl; ++j)
    for (int r = row_begin[j]; r < row_begin[j + 1]; ++r) row_loop.push_back(j);
}

template <typename T>
void loop_constraints(MechanismState<T>& state, ConstrainedDynamicsWorkspace<T>& w) {
  const Mechanism& m = state.mechanism();
  mimic_constraints(state, w);
  const Mat6X<T>& S = state.S_W();
  for (size_t j = 0; j < m.loop_joints().size(); ++j) {
    const LoopJoint& l = m.loop_joints()[j];
    const auto& Tj = w.T_J[j];
    const Transform<T> X_WJ1 = state.X_WB(l.body1) * l.X_1J.template cast<T>();
    const Transform<T> X_WJ2 = state.X_WB(l.body2) * l.X_2J.template cast<T>();
    const Motion<T>& V1 = state.V_WB(l.body1);
    const Motion<T> dV = state.V_WB(l.body2) - V1;
    const Motion<T> dA = state.bias_acceleration_W(l.body2) - state.bias_acceleration_W(l.body1) - V1.cross(dV);
    // Position error of J2 in J1: rotation vector and translation, in J1's coordinates.
    const Transform<T> X_J1J2 = X_WJ1.inverse() * X_WJ2;
    Vec6<T> err;
    err.template head<3>() = so3_log(X_J1J2.R);
    err.template tail<3>() = X_J1J2.p;
    for (int c = 0, row = w.row_begin[j]; c < Tj.cols(); ++c, ++row) {
      const Force<T> tW = transform(Force<T>(Vec6<T>(Tj.col(c).template cast<T>())), X_WJ1);  // in world
      w.K.row(row).setZero();
      for (const auto& [i, sign] : w.k_cols[j])
        w.K(row, i) = T(sign) * (tW.ang.dot(S.col(i).template head<3>()) + tW.lin.dot(S.col(i).template tail<3>()));
      w.k[row] = tW.dot(dA);
      w.e[row] = Tj.col(c).template cast<T>().dot(err);
    }
  }
}

template <typename T>
void loop_constraints(MechanismState<T>& state, MatX<T>& K, VecX<T>& k, VecX<T>& e) {
  ConstrainedDynamicsWorkspace<T> w(state.mechanism());
  loop_constraints(state, w);
  K = w.K;
  k = w.k;
  e = w.e;
}

template <typename T>
void constrained_forward_dynamics(MechanismState<T>& state, DynamicsResult<T>& result, const VecX<T>& tau,
                                  ConstrainedDynamicsWorkspace<T>& w, const LoopConstraintOptions& options,
                                  std::type_identity_t<ExternalWrenches<T>> external) {
  using std::sqrt;
  const Mechanism& m = state.mechanism();
  const int nv = m.nv(), nc = w.nc, nl = static_cast<int>(w.row_begin.size()) - 1;  // loop joints, then mimics
  const int* anc = m.dof_ancestors().data();
  const int* off = m.dof_ancestor_offsets().data();
  mass_matrix_and_bias(state, result, external);
  result.factor = result.mass_matrix;
  if (const int k = tree_ltdl_factor(result.factor, anc, off); k >= 0) throw_singular_coordinate(m, k, "constrained_forward_dynamics");
  w.free_vdot = tau - result.bias;
  tree_ltdl_solve(result.factor, anc, off, w.free_vdot.data());
  loop_constraints(state, w);
  w.k_s = w.k;
  if (options.stabilize) {
    w.k_s.noalias() += T(options.kd) * (w.K * state.v());
    w.k_s.noalias() += T(options.kp) * w.e;
  }
  // Zᵀ columns: Lᵀ y = Kᵀ row (tree_ltdl_solve's first sweep, only along the loop's paths,
  // which are closed under ancestors), then D^{-1/2}.
  const T* H = result.factor.data();
  for (int i = 0; i < nv; ++i) w.scale[i] = T(1) / sqrt(H[static_cast<std::ptrdiff_t>(i) * nv + i]);
  for (int j = 0; j < nl; ++j) {
    const std::vector<int>& dofs = w.path_dofs[j];
    for (int r = w.row_begin[j]; r < w.row_begin[j + 1]; ++r) {
      T* z = w.Zt.col(r).data();
      for (int i : dofs) z[i] = w.K(r, i);
      for (auto it = dofs.rbegin(); it != dofs.rend(); ++it) {
        const int i = *it;
        const T* col_i = H + static_cast<std::ptrdiff_t>(i) * nv;
        for (const int* p = anc + off[i] + 1; p < anc + off[i + 1]; ++p) z[*p] -= col_i[*p] * z[i];
      }
      for (int i : dofs) z[i] *= w.scale[i];
    }
  }
  // Diagonal of A = Z Zᵀ first: a row whose pivot starts below the threshold can never be
  // chosen (pivots only shrink), so it is left out of A and of the factorization. These are
  // the rows a mechanism satisfies identically (a planar linkage's out-of-plane rows: 126 of
  // the Strandbeest's 210).
  T d_max = T(0);
  for (int r = 0; r < nc; ++r) {
    T s = T(0);
    for (int i : w.path_dofs[w.row_loop[r]]) s += w.Zt(i, r) * w.Zt(i, r);
    w.d[r] = s;
    if (s > d_max) d_max = s;
  }
  const T threshold = T(options.rank_tolerance) * d_max;
  int n_candidates = 0;
  for (int r = 0; r < nc; ++r) {
    w.chosen[r] = w.d[r] > threshold ? 0 : 2;  // 2: never a candidate
    if (!w.chosen[r]) w.candidates[n_candidates++] = r;
  }
  // A, lower triangle, among candidates only, summing over coordinates the two loops share.
  for (int b = 0; b < nl; ++b)
    for (int a = 0; a <= b; ++a) {
      const std::vector<int>& common = w.shared[pair_index(a, b)];
      for (int rb = w.row_begin[b]; rb < w.row_begin[b + 1]; ++rb) {
        if (w.chosen[rb]) continue;
        for (int ra = w.row_begin[a]; ra < w.row_begin[a + 1] && ra <= rb; ++ra) {
          if (w.chosen[ra]) continue;
          T s = T(0);
          for (int i : common) s += w.Zt(i, ra) * w.Zt(i, rb);
          w.A(rb, ra) = s;
        }
      }
    }
  // Cholesky with diagonal pivoting (Golub & Van Loan §4.2.8), stopped at the numerical rank.
  int rank = 0;
  for (int j = 0; n_candidates > 0; ++j) {
    int best = 0;
    for (int c = 1; c < n_candidates; ++c)
      if (w.d[w.candidates[c]] > w.d[w.candidates[best]]) best = c;
    const int p = w.candidates[best];
    if (!(w.d[p] > threshold)) break;
    w.candidates[best] = w.candidates[--n_candidates];
    w.chosen[p] = 1;
    w.pivot[j] = p;
    const T ljj = sqrt(w.d[p]);
    w.L(p, j) = ljj;
    const T* Lp = w.L.row(p).data();
    for (int c = 0; c < n_candidates; ++c) {
      const int i = w.candidates[c];
      const T* Li = w.L.row(i).data();
      T s = i > p ? w.A(i, p) : w.A(p, i);
      for (int k = 0; k < j; ++k) s -= Li[k] * Lp[k];
      w.L(i, j) = s / ljj;
      w.d[i] -= w.L(i, j) * w.L(i, j);
    }
    rank = j + 1;
  }
  w.rank = rank;
  // A_CC λ_C = K_C v̇_free + k_s,C on the chosen rows; λ = 0 on the others.
  for (int j = 0; j < rank; ++j) {
    const int p = w.pivot[j];
    T s = w.K.row(p).dot(w.free_vdot) + w.k_s[p];
    for (int c = 0; c < j; ++c) s -= w.L(p, c) * w.y[c];
    w.y[j] = s / w.L(p, j);
  }
  w.lambda.setZero();
  for (int j = rank - 1; j >= 0; --j) {
    const int p = w.pivot[j];
    T s = w.y[j];
    for (int c = j + 1; c < rank; ++c) s -= w.L(w.pivot[c], j) * w.lambda[w.pivot[c]];
    w.lambda[p] = s / w.L(p, j);
  }
  w.rhs.noalias() = w.K.transpose() * w.lambda;
  tree_ltdl_solve(result.factor, anc, off, w.rhs.data());
  result.vdot = w.free_vdot - w.rhs;
}

template <typename T>
void constrained_forward_dynamics(MechanismState<T>& state, DynamicsResult<T>& result, const VecX<T>& tau,
                                  VecX<T>& lambda, const LoopConstraintOptions& options) {
  ConstrainedDynamicsWorkspace<T> w(state.mechanism());
  constrained_forward_dynamics(state, result, tau, w, options);
  lambda = w.lambda;
}

LoopClosureReport close_loops_report(MechanismState<double>& state, double tolerance, int max_iterations) {
  const Mechanism& m = state.mechanism();
  ConstrainedDynamicsWorkspace<double> w(m);
  LoopClosureReport report;
  double damping = 1e-6;
  state.set_v(VecX<double>::Zero(m.nv()));
  loop_constraints(state, w);
  double err = w.e.norm();
  for (; report.iterations < max_iterations && err > tolerance; ++report.iterations) {
    // Only one-coordinate joints move (q̇ = v there), so K is ∂e/∂q on those columns.
    for (const Joint& j : m.joints())
      if (j.nq != 1 || j.nv != 1)
        for (int c = 0; c < j.nv; ++c) w.K.col(j.v_index + c).setZero();
    const MatX<double> H = w.K.transpose() * w.K + damping * MatX<double>::Identity(m.nv(), m.nv());
    const VecX<double> step = H.ldlt().solve(w.K.transpose() * w.e);
    VecX<double> q = state.q();
    for (const Joint& j : m.joints())
      if (j.nq == 1 && j.nv == 1) q[j.q_index] -= step[j.v_index];
    const VecX<double> q_old = state.q();
    state.set_q(q);
    loop_constraints(state, w);
    if (w.e.norm() < err) {
      err = w.e.norm();
      damping = std::max(damping * 0.3, 1e-12);
    } else {  // reject, damp more (Levenberg–Marquardt)
      state.set_q(q_old);
      loop_constraints(state, w);
      damping *= 10;
      if (damping > 1e12) break;  // no descent direction left: the loops cannot close from here
    }
  }
  report.residual = err;
  report.converged = err <= tolerance;
  for (size_t j = 0; j + 1 < w.row_begin.size(); ++j) {
    const double ej = w.e.segment(w.row_begin[j], w.row_begin[j + 1] - w.row_begin[j]).norm();
    if (ej >= report.worst_error) report.worst_error = ej, report.worst_loop_joint = constraint_group_name(m, static_cast<int>(j));
  }
  return report;
}

double close_loops(MechanismState<double>& state, double tolerance, int max_iterations) {
  return close_loops_report(state, tolerance, max_iterations).residual;
}

#define ROBODYN_INSTANTIATE_LOOPS(T)                                                                      \
  template struct ConstrainedDynamicsWorkspace<T>;                                                        \
  template void loop_constraints(MechanismState<T>&, ConstrainedDynamicsWorkspace<T>&);                   \
  template void loop_constraints(MechanismState<T>&, MatX<T>&, VecX<T>&, VecX<T>&);                       \
  template void constrained_forward_dynamics(MechanismState<T>&, DynamicsResult<T>&, const VecX<T>&,      \
                                             ConstrainedDynamicsWorkspace<T>&, const LoopConstraintOptions&, \
                                             std::type_identity_t<ExternalWrenches<T>>);                  \
  template void constrained_forward_dynamics(MechanismState<T>&, DynamicsResult<T>&, const VecX<T>&,      \
                                             VecX<T>&, const LoopConstraintOptions&);
ROBODYN_INSTANTIATE_LOOPS(double)
ROBODYN_INSTANTIATE_LOOPS(Dual)
#undef ROBODYN_INSTANTIATE_LOOPS

}  // namespace robodyn
