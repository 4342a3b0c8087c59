// PdHoldController, stance_feedforward_torque and pd_hold_gains (pd_hold.h).
#include "robodyn/sim/pd_hold.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>

#include "robodyn/common/error.h"
#include "robodyn/dynamics/dynamics_result.h"
#include "robodyn/dynamics/inverse_dynamics.h"
#include "robodyn/dynamics/mass_matrix.h"

namespace robodyn {

PdHoldController::PdHoldController(const Mechanism& mechanism, VecX<double> q_nominal, VecX<double> tau_ff,
                                   VecX<double> kp, VecX<double> kd)
    : q_nominal_(std::move(q_nominal)), tau_ff_(std::move(tau_ff)), kp_(std::move(kp)), kd_(std::move(kd)) {
  if (q_nominal_.size() != mechanism.nq() || tau_ff_.size() != mechanism.nv() || kp_.size() != mechanism.nv() ||
      kd_.size() != mechanism.nv())
    throw Error("PdHoldController: expected q_nominal of size " + std::to_string(mechanism.nq()) +
                " and tau_ff, kp, kd of size " + std::to_string(mechanism.nv()));
  for (const Joint& j : mechanism.joints())
    if (j.type == JointType::revolute || j.type == JointType::prismatic) {
      q_index_.push_back(j.q_index);
      v_index_.push_back(j.v_index);
    }
}

void PdHoldController::compute(double, MechanismState<double>& state, VecX<double>& tau) {
  if (tau.size() != kp_.size() || state.nq() != q_nominal_.size())
    throw Error("PdHoldController: made for nq = " + std::to_string(q_nominal_.size()) + ", nv = " +
                std::to_string(kp_.size()) + "; called with nq = " + std::to_string(state.nq()) + " and " +
                std::to_string(tau.size()) + " torques");
  const VecX<double>& q = state.q();
  const VecX<double>& v = state.v();
  for (std::size_t k = 0; k < q_index_.size(); ++k) {
    const int iq = q_index_[k], iv = v_index_[k];
    tau[iv] = tau_ff_[iv] + kp_[iv] * (q_nominal_[iq] - q[iq]) - kd_[iv] * v[iv];
  }
}

namespace {
// Velocity coordinates of floating joints (unactuated).
std::vector<int> unactuated_coordinates(const Mechanism& m) {
  std::vector<int> out;
  for (const Joint& j : m.joints())
    if (j.type == JointType::floating)
      for (int k = 0; k < j.nv; ++k) out.push_back(j.v_index + k);
  return out;
}
}  // namespace

VecX<double> stance_feedforward_torque(MechanismState<double>& state, const SoftContact* contact) {
  const Mechanism& m = state.mechanism();
  const VecX<double> v_saved = state.v();
  state.mutable_v().setZero();
  DynamicsResult<double> result(m);
  VecX<double> g(m.nv());
  dynamics_bias(state, result, g);
  const std::vector<int> free = unactuated_coordinates(m);
  if (free.empty() || contact == nullptr || contact->points().empty()) {
    state.set_v(v_saved);
    return g;
  }
  // Columns: generalized force Jᵀ e_d of a unit world force along axis d at each point.
  const int np = static_cast<int>(contact->points().size());
  MatX<double> JT(m.nv(), 3 * np);
  std::vector<Force<double>> w(m.num_bodies());
  VecX<double> c(m.nv());
  for (int i = 0; i < np; ++i) {
    const ContactPoint& p = contact->points()[i];
    const Transform<double>& X = state.X_WB(p.body);
    const Vec3<double> p_W = X.R * p.p_B + X.p;
    for (int d = 0; d < 3; ++d) {
      for (auto& f : w) f = Force<double>();
      w[p.body] = Force<double>::at_point(p_W, Vec3<double>::Unit(d));
      dynamics_bias(state, result, c, ExternalWrenches<double>(w));
      JT.col(3 * i + d) = g - c;  // c = g − Jᵀ f
    }
  }
  MatX<double> A(free.size(), 3 * np);
  VecX<double> b(free.size());
  for (std::size_t r = 0; r < free.size(); ++r) {
    A.row(r) = JT.row(free[r]);
    b[r] = g[free[r]];
  }
  const VecX<double> f = A.completeOrthogonalDecomposition().solve(b);  // least-norm forces
  state.set_v(v_saved);
  VecX<double> tau = g - JT * f;
  for (int r : free) tau[r] = 0.0;
  return tau;
}

void pd_hold_gains(MechanismState<double>& state, const SoftContact* contact, const PdHoldOptions& o,
                   VecX<double>& kp, VecX<double>& kd) {
  const Mechanism& m = state.mechanism();
  MatX<double> M(m.nv(), m.nv());
  mass_matrix(state, M);
  // Coordinates on the path from a contact point's body to the root.
  std::vector<bool> carries_contact(m.nv(), false);
  if (contact)
    for (const ContactPoint& p : contact->points())
      for (BodyId b = p.body; b > 0; b = m.parent_body(b))
        for (int k = 0; k < m.body_nv()[b]; ++k) carries_contact[m.body_v_index()[b] + k] = true;
  const Mat6X<double>& S = state.S_W();
  const SpatialInertia<double>& whole = state.composite_inertia_W(1);  // everything below the root body
  kp.setZero(m.nv());
  kd.setZero(m.nv());
  const double w = o.frequency;
  for (const Joint& j : m.joints()) {
    if (j.type != JointType::revolute && j.type != JointType::prismatic) continue;
    const int k = j.v_index;
    const Motion<double> s(Vec6<double>(S.col(k)));
    double inertia = M(k, k);
    if (carries_contact[k]) inertia = std::max(inertia, (whole * s).dot(s) - inertia);
    kp[k] = w * w * inertia;
    kd[k] = 2.0 * o.damping_ratio * w * inertia;
  }
  // Fastest modes of the free-floating robot under the gains: K x = λ M x. While the largest
  // λ exceeds its limit, scale down the gains of the joints that carry that mode's energy
  // (K_j x_j² above a third of the largest). Contact only adds inertia to the legs, so these
  // free-floating bounds are conservative for the stance.
  auto limit = [&](VecX<double>& K, double lambda_max) {
    for (int iter = 0; iter < 500; ++iter) {
      Eigen::GeneralizedSelfAdjointEigenSolver<MatX<double>> eig(MatX<double>(K.asDiagonal()), M);
      const int top = static_cast<int>(eig.eigenvalues().size()) - 1;
      if (eig.eigenvalues()[top] <= lambda_max) return;
      const VecX<double> energy = K.cwiseProduct(eig.eigenvectors().col(top).cwiseAbs2());
      const double peak = energy.maxCoeff();
      for (int i = 0; i < K.size(); ++i)
        if (energy[i] > peak / 3) K[i] *= 0.8;
    }
  };
  limit(kd, o.max_damping_rate);
  limit(kp, o.max_stiffness_rate);
}

PdHoldController make_pd_hold(MechanismState<double>& state, const SoftContact* contact, const PdHoldOptions& options) {
  VecX<double> kp, kd;
  pd_hold_gains(state, contact, options, kp, kd);
  return PdHoldController(state.mechanism(), state.q(), stance_feedforward_torque(state, contact), kp, kd);
}

}  // namespace robodyn
