// ScenarioRunner (scenario_runner.h): the per-worker scene and controller, and one run.
#include "robodyn/batch/scenario_runner.h"

#include <cmath>
#include <exception>
#include <optional>

#include "robodyn/common/error.h"
#include "robodyn/control/standing_controller.h"
#include "robodyn/dynamics/momentum.h"
#include "robodyn/model/urdf_mechanism.h"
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

// The reusable part of a run, for one (model, scene, contact law, controller settings). On
// the ground it is the balancing scene (scenarios/atlas_scene.h: floating base, foot contact,
// nominal stance); off it, the model as its URDF says (a fixed base stays fixed), no contact,
// the zero configuration — the Monte-Carlo runs of a pendulum need nothing more.
struct ScenarioRunner::Rig {
  explicit Rig(const Scenario& s)
      : urdf(s.urdf),
        ground(s.ground),
        contact_settings(s.contact),
        settings(s.controller),
        atlas(s.ground ? std::make_unique<scenarios::AtlasScene>(model_path(s), s.contact.model()) : nullptr),
        bare(s.ground ? nullptr : std::make_unique<Mechanism>(mechanism_from_urdf(model_path(s)))),
        mechanism(atlas ? atlas->mechanism : *bare),
        contact(atlas ? &atlas->contact : nullptr),
        bare_nominal(mechanism),
        nominal(atlas ? atlas->state : bare_nominal),
        state(mechanism) {
    bare_nominal.set_zero();
    state.resize_s(contact ? contact->num_states() : 0);
    if (settings.name == "qp") {
      if (!contact) throw Error("controller 'qp' balances on the ground; it needs ground = true");
      control::StandingControllerOptions o;
      o.pelvis = settings.pelvis;
      o.feet = settings.feet;
      o.com_stiffness = settings.com_kp;  // the DCM law's CoM error stiffness
      o.pelvis_orientation = control::PdGains::critically_damped(settings.pelvis_kp);
      o.posture = {settings.posture_kp, settings.posture_kd};
      o.mu = settings.mu;
      auto qp = std::make_unique<control::StandingController>(mechanism, contact->points(), nominal, o);
      standing = qp.get();
      controller = std::move(qp);
    } else if (settings.name == "pd-hold") {
      controller = std::make_unique<PdHoldController>(
          make_pd_hold(nominal, contact, {.frequency = settings.pd_frequency}));
    } else if (settings.name != "none") {
      throw Error("controller '" + settings.name + "'; expected one of: qp, pd-hold, none");
    }
  }
  static std::string model_path(const Scenario& s) {
    return s.urdf.empty() ? scenarios::default_atlas_urdf() : s.urdf;
  }
  bool serves(const Scenario& s) const {
    return s.urdf == urdf && s.ground == ground && s.contact == contact_settings && s.controller == settings;
  }

  std::string urdf;
  bool ground;
  ContactSettings contact_settings;
  ControllerSettings settings;
  std::unique_ptr<scenarios::AtlasScene> atlas;  // on the ground
  std::unique_ptr<Mechanism> bare;               // off it
  const Mechanism& mechanism;
  const SoftContact* contact;                    // null off the ground
  MechanismState<double> bare_nominal;
  MechanismState<double>& nominal;  // the initial state when the scenario gives none, never simulated
  MechanismState<double> state;     // the state each run simulates
  std::unique_ptr<Controller<double>> controller;  // null for "none" (zero torque)
  control::StandingController* standing = nullptr;  // the controller, when it has a history
};

ScenarioRunner::ScenarioRunner() = default;
ScenarioRunner::~ScenarioRunner() = default;

ScenarioRunner::Rig& ScenarioRunner::rig_for(const Scenario& s) {
  if (!rig_ || !rig_->serves(s)) {
    rig_.reset();  // a failed build must not leave the previous rig looking valid
    rig_ = std::make_unique<Rig>(s);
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
  const Mechanism& m = rig.mechanism;
  check_scenario(s, m);
  set_initial_state(rig.state, rig.nominal, s);
  if (rig.standing) rig.standing->reset();
  // The wrappers hold per-run counters, so they are made per run (a few small allocations per
  // run, none per step). Without a controller there is no tick to wrap: the run is the plain
  // simulate() of the model, step for step.
  const double period = 1.0 / s.controller.rate;
  std::optional<PeriodicController<double>> periodic;
  std::optional<SaturatingController> saturating;
  Controller<double>* controller = nullptr;
  if (rig.controller) {
    periodic.emplace(period, *rig.controller, m.nv());
    saturating.emplace(*periodic, m);
    controller = &*saturating;
  }
  PushOptions push;
  std::optional<PushDisturbance> pushed;
  const bool pushes = !Vec3<double>(s.push.force[0], s.push.force[1], s.push.force[2]).isZero(0);
  // On the ground the push body is always checked (a typo fails even at zero force, as a sweep's
  // first scenario often is); off it a passive model need not have the default "pelvis".
  if (pushes || s.ground) push.body = m.find_body(s.push.body);
  if (pushes) {
    push.force = Vec3<double>(s.push.force[0], s.push.force[1], s.push.force[2]);
    push.point = Vec3<double>(s.push.point[0], s.push.point[1], s.push.point[2]);
    push.start = s.push.start;
    push.duration = s.push.duration;
    pushed.emplace(controller, push);
    controller = &*pushed;
  }

  SimulationOptions<double> so;
  so.integrator = integrator_kind_from_name(s.integrator);
  so.integrator_options.dt = s.dt > 0 ? s.dt : period / 2;
  so.contact = rig.contact;
  so.sample_interval = s.sample_interval;
  so.record = s.record_trajectory;
  so.honour_interrupts = false;  // a batch is cancelled through its progress callback
  StandingMonitor monitor(rig.state, rig.contact);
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
