#include "robodyn/sim/strandbeest.h"

#include <cmath>
#include <limits>

#include "robodyn/common/error.h"
#include "robodyn/dynamics/loop_constraints.h"

namespace robodyn {

std::vector<ContactPoint> strandbeest_feet(const Mechanism& m) {
  std::vector<ContactPoint> feet;
  for (BodyId b = 1; b < m.num_bodies(); ++b)
    if (m.body(b).name.find("bars_g_h_i") != std::string::npos)
      feet.push_back({m.body(b).name, b, Vec3<double>(0, 0, 0.49)});
  return feet;
}

void set_strandbeest_start_configuration(MechanismState<double>& state, const std::vector<ContactPoint>& feet) {
  const Mechanism& m = state.mechanism();
  VecX<double> q = state.q();
  for (const Joint& j : m.joints())
    if (j.nq == 1 && std::isfinite(j.limits.position_lower[0]) && std::isfinite(j.limits.position_upper[0]))
      q[j.q_index] = 0.5 * (j.limits.position_lower[0] + j.limits.position_upper[0]);
  state.set_q(q);
  const double residual = close_loops(state, 1e-12, 200);
  if (!(residual < 1e-9)) throw Error("Strandbeest start: the loops do not close (residual " + std::to_string(residual) + ")");
  const Joint* base = m.floating_base();
  if (!base || feet.empty()) return;
  double z_min = std::numeric_limits<double>::infinity();
  for (const ContactPoint& f : feet) z_min = std::min(z_min, state.X_WB(f.body).transform_point(f.p_B).z());
  q = state.q();
  q[base->q_index + 6] -= z_min;  // floating q = [quaternion; position]: z is entry 6
  state.set_q(q);
  state.mutable_v().setZero();
}

FunctionController<double> strandbeest_crank_motor(const Mechanism& m, double speed, double gain) {
  const int crank = m.joint(m.find_joint("joint_crossbar_crank")).v_index;
  return FunctionController<double>([crank, speed, gain](double, MechanismState<double>& s, VecX<double>& tau) {
    tau[crank] = -gain * (s.v()[crank] - speed);
  });
}

}  // namespace robodyn
