// ScenarioRunner (scenario_runner.h): the per-worker scene and controller, and one run.
#include "robodyn/batch/scenario_runner.h"

#include <cmath>
#include <exception>

#include "robodyn/common/error.h"
#include "robodyn/control/standing_controller.h"
#include "robodyn/dynamics/momentum.h"
#include "robodyn/scenarios/atlas_scene.h"
#include "robodyn/sim/disturbance.h"
#include "robodyn/sim/effort_limits.h"
#include "robodyn/sim/pd_hold.h"
#include "robodyn/sim/standing.h"

namespace robodyn::batch {

SoftContactModel ContactSettings::model() const {
  return {{.k = stiffness, .alpha = damping, .n = exponent},
          {.mu = mu, .k = tangential_stiffness, .b = tangential_damping}};
}

// The reusable part of a run, for one (model, contact law, controller settings).
struct ScenarioRunner::Rig {
  Rig(const std::string& urdf_path, const ContactSettings& contact_settings,
      const ControllerSettings& controller_settings)
      : urdf(urdf_path),
        contact(contact_settings),
        settings(controller_settings),
        scene(urdf_path.empty() ? scenarios::default_atlas_urdf() : urdf_path,
              contact_settings.model()),
        state(scene.mechanism) {
    state.resize_s(scene.contact.num_states());
    if (settings.name == "qp") {
      control::StandingControllerOptions o;
      o.pelvis = settings.pelvis;
      o.feet = settings.feet;
      o.com_stiffness = settings.com_kp;  // the DCM law's CoM error stiffness
      o.pelvis_orientation = control::PdGains::critically_damped(settings.pelvis_kp);
      o.posture = {settings.posture_kp, settings.posture_kd};
      o.mu = settings.mu;
      auto qp = std::make_unique<control::StandingController>(
          scene.mechanism, scene.contact.points(), scene.state, o);
      standing = qp.get();
      controller = std::move(qp);
    } else if (settings.name == "pd-hold") {
      controller = std::make_unique<PdHoldController>(
          make_pd_hold(scene.state, &scene.contact, {.frequency = settings.pd_frequency}));
    } else {
      throw Error("controller '" + settings.name + "'; expected one of: qp, pd-hold");
    }
  }
  bool serves(const Scenario& s) const {
    return s.urdf == urdf && s.contact == contact && s.controller == settings;
  }

  std::string urdf;
  ContactSettings contact;
  ControllerSettings settings;
  scenarios::AtlasScene scene;     // its state is the nominal stance, never simulated
  MechanismState<double> state;    // the state each run simulates
  std::unique_ptr<Controller<double>> controller;
  control::StandingController* standing = nullptr;  // the controller, when it has a history
};

ScenarioRunner::ScenarioRunner() = default;
ScenarioRunner::~ScenarioRunner() = default;

ScenarioRunner::Rig& ScenarioRunner::rig_for(const Scenario& s) {
  if (!rig_ || !rig_->serves(s)) {
    rig_.reset();  // a failed build must not leave the previous rig looking valid
    rig_ = std::make_unique<Rig>(s.urdf, s.contact, s.controller);
    ++rigs_built_;
  }
  return *rig_;
}

namespace {

void check_scenario(const Scenario& s, const Mechanism& m) {
  auto finite_in = [](double x, double lo, double hi) { return std::isfinite(x) && x >= lo && x <= hi; };
  if (!finite_in(s.duration, 0, 86400)) throw Error("duration must be in [0, 86400] s");
  if (!(s.controller.rate > 0 && s.controller.rate <= 1e4))
    throw Error("controller rate must be in (0, 10000] Hz");
  if (!finite_in(s.dt, 0, 1)) throw Error("dt must be in [0, 1] s (0: half a controller period)");
  if (!finite_in(s.sample_interval, 1e-6, 1e3)) throw Error("sample_interval must be in [1e-6, 1000] s");
  if (!s.q.empty() && static_cast<int>(s.q.size()) != m.nq())
    throw Error("q has " + std::to_string(s.q.size()) + " entries; the model has nq = " +
                std::to_string(m.nq()));
  if (!s.v.empty() && static_cast<int>(s.v.size()) != m.nv())
    throw Error("v has " + std::to_string(s.v.size()) + " entries; the model has nv = " +
                std::to_string(m.nv()));
  for (double x : s.push.force)
    if (!std::isfinite(x)) throw Error("the push force must be finite");
  if (!(s.push.duration >= 0 && std::isfinite(s.push.start))) throw Error("push start/duration invalid");
}

// The initial state: the scenario's q and v where given, else the nominal stance at rest.
void set_initial_state(MechanismState<double>& state, const MechanismState<double>& nominal,
                       const Scenario& s) {
  if (s.q.empty())
    state.set_q(nominal.q());
  else
    state.set_q(Eigen::Map<const VecX<double>>(s.q.data(), static_cast<Eigen::Index>(s.q.size())));
  if (s.v.empty())
    state.set_v(nominal.v());
  else
    state.set_v(Eigen::Map<const VecX<double>>(s.v.data(), static_cast<Eigen::Index>(s.v.size())));
  state.set_s(nominal.s());
}

}  // namespace

ScenarioResult ScenarioRunner::simulate_on(Rig& rig, const Scenario& s) {
  const Mechanism& m = rig.scene.mechanism;
  check_scenario(s, m);
  set_initial_state(rig.state, rig.scene.state, s);
  if (rig.standing) rig.standing->reset();
  // The wrappers hold per-run counters, so they are made per run (a few small allocations per
  // run, none per step).
  const double period = 1.0 / s.controller.rate;
  PeriodicController<double> periodic(period, *rig.controller, m.nv());
  SaturatingController saturating(periodic, m);
  PushOptions push;
  push.body = m.find_body(s.push.body);
  push.force = Vec3<double>(s.push.force[0], s.push.force[1], s.push.force[2]);
  push.point = Vec3<double>(s.push.point[0], s.push.point[1], s.push.point[2]);
  push.start = s.push.start;
  push.duration = s.push.duration;
  PushDisturbance pushed(&saturating, push);
  Controller<double>* controller =
      push.force.isZero(0) ? static_cast<Controller<double>*>(&saturating) : &pushed;

  SimulationOptions<double> so;
  so.integrator = integrator_kind_from_name(s.integrator);
  so.integrator_options.dt = s.dt > 0 ? s.dt : period / 2;
  so.contact = &rig.scene.contact;
  so.sample_interval = s.sample_interval;
  so.record = s.record_trajectory;
  so.honour_interrupts = false;  // a batch is cancelled through its progress callback
  StandingMonitor monitor(rig.state, &rig.scene.contact);
  const double com_start = center_of_mass(rig.state).z();
  so.on_sample = [&monitor](double, MechanismState<double>& state) {
    monitor.update(state);
    return true;
  };
  SimulationResult<double> sim = simulate<double>(rig.state, s.duration, controller, so);

  ScenarioResult r;
  r.status = simulation_status_name(sim.status);
  r.message = sim.message;
  r.standing = sim.ok() && monitor.com_height_min() > com_start - 0.1;
  r.max_foot_slip = monitor.max_foot_slip();
  r.com_excursion = monitor.com_max_deviation();
  r.com_height_min = monitor.com_height_min();
  r.final_time = sim.final_time;
  r.steps = sim.steps;
  r.wall_time = sim.wall_time;
  r.trajectory = std::move(sim.trajectory);
  return r;
}

ScenarioResult ScenarioRunner::run(const Scenario& s) {
  ScenarioResult r;
  try {
    r = simulate_on(rig_for(s), s);
  } catch (const std::exception& e) {
    r = ScenarioResult{};
    r.status = "error";
    r.message = e.what();
  }
  return r;
}

}  // namespace robodyn::batch
