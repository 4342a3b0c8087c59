#include "robodyn/dynamics/forward_dynamics_jacobian_autodiff.h"

#include "robodyn/dynamics/forward_dynamics.h"
#include "robodyn/model/joint_kinematics.h"

namespace robodyn {

ForwardDynamicsJacobianAutodiff::ForwardDynamicsJacobianAutodiff(const Mechanism& mechanism)
    : state(mechanism), result(mechanism) {
  const int nv = mechanism.nv();
  dvdot_dq.setZero(nv, nv);
  dvdot_dv.setZero(nv, nv);
  dvdot_dtau.setZero(nv, nv);
  vdot.setZero(nv);
  tau.setZero(nv);
  external.resize(mechanism.num_bodies());
}

void forward_dynamics_jacobian_autodiff(const MechanismState<double>& state, const VecX<double>& tau,
                                        ForwardDynamicsJacobianAutodiff& out,
                                        ExternalWrenches<double> external) {
  const Mechanism& m = state.mechanism();
  const int nv = m.nv();
  assert(tau.size() == nv);
  MechanismState<Dual>& s = out.state;
  const VecX<double>& q = state.q();
  for (int i = 0; i < q.size(); ++i) s.mutable_q()[i] = Dual(q[i]);
  for (int i = 0; i < nv; ++i) s.mutable_v()[i] = Dual(state.v()[i]);
  for (int i = 0; i < nv; ++i) out.tau[i] = Dual(tau[i]);
  ExternalWrenches<Dual> ext;
  if (!external.empty()) {
    for (std::size_t b = 0; b < external.size(); ++b)
      out.external[b] = Force<Dual>(external[b].ang.cast<Dual>(), external[b].lin.cast<Dual>());
    ext = ExternalWrenches<Dual>(out.external.data(), external.size());
  }
  const auto column = [&](MatX<double>& J, int k) {
    forward_dynamics_aba(s, out.result, out.tau, ext);
    for (int i = 0; i < nv; ++i) J(i, k) = out.result.vdot[i].d;
  };
  // q sweeps: the tangent direction e_k of joint j's v-coordinates, as q̇ = Q(q) e_k.
  double e[6], qdot[7];
  for (const Joint& j : m.joints()) {
    for (int c = 0; c < j.nv; ++c) {
      for (int i = 0; i < j.nv; ++i) e[i] = i == c ? 1.0 : 0.0;
      velocity_to_configuration_derivative(j, q.data() + j.q_index, e, qdot);
      VecX<Dual>& qd = s.mutable_q();
      for (int i = 0; i < j.nq; ++i) qd[j.q_index + i].d = qdot[i];
      column(out.dvdot_dq, j.v_index + c);
      for (int i = 0; i < j.nq; ++i) s.mutable_q()[j.q_index + i].d = 0.0;
    }
  }
  for (int i = 0; i < nv; ++i) out.vdot[i] = out.result.vdot[i].v;
  // v sweeps (q now constant: the positions cache is kept), then τ sweeps (every cache kept).
  for (int k = 0; k < nv; ++k) {
    s.mutable_v()[k].d = 1.0;
    column(out.dvdot_dv, k);
    s.mutable_v()[k].d = 0.0;
  }
  for (int k = 0; k < nv; ++k) {
    out.tau[k].d = 1.0;
    column(out.dvdot_dtau, k);
    out.tau[k].d = 0.0;
  }
  if (nv == 0) out.vdot.setZero();
}

}  // namespace robodyn
