// `robodyn dynamics <urdf> --state state.json`: every dynamics quantity at one state, with
// coordinate names. state.json: {"q": [...], "v": [...], "vdot": [...], "tau": [...]} in
// robodyn's conventions (missing v, vdot, tau are zeros; missing q is the zero configuration).
// With loop joints, v̇(τ) is the constrained forward dynamics (Baumgarte-stabilized unless
// --no-baumgarte) and the output adds λ and the constraint residual K v̇ + k; --close-loops
// projects q onto the loop constraints first. --frames NAME… adds, per frame (a body or a
// kept frame such as a merged fixed-joint link), its pose, its twist and its Jacobian in the
// three coordinates of robodyn/dynamics/frames.h.
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>

#include "apps/robodyn/command_registry.h"
#include "robodyn/common/error.h"
#include "robodyn/dynamics/dynamics.h"
#include "robodyn/dynamics/frames.h"
#include "robodyn/dynamics/loop_constraints.h"
#include "robodyn/model/joint_kinematics.h"
#include "robodyn/mjcf/model_file.h"
#include "robodyn/model/urdf_mechanism.h"
#include "robodyn/sim/state_file.h"

namespace {

using namespace robodyn;
using json = nlohmann::json;

struct DynamicsOptions {
  std::string urdf, state_file;
  std::vector<std::string> frames;
  bool floating = false, json = false, close_loops = false, no_baumgarte = false;
};

json matrix_json(const MatX<double>& M) {
  json rows = json::array();
  for (int i = 0; i < M.rows(); ++i) {
    json row = json::array();
    for (int j = 0; j < M.cols(); ++j) row.push_back(M(i, j));
    rows.push_back(row);
  }
  return rows;
}

json vector_json(const VecX<double>& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

// {name: {body, position, quaternion_wxyz, velocity: {world, body, world_aligned}, jacobian: {…}}}
json frames_json(MechanismState<double>& state, const std::vector<std::string>& names) {
  const Mechanism& m = state.mechanism();
  json out = json::object();
  Mat6X<double> J(6, m.nv());
  for (const std::string& name : names) {
    const FrameId f = find_frame_or_body(m, name);
    const Transform<double> X = frame_pose(state, f);
    json frame = {{"body", m.body(m.frame(f).body).name},
                  {"position", vector_json(X.p)},
                  {"quaternion_wxyz", vector_json(rotation_to_quaternion(X.R))}};
    for (FrameCoordinates c : {FrameCoordinates::world, FrameCoordinates::body, FrameCoordinates::world_aligned}) {
      frame["velocity"][frame_coordinates_name(c)] = vector_json(frame_velocity(state, f, c).vector());
      frame_jacobian(state, f, c, J);
      frame["jacobian"][frame_coordinates_name(c)] = matrix_json(J);
    }
    out[name] = frame;
  }
  return out;
}

void print_frames(const json& frames) {
  for (const auto& [name, f] : frames.items()) {
    std::cout << "frame " << name << " (on " << f["body"].get<std::string>() << "): position";
    for (double x : f["position"]) std::cout << " " << x;
    std::cout << " m, velocity [w; v] at its origin, world axes";
    for (double x : f["velocity"]["world_aligned"]) std::cout << " " << x;
    std::cout << "\n";
  }
}

void run_dynamics(const DynamicsOptions& o) {
  const Mechanism m = mechanism_from_file(o.urdf, {.floating = o.floating});  // MJCF (.xml) through MuJoCo
  const StateFileContents input = read_state_file(o.state_file, m);
  MechanismState<double> state(m);
  const VecX<double>& q = input.q;
  state.set_q(q);
  json closure = nullptr;
  if (o.close_loops && !m.loop_joints().empty()) {
    const LoopClosureReport r = close_loops_report(state, 1e-12, 200);
    if (!r.converged)
      throw Error("--close-loops: the loops do not close from the given q (residual " + std::to_string(r.residual) +
                  ", worst loop joint '" + r.worst_loop_joint + "')");
    closure = {{"residual", r.residual}, {"iterations", r.iterations}, {"q", vector_json(state.q())}};
  }
  state.set_v(input.v);
  const VecX<double>& vdot = input.vdot;
  const VecX<double>& tau = input.tau;
  DynamicsResult<double> result(m);
  mass_matrix_and_bias(state, result);
  VecX<double> id(m.nv());
  inverse_dynamics(state, result, vdot, id);
  forward_dynamics_aba(state, result, tau);
  json loops = nullptr;
  if (!m.loop_joints().empty()) {
    ConstrainedDynamicsWorkspace<double> w(m);
    constrained_forward_dynamics(state, result, tau, w, {.stabilize = !o.no_baumgarte});
    json names = json::array();
    for (size_t j = 0; j < m.loop_joints().size(); ++j)
      for (int r = w.row_begin[j]; r < w.row_begin[j + 1]; ++r)
        names.push_back(m.loop_joints()[j].name + "[" + std::to_string(r - w.row_begin[j]) + "]");
    const VecX<double> residual = w.K * result.vdot + w.k;
    loops = {{"baumgarte", !o.no_baumgarte},
             {"lambda_names", names},
             {"lambda", vector_json(w.lambda)},
             {"constraint_residual", vector_json(residual)},
             {"constraint_residual_norm", residual.norm()},
             {"stabilized_residual_norm", (w.K * result.vdot + w.k_s).norm()},
             {"loop_error_norm", w.e.norm()},
             {"rank", w.rank}};
    if (!closure.is_null()) loops["loop_closure"] = closure;
  }
  Mat6X<double> A_G;
  centroidal_momentum_matrix(state, A_G);
  const Vec3<double> com = center_of_mass(state);
  const json frames = o.frames.empty() ? json(nullptr) : frames_json(state, o.frames);
  // Huge but finite inputs can overflow to inf and NaN inside the algorithms: say so rather
  // than print NaN.
  const std::pair<const char*, bool> finite[] = {
      {"mass matrix", result.mass_matrix.allFinite()}, {"dynamics bias", result.bias.allFinite()},
      {"inverse dynamics", id.allFinite()},           {"forward dynamics", result.vdot.allFinite()},
      {"centroidal momentum matrix", A_G.allFinite()}, {"centre of mass", com.allFinite()}};
  for (const auto& [what, ok] : finite)
    if (!ok)
      throw Error(o.state_file + ": the " + what + " at this state is not finite (the inputs are too large: the " +
                  "computation overflowed)");
  json out = {{"q_names", m.q_names()},
              {"v_names", m.v_names()},
              {"mass_matrix", matrix_json(result.mass_matrix)},
              {"dynamics_bias", vector_json(result.bias)},
              {"inverse_dynamics", vector_json(id)},
              {"forward_dynamics", vector_json(result.vdot)},
              {"kinetic_energy", kinetic_energy(state)},
              {"potential_energy", gravitational_potential_energy(state)},
              {"center_of_mass", {com.x(), com.y(), com.z()}},
              {"centroidal_momentum_matrix", matrix_json(A_G)},
              {"loop_constraints", loops}};
  if (!frames.is_null()) out["frames"] = frames;
  if (o.json) {
    std::cout << out.dump(2) << "\n";
    return;
  }
  std::cout << std::setprecision(6);
  std::cout << "kinetic energy " << kinetic_energy(state) << " J, potential energy "
            << gravitational_potential_energy(state) << " J, centre of mass (" << com.transpose() << ") m\n";
  std::cout << std::left << std::setw(24) << "coordinate" << std::setw(16) << "bias c" << std::setw(16)
            << "tau(vdot)" << std::setw(16) << "vdot(tau)" << "M diagonal\n";
  for (int i = 0; i < m.nv(); ++i)
    std::cout << std::setw(24) << m.v_names()[i] << std::setw(16) << result.bias[i] << std::setw(16)
              << id[i] << std::setw(16) << result.vdot[i] << result.mass_matrix(i, i) << "\n";
  if (!loops.is_null()) {
    std::cout << "loop constraints (" << loops["lambda"].size() << " rows, rank " << loops["rank"].get<int>()
              << (o.no_baumgarte ? ", no Baumgarte" : ", Baumgarte PD(100, 20)") << "): |K vdot + k| "
              << loops["constraint_residual_norm"].get<double>() << ", |K vdot + k_s| "
              << loops["stabilized_residual_norm"].get<double>() << ", loop error " << loops["loop_error_norm"].get<double>()
              << "\n" << std::setw(32) << "lambda" << "value\n";
    for (size_t r = 0; r < loops["lambda"].size(); ++r)
      std::cout << std::setw(32) << loops["lambda_names"][r].get<std::string>() << loops["lambda"][r].get<double>() << "\n";
  }
  if (!frames.is_null()) print_frames(frames);
  std::cout << "(--json prints the full mass matrix and centroidal momentum matrix)\n";
}

void setup_dynamics(CLI::App& app) {
  static DynamicsOptions o;
  auto* cmd = app.add_subcommand("dynamics", "Evaluate the dynamics of a URDF model at a state");
  cmd->add_option("urdf", o.urdf, "URDF file, or MJCF (.xml) read by MuJoCo")->required();
  cmd->add_option("--state", o.state_file, "JSON file with q, v, vdot, tau")->required();
  cmd->add_flag("--floating", o.floating, "Attach the root link by a floating joint");
  cmd->add_flag("--close-loops", o.close_loops, "Project q onto the loop constraints first");
  cmd->add_flag("--no-baumgarte", o.no_baumgarte, "Constrained dynamics without Baumgarte stabilization");
  cmd->add_flag("--json", o.json, "Print one JSON document");
  cmd->add_option("--frames", o.frames, "Bodies or frames (merged links) whose pose, twist and Jacobians to print");
  cmd->callback([] { run_dynamics(o); });
}

const robodyn::cli::RegisterCommand reg{"dynamics", &setup_dynamics};

}  // namespace
