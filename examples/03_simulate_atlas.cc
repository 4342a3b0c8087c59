// Simulate Atlas standing on flat ground: the 12 zero-radius collision spheres on its feet
// touch a soft ground (Hunt–Crossley + viscoelastic Coulomb friction), and a PD hold of the
// nominal pose with the stance feed-forward keeps it up. Records the trajectory to a CSV
// file in the temporary directory.
// ROBODYN_EXAMPLE_SHORT=1 (CTest) simulates 1 s instead of 10 s.
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "robodyn/dynamics/momentum.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/sim.h"

int main() {
  using namespace robodyn;
  const double duration = std::getenv("ROBODYN_EXAMPLE_SHORT") ? 1.0 : 10.0;
  const Mechanism atlas = mechanism_from_urdf("models/atlas/atlas.urdf", {.floating = true});
  const SoftContact contact(atlas, contact_points_from_collisions(atlas), {HalfSpace::ground()},
                            atlas_contact_model());  // k = 500e3, α = 0.2, μ = 0.8, k_f = 20e3, b = 100

  MechanismState<double> state(atlas);
  set_atlas_nominal_configuration(state);  // knees 1.1, hip/ankle pitch −0.55, arms out
  place_on_ground(state, contact);         // feet at their static penetration
  PdHoldController hold = make_pd_hold(state, &contact);

  SimulationOptions<double> options;
  options.integrator = IntegratorKind::rk4;  // 3 ms is the largest step that stands
  options.integrator_options.dt = 3e-3;
  options.contact = &contact;
  options.sample_interval = 0.03;
  StandingMonitor monitor(state, &contact);
  options.on_sample = [&](double, MechanismState<double>& s) {
    monitor.update(s);
    return true;
  };
  const auto result = simulate<double>(state, duration, &hold, options);
  const std::string record = (std::filesystem::temp_directory_path() / "atlas_standing.csv").string();
  write_trajectory(record, atlas, result.trajectory);  // CSV: t, q:<name>…, v:<name>…, s:<i>…

  std::cout << "status " << simulation_status_name(result.status) << ", " << result.steps << " steps, "
            << result.final_time / result.wall_time << "x real time\n"
            << "CoM moved at most " << 1e3 * monitor.com_max_deviation() << " mm, feet slid "
            << 1e3 * monitor.max_foot_slip() << " mm; trajectory in " << record << "\n";
  return result.ok() && monitor.com_max_deviation() < 0.02 && monitor.max_foot_slip() < 1e-3 ? 0 : 1;
}
