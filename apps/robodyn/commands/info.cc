// `robodyn info <urdf>`: a model summary (bodies, joints, loop joints, coordinates, mass,
// centre of mass) and a few dynamics timings on random states; `--close-loops` projects the
// zero configuration onto the loop constraints and reports the residual.
#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>

#include "apps/robodyn/command_registry.h"
#include "robodyn/dynamics/dynamics.h"
#include "robodyn/dynamics/loop_constraints.h"
#include "robodyn/mjcf/model_file.h"
#include "robodyn/model/urdf_mechanism.h"

namespace {

using namespace robodyn;
using json = nlohmann::json;

struct InfoOptions {
  std::string urdf;
  bool floating = false;
  bool keep_fixed = false;
  bool json = false;
  bool close_loops = false;
  int timing_samples = 2000;
};

// Median over batches of the time per call [µs]; each call starts from a new random state.
template <typename F>
double median_us(MechanismState<double>& state, int samples, F&& f) {
  std::mt19937 rng(1);
  std::vector<VecX<double>> qs, vs;
  for (int i = 0; i < 64; ++i) {
    set_random_state(state, rng);
    qs.push_back(state.q());
    vs.push_back(state.v());
  }
  std::vector<double> batch;
  const int per_batch = std::min(64, samples);
  for (int b = 0; b < std::max(1, samples / per_batch); ++b) {
    double total = 0;
    for (int i = 0; i < per_batch; ++i) {
      state.mutable_q() = qs[i];
      state.mutable_v() = vs[i];
      const auto t0 = std::chrono::steady_clock::now();
      f();
      total += std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    }
    batch.push_back(total / per_batch);
  }
  std::nth_element(batch.begin(), batch.begin() + batch.size() / 2, batch.end());
  return batch[batch.size() / 2];
}

// The timings of `info` (an empty object with --timing-samples 0: nothing is evaluated or
// allocated, so a huge model is summarized in time and memory linear in its size).
json dynamics_timings(const Mechanism& m, MechanismState<double>& state, int samples) {
  json timings = json::object();
  if (samples <= 0) return timings;
  DynamicsResult<double> result(m);
  VecX<double> tau = VecX<double>::Zero(m.nv()), out(m.nv());
  timings["mass_matrix_us"] = median_us(state, samples, [&] { mass_matrix(state, result.mass_matrix); });
  timings["dynamics_bias_us"] = median_us(state, samples, [&] { dynamics_bias(state, result, out); });
  timings["inverse_dynamics_us"] = median_us(state, samples, [&] { inverse_dynamics(state, result, tau, out); });
  timings["forward_dynamics_aba_us"] = median_us(state, samples, [&] { forward_dynamics_aba(state, result, tau); });
  if (!m.loop_joints().empty()) {
    ConstrainedDynamicsWorkspace<double> w(m);
    timings["constrained_forward_dynamics_us"] =
        median_us(state, samples, [&] { constrained_forward_dynamics(state, result, tau, w); });
  }
  return timings;
}

void run_info(const InfoOptions& o) {
  UrdfMechanismOptions options;
  options.floating = o.floating;
  options.merge_fixed_joints = !o.keep_fixed;
  const Mechanism m = mechanism_from_file(o.urdf, options);  // MJCF (.xml) through MuJoCo
  MechanismState<double> state(m);
  const Vec3<double> com = center_of_mass(state);
  const json timings = dynamics_timings(m, state, o.timing_samples);
  json loops = json::array();
  for (const LoopJoint& l : m.loop_joints())
    loops.push_back({{"name", l.name}, {"type", joint_type_name(l.type)}, {"body1", m.body(l.body1).name},
                     {"body2", m.body(l.body2).name}});
  json closure = nullptr;
  if (!m.loop_joints().empty()) {
    if (o.close_loops) {
      state.set_zero();
      const LoopClosureReport r = close_loops_report(state, 1e-12, 200);
      closure = {{"residual", r.residual}, {"iterations", r.iterations}, {"converged", r.converged},
                 {"worst_loop_joint", r.worst_loop_joint}, {"worst_error", r.worst_error}};
    }
  }
  json bodies = json::array(), joints = json::array();
  for (const Body& b : m.bodies())
    bodies.push_back({{"name", b.name}, {"mass", b.inertia.mass},
                      {"joint", b.joint >= 0 ? json(m.joint(b.joint).name) : json(nullptr)}});
  for (const Joint& j : m.joints())
    joints.push_back({{"name", j.name}, {"type", joint_type_name(j.type)},
                      {"parent", m.body(j.parent).name}, {"child", m.body(j.child).name},
                      {"nq", j.nq}, {"nv", j.nv}});
  json doc = {{"name", m.name()}, {"urdf", o.urdf}, {"floating", o.floating},
              {"num_bodies", m.num_bodies()}, {"num_joints", m.num_joints()},
              {"nq", m.nq()}, {"nv", m.nv()}, {"total_mass", m.total_mass()},
              {"center_of_mass", {com.x(), com.y(), com.z()}},
              {"q_names", m.q_names()}, {"v_names", m.v_names()},
              {"bodies", bodies}, {"joints", joints}, {"num_loop_joints", m.loop_joints().size()},
              {"num_loop_constraints", num_loop_constraints(m)}, {"loop_joints", loops},
              {"loop_closure", closure}, {"timings", timings},
              {"warnings", m.warnings()}};
  if (o.json) {
    std::cout << doc.dump(2) << "\n";
    return;
  }
  std::cout << std::fixed << std::setprecision(4);
  std::cout << m.name() << " (" << o.urdf << ")" << (o.floating ? ", floating base" : "") << "\n"
            << "  bodies " << m.num_bodies() << " (world included), joints " << m.num_joints()
            << ", nq " << m.nq() << ", nv " << m.nv() << "\n"
            << "  total mass " << m.total_mass() << " kg, centre of mass at zero configuration ("
            << com.x() << ", " << com.y() << ", " << com.z() << ") m\n  joints:\n";
  for (const Joint& j : m.joints())
    std::cout << "    " << std::left << std::setw(28) << j.name << std::setw(10) << joint_type_name(j.type)
              << m.body(j.parent).name << " -> " << m.body(j.child).name << "\n";
  if (!m.loop_joints().empty()) {
    std::cout << "  loop joints: " << m.loop_joints().size() << " (" << num_loop_constraints(m) << " constraint rows)\n";
    for (const LoopJoint& l : m.loop_joints())
      std::cout << "    " << std::setw(28) << l.name << std::setw(10) << joint_type_name(l.type) << m.body(l.body1).name
                << " <-> " << m.body(l.body2).name << "\n";
  }
  if (!closure.is_null()) {
    std::cout << std::scientific << std::setprecision(3) << "  loop closure from the zero configuration: residual "
              << closure["residual"].get<double>() << " after " << closure["iterations"].get<int>() << " iterations"
              << (closure["converged"].get<bool>() ? "" : " (not closed; worst loop joint " +
                                                          closure["worst_loop_joint"].get<std::string>() + ")")
              << "\n" << std::fixed << std::setprecision(4);
  }
  std::cout << "  q: ";
  for (const auto& n : m.q_names()) std::cout << n << " ";
  std::cout << "\n  v: ";
  for (const auto& n : m.v_names()) std::cout << n << " ";
  if (timings.empty()) {
    std::cout << "\n  timings: skipped (--timing-samples 0)\n";
  } else {
    std::cout << "\n  timings (median per call, new random state each call):\n";
    for (auto& [k, v] : timings.items()) std::cout << "    " << std::setw(34) << k << v.get<double>() << "\n";
  }
  for (const auto& w : m.warnings()) std::cerr << "warning: " << w << "\n";
}

void setup_info(CLI::App& app) {
  static InfoOptions o;
  auto* cmd = app.add_subcommand("info", "Summarize a URDF or MJCF model: bodies, joints, coordinates, mass, timings");
  cmd->add_option("urdf", o.urdf, "URDF file, or MJCF (.xml) read by MuJoCo")->required()->check(CLI::ExistingFile);
  cmd->add_flag("--floating", o.floating, "Attach the root link by a floating joint");
  cmd->add_flag("--keep-fixed-joints", o.keep_fixed, "Do not merge fixed joints");
  cmd->add_option("--timing-samples", o.timing_samples, "Calls per timing (0: skip)")->check(CLI::NonNegativeNumber);
  cmd->add_flag("--close-loops", o.close_loops,
                 "Project the zero configuration onto the loop constraints and report the residual");
  cmd->add_flag("--json", o.json, "Print one JSON document");
  cmd->callback([] { run_info(o); });
}

const robodyn::cli::RegisterCommand reg{"info", &setup_info};

}  // namespace
