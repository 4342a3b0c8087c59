// Assembling a different controller from the control module's pieces: Atlas bolted to the
// world by its pelvis reaches with its left hand to a point 15 cm away. One weighted point-
// acceleration task (PD toward the target), weak posture tasks on every joint, and the
// regularization; no contacts, so there is no wrench balance. The QP runs at 300 Hz.
#include <cstdio>
#include <cstdlib>
#include <memory>

#include "robodyn/control/control.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/sim.h"

int main() {
  using namespace robodyn;
  const double duration = std::getenv("ROBODYN_EXAMPLE_SHORT") ? 1.5 : 3.0;
  const Mechanism atlas = mechanism_from_urdf("models/atlas/atlas.urdf");  // fixed pelvis
  MechanismState<double> state(atlas);
  set_atlas_nominal_configuration(state);
  const VecX<double> q_nominal = state.q();

  const BodyId hand = atlas.find_body("l_hand");
  const Vec3<double> grip(0.0, 0.1, 0.0);  // a point in the hand frame
  const Vec3<double> start = state.X_WB(hand).R * grip + state.X_WB(hand).p;
  const Vec3<double> target = start + Vec3<double>(0.10, 0.05, 0.10);

  control::MomentumBasedController qp(atlas);
  auto reach = std::make_shared<control::PointAccelerationTask>(atlas, hand, grip);
  qp.add_task(reach, 1.0);
  std::vector<std::shared_ptr<control::JointAccelerationTask>> posture;
  for (JointId j = 0; j < atlas.num_joints(); ++j) {
    if (atlas.joint(j).nv != 1) continue;
    posture.push_back(std::make_shared<control::JointAccelerationTask>(atlas, j));
    qp.add_task(posture.back(), 1e-3);
  }
  const control::PdGains hand_gains = control::PdGains::critically_damped(60.0);
  const control::PdGains posture_gains = control::PdGains::critically_damped(20.0);
  FunctionController<double> reaching([&](double t, MechanismState<double>& s, VecX<double>& tau) {
    const Transform<double>& X = s.X_WB(hand);
    const Vec3<double> p = X.R * grip + X.p;
    const Vec3<double> p_dot = s.V_WB(hand).lin + s.V_WB(hand).ang.cross(p);  // point velocity
    reach->set_desired(control::pd(hand_gains, Vec3<double>(target - p), Vec3<double>(-p_dot)));
    for (auto& task : posture) {
      const Joint& j = atlas.joint(task->joint());
      task->set_desired(control::pd(posture_gains, q_nominal[j.q_index] - s.q()[j.q_index], -s.v()[j.v_index]));
    }
    qp.compute(t, s, tau);
  });
  PeriodicController<double> at_300Hz(1.0 / 300.0, reaching, atlas.nv());

  SimulationOptions<double> options;
  options.integrator = IntegratorKind::rk4;
  options.integrator_options.dt = 1e-3;
  const auto result = simulate(state, duration, &at_300Hz, options);
  const Vec3<double> p = state.X_WB(hand).R * grip + state.X_WB(hand).p;
  std::printf("%s: hand %.1f mm from the target after %.1f s (started %.1f mm away), %ld QP fallbacks\n",
              simulation_status_name(result.status), 1e3 * (p - target).norm(), result.final_time,
              1e3 * (start - target).norm(), qp.fallbacks());
  return result.ok() && (p - target).norm() < 5e-3 && qp.fallbacks() == 0 ? 0 : 1;
}
