// A parameterized QP re-solved every 2 ms: a 1 kg puck on a table is pushed by four
// thrusters (forces 0 ≤ f_i ≤ 3 N along ±x, ±y rotated by 30°) and must follow a circle.
// Each tick, a PD law gives the desired acceleration; the QP picks thruster forces
//   minimize ‖B f − m a_des‖² + 1e-3 ‖f‖²   subject to 0 ≤ f ≤ f_max
// where a_des is a Parameter read from the simulation state. The problem is built once;
// problem.solve() only re-evaluates a_des and warm-starts from the previous active set.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "robodyn/qp/qp.h"

int main() {
  using namespace robodyn::qp;
  const bool short_run = std::getenv("ROBODYN_EXAMPLE_SHORT") != nullptr;
  const double dt = 0.002, mass = 1.0, f_max = 3.0, radius = 0.5, omega = 1.0;
  const int steps = short_run ? 1000 : 10000;

  Eigen::Vector2d position(radius, 0.0), velocity(0.0, 0.0);
  Eigen::Vector2d accel_des = Eigen::Vector2d::Zero();
  double time = 0.0;

  ProblemBuilder builder;
  Variable force = builder.add_variables(4, "f");
  auto desired = builder.add_vector_parameter(2, [&](Eigen::Ref<Eigen::VectorXd> out) {
    out = mass * accel_des;
  });
  Eigen::MatrixXd thrusters(2, 4);  // force direction of each thruster (columns)
  for (int i = 0; i < 4; ++i) {
    const double angle = 0.5235987755982988 + i * 1.5707963267948966;
    thrusters.col(i) << std::cos(angle), std::sin(angle);
  }
  builder.minimize(squared_norm(thrusters * force - desired) + 1e-3 * squared_norm(force));
  builder.add_constraint(range(0.0, force, f_max), "thrust limits");
  Problem problem(std::move(builder));

  double worst_error = 0.0;
  int saturated_steps = 0;
  for (int k = 0; k < steps; ++k) {
    const Eigen::Vector2d target(radius * std::cos(omega * time), radius * std::sin(omega * time));
    const Eigen::Vector2d target_velocity(-radius * omega * std::sin(omega * time),
                                          radius * omega * std::cos(omega * time));
    const Eigen::Vector2d target_accel = -omega * omega * target;
    accel_des = target_accel + 100.0 * (target - position) + 20.0 * (target_velocity - velocity);

    problem.solve();
    if (problem.status() != QpStatus::kOptimal) {
      std::fprintf(stderr, "step %d: %s\n", k, std::string(problem.message()).c_str());
      return 1;
    }
    const Eigen::Vector4d f = problem.value(force);
    if ((f.array() > f_max - 1e-9).any()) ++saturated_steps;
    velocity += dt * (thrusters * f) / mass;
    position += dt * velocity;
    time += dt;
    if (k > 500) worst_error = std::max(worst_error, (position - target).norm());
  }
  std::printf("%d steps of %.0f ms: worst tracking error after 1 s = %.2e m, %d saturated steps\n",
              steps, dt * 1e3, worst_error, saturated_steps);
  return worst_error < 1e-2 ? 0 : 1;
}
